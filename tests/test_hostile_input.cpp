// Input that is nonsense or hostile: duplicate keys, text that is not UTF-8, nesting and alias
// bombs, oversized documents and sweeps, out-of-range durations, logs in folders that do not
// exist. Each is refused with one located message (exit code 2 from the command line), and
// quickly: a hostile document must not hang tandem or exhaust its memory.

#include <gtest/gtest.h>

#include <chrono>

#include "harness.hpp"
#include "tandem/embed/loader.hpp"
#include "tandem/embed/sweep.hpp"

namespace tandem {
namespace {

using testing::compile_error;
using testing::run_tandem;
using testing::write_scratch_file;

/// The message loading `text` as a diagram throws, and checks it took under a second (a guard
/// against hangs, not a speed figure).
std::string load_error(const std::string& text) {
  const auto start = std::chrono::steady_clock::now();
  std::string message;
  try {
    load_diagram_text(text, "test.yaml");
  } catch (const DiagramError& e) {
    message = e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  return message;
}

const std::string kBlock = "blocks:\n  c: {type: constant, value: 1}\n";

TEST(HostileInput, DuplicateKeysAreErrorsAtTheSecondKey) {
  EXPECT_EQ(load_error("duration: 1\nduration: 5\n" + kBlock),
            "test.yaml:2:1: error: duplicate key 'duration' (first at line 1, column 1)");
  EXPECT_EQ(load_error("blocks:\n  g: {type: gain, k: 2.0, k: 3.0}\n"),
            "test.yaml:2:27: error: duplicate key 'k' (first at line 2, column 19)");
  EXPECT_EQ(load_error(kBlock + kBlock),
            "test.yaml:3:1: error: duplicate key 'blocks' (first at line 1, column 1)");
  EXPECT_EQ(load_error("blocks:\n  c: {type: constant, value: 1}\n  c: {type: step}\n"),
            "test.yaml:3:3: error: block 'c' is defined twice (first at line 2, column 3)");
  // The same key in two different maps is fine.
  EXPECT_EQ(load_error("blocks:\n  a: {type: gain, k: 1}\n  b: {type: gain, k: 2}\n"), "");
}

TEST(HostileInput, ASecondDocumentIsRefusedAtItsStart) {
  EXPECT_NE(load_error(kBlock + "---\nduration: 5\n")
                .find("test.yaml:3:1: error: a second YAML document ('---')"),
            std::string::npos)
      << load_error(kBlock + "---\nduration: 5\n");
  // In a --set value, and in a sweep file, too.
  EXPECT_THROW(parse_override_value("1\n---\n2", "k=1\n---\n2"), DiagramError);
  write_scratch_file("d.yaml", kBlock);
  const std::string sweep =
      write_scratch_file("two.yaml", "diagram: d.yaml\ngrid:\n  c.value: [1, 2]\n---\nx: 1\n");
  const auto result = run_tandem("sweep " + sweep + " --out two.csv");
  EXPECT_EQ(result.code, 2) << result.err;
  EXPECT_NE(result.err.find("a second YAML document"), std::string::npos) << result.err;
  // One document with its optional start and end markers is one document.
  EXPECT_EQ(load_error("---\n" + kBlock + "...\n"), "");
}

TEST(HostileInput, AMergeKeyIsRefusedNotDropped) {
  const std::string text =
      "parameters:\n  base: &base {k: 2}\nblocks:\n  g: {<<: *base, type: gain}\n";
  EXPECT_NE(load_error(text).find("test.yaml:4:7: error: YAML merge keys ('<<:') are not "
                                  "supported"),
            std::string::npos)
      << load_error(text);
}

TEST(HostileInput, MisleadingInputsGetMessagesThatSayWhatTheyAre) {
  const auto unknown = run_tandem("frobnicate");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown command 'frobnicate'; the commands are: run, check"),
            std::string::npos)
      << unknown.err;
  const auto folder = run_tandem("run .");
  EXPECT_EQ(folder.code, 2);
  EXPECT_NE(folder.err.find("is a directory, not a diagram file"), std::string::npos) << folder.err;
  const std::string plugin = write_scratch_file("plugin.yaml", "plugins: [/dev/null]\n" + kBlock);
  const auto device = run_tandem("check " + plugin);
  EXPECT_EQ(device.code, 2);
  EXPECT_NE(device.err.find("plugin '/dev/null' is not a regular file, not a shared library"),
            std::string::npos)
      << device.err;
}

TEST(HostileInput, ContradictorySweepsAreRefusedWhereTheContradictionIs) {
  write_scratch_file("d.yaml", kBlock);
  struct Case {
    std::string sweep, message;
  };
  const std::vector<Case> cases = {
      {"diagram: d.yaml\ngrid: {c.value: [1, 2]}\nmetrics:\n  status: {of: c.y, kind: final}\n",
       "two.yaml:4:3: error: metric 'status' is named like a column of the sweep's table"},
      {"diagram: d.yaml\ngrid: {c.value: [1, 2]}\nmetrics:\n  c.value: {of: c.y, kind: final}\n",
       "metric"},  // a grid key (and not an identifier)
      {"diagram: d.yaml\nruns: []\n", "two.yaml:2:7: error: 'runs' is empty"},
      {"diagram: d.yaml\nstudy:\n  subjects: 2\n  conditions: {A: {}}\n  subject_parameters:\n"
       "    c.value: {normal: [1, -0.5]}\n",
       "two.yaml:6:27: error: a standard deviation cannot be negative"},
      {"diagram: d.yaml\nstudy:\n  subjects: 2\n  conditions: {A: {}}\n  subject_parameters:\n"
       "    c.value: {uniform: [0, 1], min: 2, max: 1}\n",
       "error: min (2) is above max (1)"},
      {"diagram: d.yaml\nstudy:\n  subjects: eighteen\n  conditions: {A: {}}\n",
       "two.yaml:3:13: error: 'subjects' must be an integer, got 'eighteen'"},
  };
  for (const auto& c : cases) {
    const std::string sweep = write_scratch_file("two.yaml", c.sweep);
    const auto result = run_tandem("sweep " + sweep + " --out two.csv");
    EXPECT_EQ(result.code, 2) << c.sweep << result.err;
    EXPECT_NE(result.err.find(c.message), std::string::npos) << c.sweep << result.err;
  }
}

TEST(HostileInput, EmptyAndDegenerateOptionsAreRefused) {
  write_scratch_file("d.yaml", kBlock);
  for (const std::string arguments :
       {"run --duration '' d.yaml", "run --log '' d.yaml", "run --summary '' d.yaml",
        "run --scope 0 --scope-window nan d.yaml", "run --scope 0 --scope-window 0 d.yaml",
        "run --scope 0 --scope-window 1e300 d.yaml"}) {
    const auto result = run_tandem(arguments);
    EXPECT_EQ(result.code, 2) << arguments << "\n" << result.err;
    EXPECT_EQ(result.err.find("179769313486231570"), std::string::npos) << result.err;
  }
  const std::string tiny = write_scratch_file("tiny.yaml", "rate: 1e-300\n" + kBlock);
  const auto result = run_tandem("run " + tiny);
  EXPECT_EQ(result.code, 2);
  EXPECT_NE(result.err.find("the run would have no steps"), std::string::npos) << result.err;
}

TEST(HostileInput, AnIndexOutOfRangeSaysTheIndexAndTheWidth) {
  const std::string error = compile_error(
      "blocks:\n  c: {type: constant, value: [1, 2]}\n  s: {type: selector, indices: [0, 2]}\n"
      "wires: [c.y -> s.u]\n");
  EXPECT_NE(error.find("test.yaml:3:3: error: block 's' (selector) has index 2, out of range for "
                       "input u of width 2 (indices start at 0: 0 to 1)"),
            std::string::npos)
      << error;
}

TEST(HostileInput, AMissingSubsystemFileSaysThePathTriedAndWhatIsThere) {
  write_scratch_file("motor.yaml", kBlock);
  const std::string outer =
      write_scratch_file("outer.yaml", "blocks:\n  m: {type: subsystem, file: motr.yaml}\n");
  const auto result = run_tandem("check " + outer);
  EXPECT_EQ(result.code, 2);
  EXPECT_NE(result.err.find("cannot open the subsystem's diagram 'motr.yaml' (tried "),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("did you mean 'motor.yaml'?"), std::string::npos) << result.err;
}

TEST(HostileInput, CommandsSayWhatIsWrongWithTheirFiles) {
  // A binary file to `tandem plot` is not a tandem log, exit 2 (not a Python traceback).
  write_scratch_file("binary.csv", std::string("\x89PNG\r\n\x1a\n\xff\xfe\x00", 11));
  const auto plot = run_tandem("plot binary.csv");
  EXPECT_EQ(plot.code, 2) << plot.err;
  EXPECT_NE(plot.err.find("not a tandem log"), std::string::npos) << plot.err;
  EXPECT_EQ(plot.err.find("Traceback"), std::string::npos) << plot.err;
  // --log-dir naming a file: exit 2 before the sweep.
  write_scratch_file("d.yaml", kBlock);
  write_scratch_file("grid.yaml", "diagram: d.yaml\ngrid:\n  c.value: [1, 2]\n");
  write_scratch_file("afile", "x");
  const auto logs = run_tandem("sweep grid.yaml --out grid.csv --log-dir afile");
  EXPECT_EQ(logs.code, 2) << logs.err;
  EXPECT_NE(logs.err.find("'afile' is a file, not a folder"), std::string::npos) << logs.err;
  // A type a plugin would bring: the hint says how to list it.
  const auto type = run_tandem("blocks sampled_relay");
  EXPECT_EQ(type.code, 2);
  EXPECT_NE(type.err.find("--plugin"), std::string::npos) << type.err;
}

TEST(HostileInput, DeepNestingOfFilesAndReferencesIsRefusedNotACrash) {
  // 200 subsystem files, each including the next; and a 200-deep extends: chain.
  for (int i = 0; i < 200; ++i) {
    const std::string next = "sub" + std::to_string(i + 1) + ".yaml";
    write_scratch_file("sub" + std::to_string(i) + ".yaml",
                       i == 199 ? kBlock : "blocks:\n  s: {type: subsystem, file: " + next + "}\n");
    write_scratch_file("ext" + std::to_string(i) + ".yaml",
                       i == 199 ? kBlock : "extends: ext" + std::to_string(i + 1) + ".yaml\n");
  }
  for (const std::string top : {"sub0.yaml", "ext0.yaml"}) {
    const auto result = run_tandem("check " + top);
    EXPECT_EQ(result.code, 2) << top << result.err;
    EXPECT_NE(result.err.find("nest more than 32 files deep"), std::string::npos) << result.err;
  }
  // A chain of 2000 diagram parameters, each the next's value.
  std::string chain = "parameters:\n";
  for (int i = 0; i < 2000; ++i)
    chain +=
        "  p" + std::to_string(i) + ": " + (i == 1999 ? "1" : "$p" + std::to_string(i + 1)) + "\n";
  const std::string error = compile_error(chain + "blocks:\n  c: {type: constant, value: $p0}\n");
  EXPECT_NE(error.find("refer to each other more than 1000 deep"), std::string::npos) << error;
}

TEST(HostileInput, ResumingAFinishedSweepSaysThatNothingWasLeft) {
  write_scratch_file("d.yaml", kBlock);
  write_scratch_file("done.yaml", "diagram: d.yaml\ngrid:\n  c.value: [1, 2, 3]\n");
  ASSERT_EQ(run_tandem("sweep done.yaml --out done.csv").code, 0);
  const auto again = run_tandem("sweep done.yaml --out done.csv --resume");
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("all 3 kept from the earlier sweep: nothing was left to run"),
            std::string::npos)
      << again.out;
  EXPECT_EQ(again.out.find("interrupted"), std::string::npos) << again.out;
}

TEST(HostileInput, TextThatIsNotUtf8IsRefusedWhereItIs) {
  EXPECT_EQ(load_error("name: caf\xe9\n" + kBlock),
            "test.yaml:1:10: error: the text is not UTF-8 (byte 0xe9)");
  EXPECT_EQ(load_error("name: \xc3\xa9t\xc3\xa9\n" + kBlock), "");  // "été" is UTF-8
  EXPECT_EQ(load_error("name: \xc0\xaf\n" + kBlock),                // an overlong '/'
            "test.yaml:1:7: error: the text is not UTF-8 (byte 0xc0)");
}

TEST(HostileInput, DeepNestingIsRefusedBeforeTheParserRecursesIntoIt) {
  const std::string deep = "blocks: " + std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(load_error(deep),
            "test.yaml:1:73: error: maps and lists nest more than 64 levels deep");
  std::string block_style = "blocks:\n";
  for (int level = 0; level < 70; ++level)
    block_style += std::string(static_cast<std::size_t>(2 * level + 2), ' ') + "k" +
                   std::to_string(level) + ":\n";
  EXPECT_NE(load_error(block_style).find("error: maps and lists nest more than 64 levels deep"),
            std::string::npos);
}

TEST(HostileInput, AnAliasBombIsRefused) {
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 12; ++i) {
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) bomb += std::string(k ? ", " : "") + "*a" + std::to_string(i - 1);
    bomb += "]\n";
  }
  const std::string error = load_error(bomb + kBlock);
  EXPECT_EQ(error.rfind("test.yaml:6:", 0), 0u) << error;
  EXPECT_NE(error.find("error: the aliases expand to more than 1048576 nodes: an alias bomb?"),
            std::string::npos)
      << error;
  // A few aliases are fine.
  EXPECT_EQ(load_error("parameters: {a: &v [1, 2]}\nblocks:\n  c: {type: constant, value: *v}\n"),
            "");
}

