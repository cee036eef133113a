// Plugins: shared libraries of blocks that a diagram names under `plugins:`. Loading one,
// finding it through TANDEM_PLUGIN_PATH, loading it twice, and each way it can be refused,
// located at the `plugins:` entry. The test plugins are built by tests/CMakeLists.txt.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/plugin_loader.hpp"
#include "tandem/embed/simulator.hpp"
#include "tandem/plugin.hpp"

namespace tandem {
namespace {

namespace fs = std::filesystem;

const fs::path kPluginDir = TANDEM_TEST_PLUGIN_DIR;

fs::path plugin(const std::string& name) {
  return kPluginDir / ("libtandem_test_plugin_" + name + ".so");
}

/// A diagram whose line 2, column 5 is the one plugin entry `entry`, with a test_scale block
/// (k = 3) driven by a constant 2.
std::string scale_diagram(const std::string& name, const std::string& entry) {
  return testing::write_scratch_file(name, "plugins:\n  - " + entry + R"(
duration: 0.01
blocks:
  c: {type: constant, value: 2}
  s: {type: test_scale, k: 3}
wires:
  - c.y -> s.u
)");
}

/// The DiagramError that compiling the diagram at `path` with `registry` throws.
DiagramError compile_failure(const std::string& path, BlockRegistry& registry) {
  try {
    compile(load_diagram_file(path), registry);
  } catch (const DiagramError& e) {
    return e;
  }
  ADD_FAILURE() << "compiling " << path << " did not fail";
  return DiagramError({}, "");
}

double scaled_output(CompiledDiagram diagram) {
  SimulatorOptions options;
  options.write_log = false;
  Simulator simulator(std::move(diagram), options);
  simulator.initialize();
  return simulator.signal("s.y")(0);
}

/// Sets an environment variable for one test and restores it after.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() {
    if (old_.empty()) {
      unsetenv(name_);
    } else {
      setenv(name_, old_.c_str(), 1);
    }
  }

 private:
  const char* name_;
  std::string old_;
};

TEST(Plugins, ADiagramRunsABlockOfItsPluginRelativeToTheDiagramFile) {
  const std::string entry = fs::relative(plugin("scale"), testing::scratch_folder()).string();
  ASSERT_EQ(entry.substr(0, 3), "../");
  BlockRegistry registry = BlockRegistry::instance();  // a copy: built-in blocks only
  ASSERT_EQ(registry.find("test_scale"), nullptr);
  EXPECT_EQ(scaled_output(compile(load_diagram_file(scale_diagram("d.yaml", entry)), registry)),
            6.0);
  const auto* entry_of_block = registry.find("test_scale");
  ASSERT_NE(entry_of_block, nullptr);
  EXPECT_EQ(plugin_file(*entry_of_block), fs::canonical(plugin("scale")).string());
  EXPECT_EQ(plugin_file(*registry.find("gain")), "");
}

TEST(Plugins, LoadingTheSameDiagramTwiceInOneProcessWorks) {
  const std::string path = scale_diagram("d.yaml", plugin("scale").string());
  BlockRegistry registry = BlockRegistry::instance();
  EXPECT_EQ(scaled_output(compile(load_diagram_file(path), registry)), 6.0);
  EXPECT_EQ(scaled_output(compile(load_diagram_file(path), registry)), 6.0);
  // Into the process-wide registry too, and into a fresh copy after that.
  EXPECT_EQ(scaled_output(compile(load_diagram_file(path))), 6.0);
  EXPECT_EQ(scaled_output(compile(load_diagram_file(path))), 6.0);
  BlockRegistry fresh = BlockRegistry::instance();
  EXPECT_EQ(scaled_output(compile(load_diagram_file(path), fresh)), 6.0);
}

TEST(Plugins, AreFoundThroughTandemPluginPathWithOrWithoutLibAndSo) {
  const ScopedEnvironment path("TANDEM_PLUGIN_PATH", "/nonexistent::" + kPluginDir.string());
  for (const std::string entry : {"libtandem_test_plugin_scale.so", "tandem_test_plugin_scale"}) {
    BlockRegistry registry = BlockRegistry::instance();
    EXPECT_EQ(scaled_output(compile(load_diagram_file(scale_diagram("d.yaml", entry)), registry)),
              6.0)
        << entry;
  }
}

