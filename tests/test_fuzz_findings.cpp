// What fuzzing the loader and compiler found (tests/fuzz/fuzz_diagram.cpp, run by tools/fuzz):
// each input, kept byte for byte under tests/fuzz/findings/ as libFuzzer wrote it, is loaded
// and compiled as the fuzzer does (named fuzz.yaml) and must now be refused with a located
// DiagramError instead of hanging or crashing.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "tandem/compiler.hpp"
#include "tandem/loader.hpp"

namespace tandem {
namespace {

std::string finding(const std::string& name) {
  std::ifstream in(std::string(TANDEM_SOURCE_DIR) + "/tests/fuzz/findings/" + name,
                   std::ios::binary);
  EXPECT_TRUE(in) << "no finding " << name;
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// The errors loading and compiling `text` as fuzz_diagram does throws, each as
/// "FILE:LINE:COL: error: MESSAGE"; checks it took under a second (a guard against hangs).
std::vector<std::string> errors_of(const std::string& text) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> errors;
  try {
    compile(load_diagram_text(text, "fuzz.yaml"));
    ADD_FAILURE() << "the input compiled";
  } catch (const DiagramError& e) {
    for (const auto& error : e.errors()) errors.push_back(error.what());
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  return errors;
}

// `, I])sfls`: yaml-cpp 0.7 does not consume a ',' outside a flow collection and returned the
// same empty document forever, so the check of every document never ended (a timeout).
TEST(FuzzFindings, ACommaOutsideAFlowCollectionIsMalformedNotALoop) {
  const std::string text = finding("timeout-e2df048bbbc0e4348875d09fed1ada7155f11841");
  ASSERT_EQ(text, ", I])sfls\n");
  EXPECT_EQ(errors_of(text),
            std::vector<std::string>{"fuzz.yaml:1:1: error: malformed YAML: ',' outside a flow "
                                     "collection ([a, b] or {a: 1, b: 2})"});
  // The same after a document: yaml-cpp reads the map, then loops on the ",".
  EXPECT_EQ(errors_of("{blocks: {c: {type: constant, value: 1}}},\n"),
            std::vector<std::string>{"fuzz.yaml:1:42: error: malformed YAML: ',' outside a flow "
                                     "collection ([a, b] or {a: 1, b: 2})"});
}

}  // namespace
}  // namespace tandem
