#include "harness.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tandem/embed/compiler.hpp"
#include "tandem/embed/loader.hpp"

namespace tandem::testing {

std::unique_ptr<Simulator> simulate(const std::string& yaml) {
  SimulatorOptions options;
  options.write_log = false;
  auto simulator =
      std::make_unique<Simulator>(compile(load_diagram_text(yaml, "test.yaml")), options);
  simulator->initialize();
  return simulator;
}

std::string diagram_text(std::initializer_list<std::string> blocks,
                         std::initializer_list<std::string> wires, const std::string& solver) {
  std::string text = "name: t\nrate: 1000\nduration: 10\nsolver: " + solver + "\nblocks:\n";
  for (const auto& block : blocks) text += "  " + block + "\n";
  if (wires.size() == 0) {
    text += "wires: []\n";
  } else {
    text += "wires:\n";
    for (const auto& wire : wires) text += "  - " + wire + "\n";
  }
  return text;
}

std::filesystem::path scratch_folder() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tandem_tests" /
                                    test->test_suite_name() / test->name();
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write_scratch_file(const std::string& name, const std::string& text) {
  const std::filesystem::path path = scratch_folder() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string compile_error(const std::string& yaml) {
  try {
    compile(load_diagram_text(yaml, "test.yaml"));
  } catch (const DiagramError& e) {
    return e.what();
  }
  return "";
}

CommandResult run_tandem(const std::string& arguments) {
  const std::filesystem::path dir = scratch_folder();
  const std::string command = "cd " + dir.string() + " && " + TANDEM_BINARY + " " + arguments +
                              " >" + (dir / "out.txt").string() + " 2>" +
                              (dir / "err.txt").string();
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(dir / "out.txt"),
          read_file(dir / "err.txt")};
}

std::filesystem::path stderr_path_of_started() { return scratch_folder() / "err.txt"; }

int start_tandem(const std::vector<std::string>& arguments) {
  const std::filesystem::path dir = scratch_folder();
  const std::string err_path = stderr_path_of_started().string();
  const pid_t child = fork();
  if (child == 0) {
    if (chdir(dir.c_str()) != 0) _exit(99);
    const int null = open("/dev/null", O_WRONLY);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(null, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    std::vector<char*> argv = {const_cast<char*>(TANDEM_BINARY)};
    for (const auto& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    execv(TANDEM_BINARY, argv.data());
    _exit(98);
  }
  return child;
}

}  // namespace tandem::testing