TEST(Plugins, OfSubsystemsAreLoadedToo) {
  testing::write_scratch_file("inner.yaml", "plugins: [" + plugin("scale").string() + R"(]
blocks:
  s: {type: test_scale}
inputs: {u: s.u}
outputs: {y: s.y}
)");
  const std::string outer = testing::write_scratch_file("outer.yaml", R"(blocks:
  c: {type: constant, value: 2}
  sub: {type: subsystem, file: inner.yaml}
wires:
  - c.y -> sub.u
)");
  BlockRegistry registry = BlockRegistry::instance();
  load_plugins(load_diagram_file(outer), registry);
  EXPECT_NE(registry.find("test_scale"), nullptr);
}

TEST(Plugins, AMissingFileIsALocatedError) {
  const std::string path = scale_diagram("d.yaml", "no_such_plugin.so");
  const ScopedEnvironment search("TANDEM_PLUGIN_PATH", "/nonexistent");
  BlockRegistry registry = BlockRegistry::instance();
  const DiagramError e = compile_failure(path, registry);
  EXPECT_EQ(e.where().file, path);
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 5);
  EXPECT_EQ(e.message(), "cannot find plugin 'no_such_plugin.so' (looked for " +
                             (testing::scratch_folder() / "no_such_plugin.so").string() +
                             ", /nonexistent/no_such_plugin.so)");
  EXPECT_EQ(std::string(e.what()).rfind(path + ":2:5: error: cannot find plugin", 0), 0u)
      << e.what();
}

TEST(Plugins, AFileThatIsNotASharedLibraryIsALocatedErrorWithDlerrorsText) {
  testing::write_scratch_file("fake.so", "not an ELF file\n");
  const std::string path = scale_diagram("d.yaml", "fake.so");
  BlockRegistry registry = BlockRegistry::instance();
  const DiagramError e = compile_failure(path, registry);
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 5);
  const std::string prefix =
      "cannot open plugin 'fake.so': " + (testing::scratch_folder() / "fake.so").string();
  EXPECT_EQ(e.message().substr(0, prefix.size()), prefix) << e.message();
}

TEST(Plugins, ALibraryWithoutTheEntryPointIsALocatedError) {
  const std::string path = scale_diagram("d.yaml", plugin("no_entry").string());
  BlockRegistry registry = BlockRegistry::instance();
  const DiagramError e = compile_failure(path, registry);
  EXPECT_EQ(e.where().file, path);
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 5);
  EXPECT_EQ(e.message(), "'" + fs::canonical(plugin("no_entry")).string() +
                             "' is not a tandem plugin: it has no entry point "
                             "'tandem_plugin_api_version' (a plugin defines it with "
                             "TANDEM_PLUGIN(register_function) of tandem/plugin.hpp)");
}

TEST(Plugins, AnotherPluginApiVersionIsRefused) {
  const std::string path = scale_diagram("d.yaml", plugin("other_version").string());
  BlockRegistry registry = BlockRegistry::instance();
  const DiagramError e = compile_failure(path, registry);
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 5);
  EXPECT_EQ(e.message(), "plugin '" + fs::canonical(plugin("other_version")).string() +
                             "' was built for plugin API version " +
                             std::to_string(TANDEM_PLUGIN_API_VERSION + 1) +
                             ", but this tandem has version " +
                             std::to_string(TANDEM_PLUGIN_API_VERSION) +
                             "; rebuild the plugin against this tandem");
}

TEST(Plugins, ATypeThatIsBuiltInIsRefusedAndNothingOfThePluginIsRegistered) {
  const std::string path = scale_diagram("d.yaml", plugin("clash").string());
  BlockRegistry registry = BlockRegistry::instance();
  const std::size_t types = registry.entries().size();
  for (int attempt = 0; attempt < 2; ++attempt) {  // a refused plugin is not "already loaded"
    const DiagramError e = compile_failure(path, registry);
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 5);
    EXPECT_EQ(e.message(), "plugin '" + fs::canonical(plugin("clash")).string() +
                               "' registers a block type twice: block type 'gain' is already "
                               "built into tandem (nothing of the plugin was loaded)");
  }
  EXPECT_EQ(registry.find("test_clash_first"), nullptr);
  EXPECT_EQ(registry.entries().size(), types);
}

TEST(Plugins, TwoPluginsRegisteringTheSameTypeAreRefused) {
  const std::string path =
      testing::write_scratch_file("d.yaml", "plugins:\n  - " + plugin("scale").string() + "\n  - " +
                                                plugin("scale_twin").string() + R"(
blocks:
  s: {type: constant, value: 1}
)");
  BlockRegistry registry = BlockRegistry::instance();
  const DiagramError e = compile_failure(path, registry);
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 5);
  EXPECT_EQ(e.message(), "plugin '" + fs::canonical(plugin("scale_twin")).string() +
                             "' registers a block type twice: block type 'test_scale' is already "
                             "registered by plugin '" +
                             fs::canonical(plugin("scale")).string() +
                             "' (nothing of the plugin was loaded)");
}