/// A "billion laughs" of `levels` anchors, each a list of ten aliases of the one before: 10^levels
/// nodes once expanded, in about 60 bytes a level; block style (`a3: &a3 [*a2, ...]`, a map
/// under `parameters:`) or one flow list (a `--set` value).
std::string laughs(int levels, bool flow) {
  std::string text =
      flow ? "[&a0 [x,x,x,x,x,x,x,x,x,x]" : "parameters:\n  a0: &a0 [x,x,x,x,x,x,x,x,x,x]\n";
  for (int i = 1; i < levels; ++i) {
    const std::string alias = "*a" + std::to_string(i - 1);
    text += flow ? ", &a" : "  a";
    text += std::to_string(i) + (flow ? " [" : ": &a" + std::to_string(i) + " [");
    for (int k = 0; k < 10; ++k) text += (k ? "," : "") + alias;
    text += flow ? "]" : "]\n";
  }
  return flow ? text + "]" : text;
}

TEST(HostileInput, AliasBombsAreRefusedAtTheAliasThatCrossesTheLimitInEveryRead) {
  // 10^5 nodes is under the limit; 10^6 to 10^9 are refused at the alias that crosses it
  // (line 7, the anchor a5, whose ninth alias crosses 2^20), before anything is expanded.
  EXPECT_EQ(load_error(laughs(5, false) + kBlock), "");
  for (int levels = 6; levels <= 9; ++levels)
    EXPECT_EQ(load_error(laughs(levels, false) + kBlock),
              "test.yaml:7:44: error: the aliases expand to more than 1048576 nodes: an alias "
              "bomb?")
        << levels;
  // The same limits for a --set value (300 bytes) and a sweep's values.
  for (int levels = 6; levels <= 9; ++levels) {
    const std::string bomb = laughs(levels, true);
    try {
      parse_override_value(bomb, "c.value=" + bomb);
      ADD_FAILURE() << "a --set alias bomb was accepted";
    } catch (const DiagramError& e) {
      EXPECT_EQ(std::string(e.what()), "--set c.value=" + bomb +
                                           ": error: value is not valid YAML: the aliases expand "
                                           "to more than 1048576 nodes: an alias bomb?");
    }
  }
  write_scratch_file("laughs_diagram.yaml", kBlock);
  const std::string sweep = write_scratch_file(
      "laughs_sweep.yaml",
      "diagram: laughs_diagram.yaml\nruns:\n  - {c.value: " + laughs(7, true) + "}\n");
  try {
    load_sweep(sweep);
    ADD_FAILURE() << "a sweep's alias bomb was accepted";
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "error: the aliases expand to more than 1048576 nodes: an alias bomb?"),
              std::string::npos)
        << e.what();
  }
}

