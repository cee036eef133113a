// A large generated diagram (tools/bench/chain_diagram.hpp, the scaling benchmark's chains)
// compiles and runs to its analytic value; what the compiled diagram keeps of its spec (an
// outline without the blocks' YAML) still finds signals and draws the wires, in at most 1 KiB
// of heap a block; its index of block names finds every name.

#include <gtest/gtest.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "../tools/bench/chain_diagram.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/graph_writer.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/name_index.hpp"
#include "tandem/embed/simulator.hpp"

namespace tandem {
namespace {

/// y_n = u (k^(n+1) - 1) / (k - 1): the last sum of a chain of n stages fed u = 1.
double chain_value(int stages, double k) { return (std::pow(k, stages + 1) - 1.0) / (k - 1.0); }

TEST(LargeDiagram, TenThousandBlockChainRunsToItsAnalyticValue) {
  constexpr int kStages = 5000;  // 10,001 blocks, 15,000 wires
  constexpr double kGain = 0.9999;
  CompiledDiagram compiled =
      compile(load_diagram_text(bench::chain_diagram_yaml(kStages, kGain, 0.01), "chain.yaml"));
  ASSERT_EQ(compiled.blocks.size(), 10001u);
  EXPECT_EQ(compiled.wires.size(), 15000u);
  // Each gain runs before the sum it feeds, each sum before the next gain.
  std::vector<int> position(compiled.blocks.size());
  for (std::size_t i = 0; i < compiled.order.size(); ++i)
    position[static_cast<std::size_t>(compiled.order[i])] = static_cast<int>(i);
  for (int stage = 1; stage <= kStages; ++stage) {
    const int gain = compiled.find_block("g" + std::to_string(stage));
    const int sum = compiled.find_block("s" + std::to_string(stage));
    ASSERT_LT(position[gain], position[sum]) << stage;
    if (stage > 1) {
      const int previous = compiled.find_block("s" + std::to_string(stage - 1));
      ASSERT_LT(position[previous], position[gain]) << stage;
    }
  }
  SimulatorOptions options;
  options.write_log = false;
  Simulator simulator(std::move(compiled), options);
  simulator.run();
  EXPECT_EQ(simulator.tick(), 10);
  // About 10^4 roundings of a value near 4000: far inside 1e-10 relative.
  const double expected = chain_value(kStages, kGain);
  EXPECT_NEAR(simulator.signal("s5000.y")(0), expected, 1e-10 * expected);
  EXPECT_NEAR(simulator.signal("s1.y")(0), 1.0 + kGain, 1e-15);
  EXPECT_NEAR(simulator.signal("g2.y")(0), kGain * (1.0 + kGain), 1e-15);
}

TEST(LargeDiagram, TheCompiledOutlineFindsSignalsAndWiresLikeTheSpec) {
  const CompiledDiagram compiled =
      compile(load_diagram_text(bench::chain_diagram_yaml(2, 0.5), "chain.yaml"));
  // The outline keeps no leaf blocks, yet signals of every block are found by name ...
  EXPECT_TRUE(compiled.spec.blocks.empty());
  const SourceLocation here{"--scope-signals", 0, 0};
  EXPECT_EQ(find_signal(compiled, "s2.y", here).offset,
            compiled.blocks[static_cast<std::size_t>(compiled.find_block("s2"))].output_offsets[0]);
  // ... and a name that is no block is refused as before, with the closest name suggested.
  try {
    find_signal(compiled, "s3.y", here);
    FAIL() << "s3.y was found";
  } catch (const DiagramError& e) {
    EXPECT_STREQ(e.what(), "--scope-signals: error: unknown block 's3' (did you mean 's1'?)");
  }
  // The wires, in file order, as the graph draws them.
  const std::string dot = to_dot(compiled);
  const auto first = dot.find("\"source\":\"out_y\" -> \"g1\":\"in_u\";");
  const auto last = dot.find("\"source\":\"out_y\" -> \"s2\":\"in_u2\";");
  ASSERT_NE(first, std::string::npos) << dot;
  ASSERT_NE(last, std::string::npos) << dot;
  EXPECT_LT(first, last);
}

/// The message (without location) that compiling `spec` with `name` in its `log:` gives: the
/// lookup in the full spec.
std::string spec_lookup_message(DiagramSpec spec, const std::string& name) {
  const auto dot = name.rfind('.');
  spec.log.signals = {{name.substr(0, dot), name.substr(dot + 1), {"log", 1, 1}}};
  try {
    compile(spec);
  } catch (const DiagramError& e) {
    return e.message();
  }
  return "";
}

TEST(LargeDiagram, SignalPathsThroughSubsystemsFailInTheOutlineAsInTheSpec) {
  const DiagramSpec spec =
      load_diagram_file(std::string(TANDEM_SOURCE_DIR) + "/diagrams/figure8_wpra.yaml");
  const CompiledDiagram compiled = compile(spec);
  const SourceLocation here{"--scope-signals", 0, 0};
  // A block inside the subsystem and one of its exposed outputs are found ...
  EXPECT_EQ(find_signal(compiled, "role.sharing.robot", here).offset,
            find_signal(compiled, "role.robot", here).offset);
  // ... and each bad path is refused with the message the full spec gives.
  for (const std::string name : {"role.sharnig.robot", "rle.alpha", "role.alpah", "table.x.pose",
                                 "metrics.y", "role.sharing.nope"}) {
    const std::string expected = spec_lookup_message(spec, name);
    ASSERT_FALSE(expected.empty()) << name;
    try {
      find_signal(compiled, name, here);
      ADD_FAILURE() << name << " was found";
    } catch (const DiagramError& e) {
      EXPECT_EQ(e.message(), expected) << name;
    }
  }
}

#if defined(__GLIBC__)
TEST(LargeDiagram, ACompiledDiagramKeepsAtMostOneKiBOfHeapABlockOnceItsSpecIsFreed) {
  // The memory target of issue 23 on the scaling benchmark's chain (tandem_scale_bench), with a
  // file name as long as the benchmark's: a location that copied it would cost a heap block.
  const std::string text = bench::chain_diagram_yaml(5000, 0.999);  // 10,001 blocks
  const std::string file = "/tmp/tandem_scale_bench.1234567/chain_100000.yaml";
  (void)BlockRegistry::instance();  // built before the count: it is not the diagram's
  const auto in_use = [] {
    const struct mallinfo2 info = mallinfo2();
    return static_cast<double>(info.uordblks + info.hblkhd);
  };
  const double before = in_use();
  std::optional<CompiledDiagram> compiled;
  {
    const DiagramSpec spec = load_diagram_text(text, file);
    compiled.emplace(compile(spec));
  }
  const double per_block = (in_use() - before) / static_cast<double>(compiled->blocks.size());
  EXPECT_LE(per_block, 1024.0);
  // What the compact locations keep is still the whole location.
  const CompiledBlock& gain =
      compiled->blocks[static_cast<std::size_t>(compiled->find_block("g7"))];
  EXPECT_EQ(gain.location().file, file);
  EXPECT_GT(gain.location().line, 0);
  EXPECT_EQ(gain.parameters.location("k").file, file);
  EXPECT_GT(gain.parameters.location("k").column, gain.location().column);
}
#endif

TEST(LargeDiagram, TheIndexOfNamesFindsEveryNameTheFirstOfTwiceAndNoOther) {
  std::vector<std::string> names;
  for (int i = 0; i < 5000; ++i) names.push_back("b" + std::to_string(i));
  names.push_back("b7");  // given twice: the first is found
  const auto name_of = [&](std::size_t i) -> const std::string& { return names[i]; };
  NameIndex index;
  EXPECT_EQ(index.find("b0", name_of), -1);  // nothing indexed yet
  index.build(names.size(), name_of);
  EXPECT_EQ(index.size(), names.size());
  for (int i = 0; i < 5000; ++i) ASSERT_EQ(index.find(names[i], name_of), i) << names[i];
  EXPECT_EQ(index.find("b7", name_of), 7);
  for (const std::string other : {"b5000", "", "b", "B1", "b01"})
    EXPECT_EQ(index.find(other, name_of), -1) << other;
}

}  // namespace
}  // namespace tandem