TEST(Plugins, RegisterBlockAddsAClassUnderItsTypeName) {
  BlockRegistry registry;
  struct Probe final : Block {
    static void declare(BlockDeclaration& d) {
      d.type("probe").summary("a test block");
      d.output("y", 1, "zero");
    }
    explicit Probe(const Parameters& p) { p.configure(*this); }
    void output(const Context& c) const override { c.output(0).setZero(); }
  };
  register_block<Probe>(registry);
  ASSERT_NE(registry.find("probe"), nullptr);
  EXPECT_EQ(registry.find("probe")->build(Parameters())->outputs().size(), 1u);
  EXPECT_THROW(register_block<Probe>(registry), std::logic_error);
}

/// The command line maps a plugin error to exit code 2 and prints it located.
TEST(Plugins, TheCommandLineRunsAPluginsBlockAndExitsWithTwoOnAPluginError) {
  const auto run = [](const std::string& arguments, std::string& err) {
    const fs::path err_file = testing::scratch_folder() / "err.txt";
    const std::string command = std::string(TANDEM_BINARY) + " " + arguments + " >" +
                                (testing::scratch_folder() / "out.txt").string() + " 2>" +
                                err_file.string();
    const int status = std::system(command.c_str());
    std::stringstream text;
    text << std::ifstream(err_file).rdbuf();
    err = text.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  std::string err;
  EXPECT_EQ(run("run --no-log " + scale_diagram("good.yaml", plugin("scale").string()), err), 0)
      << err;
  const std::string bad = scale_diagram("bad.yaml", plugin("no_entry").string());
  EXPECT_EQ(run("check " + bad, err), 2);
  EXPECT_EQ(err.rfind(bad + ":2:5: error: '", 0), 0u) << err;
  EXPECT_NE(err.find("is not a tandem plugin"), std::string::npos) << err;
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(PluginCli, BlocksAndSchemaIncludeAPluginGivenWithPlugin) {
  const std::string out = (testing::scratch_folder() / "schema.json").string();
  const std::string command =
      std::string(TANDEM_BINARY) + " schema --plugin " + plugin("scale").string() + " > " + out;
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_NE(testing::read_file(out).find("\"test_scale\""), std::string::npos);
  const std::string missing =
      std::string(TANDEM_BINARY) + " blocks --plugin no_such.so 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(missing.c_str())), 2);
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

/// The error of running a diagram with a `faulty` block of the test plugin (settings `faulty`),
/// under `solver`.
std::string faulty_run(const std::string& faulty, const std::string& solver) {
  const std::string path = tandem::testing::write_scratch_file(
      "faulty.yaml", "duration: 0.01\nsolver: " + solver + "\nplugins: [" +
                         plugin("faulty").string() +
                         "]\nblocks:\n  c: {type: constant, value: 1}\n  f: {type: " + faulty +
                         "}\nwires:\n  - c.y -> f.u\n");
  try {
    tandem::SimulatorOptions options;
    options.write_log = false;
    auto simulator = std::make_unique<tandem::Simulator>(
        tandem::compile(tandem::load_diagram_file(path)), options);
    simulator->run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(PluginWall, AnyExceptionFromABlockNamesTheBlockTheHookAndTheTime) {
  const std::string rk4 = "{method: arkode-erk, order: 4}";
  EXPECT_NE(faulty_run("faulty, fail_in: constructor, not_std: true", rk4)
                .find("error: block 'f' (faulty): its constructor threw something that is not a "
                      "std::exception"),
            std::string::npos);
  EXPECT_EQ(faulty_run("faulty, fail_in: output, at: 0.005", rk4),
            "block 'f' (faulty) failed in output() at t = 0.005 s: failing on purpose in output");
  EXPECT_EQ(faulty_run("faulty_update, at: 0.003", rk4),
            "block 'f' (faulty_update) failed in update() at t = 0.003 s: update refused");
  // Inside the solver's callback, under both solvers, also for a thrown int.
  for (const std::string& solver : {rk4, std::string("{method: cvode-bdf}")}) {
    const std::string error =
        faulty_run("faulty, fail_in: derivatives, at: 0.002, not_std: true", solver);
    EXPECT_EQ(error.rfind("block 'f' (faulty) failed in derivatives() at t = 0.002", 0), 0u)
        << solver << ": " << error;
    EXPECT_NE(error.find(" s: it threw something that is not a std::exception"), std::string::npos)
        << error;
  }
}

}  // namespace
}  // namespace tandem