TEST(HostileInput, ALargeHonestDiagramIsNotTakenForAnAliasBomb) {
  // 2*10^5 blocks, 11 MB and about 2.2 million nodes, no alias: bounded by the size of the
  // text, not by the limit on what aliases add.
  std::string text = "blocks:\n";
  text.reserve(12u << 20);
  for (int b = 0; b < 200000; ++b)
    text += "  block_" + std::to_string(b) + ": {type: constant, value: [1.0, 2.0, 3.0]}\n";
  ASSERT_GT(text.size(), 10u << 20);
  const DiagramSpec spec = load_diagram_text(text, "large.yaml");
  EXPECT_EQ(spec.blocks.size(), 200000u);
}

TEST(HostileInput, AnOversizedDocumentIsRefusedAtOnce) {
  const std::string big = kBlock + "# " + std::string(33u << 20, 'x') + "\n";
  EXPECT_EQ(load_error(big), "test.yaml: error: the file has " + std::to_string(big.size()) +
                                 " bytes, more than the 33554432 a diagram or sweep may have");
}

TEST(HostileInput, AGridOfTenToTheTenRunsIsRefusedBeforeItIsExpanded) {
  write_scratch_file("one.yaml", kBlock);
  std::string grid = "diagram: one.yaml\ngrid:\n";
  for (int axis = 0; axis < 10; ++axis)
    grid += "  p" + std::to_string(axis) + ": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]\n";
  const std::string path = write_scratch_file("huge.yaml", grid);
  const auto start = std::chrono::steady_clock::now();
  try {
    load_sweep(path);
    FAIL() << "a grid of 10^10 runs was accepted";
  } catch (const DiagramError& e) {
    EXPECT_EQ(std::string(e.what()),
              path +
                  ":3:3: error: the grid has more than 1000000 runs (the product of its axes' "
                  "lengths); split it into several sweeps");
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(HostileInput, DurationsMustBeFiniteAndBounded) {
  const std::string diagram = write_scratch_file("short.yaml", kBlock);
  const auto huge = run_tandem("run " + diagram + " --no-log --duration 1e300");
  EXPECT_EQ(huge.code, 2);
  EXPECT_EQ(huge.err,
            "--duration 1e+300: error: the duration 1e+300 s at 1000 Hz is more than the "
            "1099511627776 ticks a run may have (2^40: 35 years at 1 kHz)\n");
  const auto not_a_number = run_tandem("run " + diagram + " --no-log --duration nan");
  EXPECT_EQ(not_a_number.code, 2);
  EXPECT_EQ(not_a_number.err,
            "--duration: error: expected a finite, non-negative number of seconds\n");
  EXPECT_EQ(compile_error("duration: 1e300\n" + kBlock),
            "test.yaml:1:11: error: the duration 1e+300 s at 1000 Hz is more than the "
            "1099511627776 ticks a run may have (2^40: 35 years at 1 kHz)");
}

TEST(HostileInput, HugePeriodsAndElementsAreRefusedNotOverflowed) {
  EXPECT_EQ(compile_error("blocks:\n  g: {type: gain, k: 1, period: 1e300}\n  c: {type: constant, "
                          "value: 1}\nwires:\n  - c.y -> g.u\n"),
            "test.yaml:2:33: error: block 'g': period 1e+300 s is more than the 1099511627776 "
            "ticks a run may have");
  EXPECT_EQ(load_error(kBlock + "metrics:\n  m: {of: \"c.y[99999999999]\", kind: max}\n"),
            "test.yaml:4:11: error: element 99999999999 of 'c.y' is too large");
}

TEST(HostileInput, ALogInAFolderThatDoesNotExistIsBadInputAtLog) {
  const std::string diagram = write_scratch_file(
      "nodir.yaml", kBlock + "log: {file: no_such_folder/x.csv, signals: [c.y]}\n");
  const auto from_diagram = run_tandem("run " + diagram);
  EXPECT_EQ(from_diagram.code, 2);
  EXPECT_EQ(from_diagram.err,
            diagram + ":3:6: error: the log's folder 'no_such_folder' does not exist\n");
  const auto from_option = run_tandem("run " + diagram + " --log nope/x.csv");
  EXPECT_EQ(from_option.code, 2);
  EXPECT_EQ(from_option.err, "--log nope/x.csv: error: the log's folder 'nope' does not exist\n");
}

}  // namespace
}  // namespace tandem
