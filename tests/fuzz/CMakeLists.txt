# --- fuzzing (TANDEM_BUILD_FUZZERS, the `fuzz` preset): libFuzzer targets, clang only. The
# libraries are built with -fsanitize=fuzzer-no-link (coverage) by the preset's flags; only the
# target links libFuzzer's main with -fsanitize=fuzzer. tools/fuzz builds and runs them.
add_executable(fuzz_diagram fuzz_diagram.cpp)
target_link_libraries(fuzz_diagram PRIVATE tandem_blocks_whole)
target_compile_options(fuzz_diagram PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_diagram PRIVATE -fsanitize=fuzzer)

# The seed corpus (every diagram under diagrams/ and the diagram texts of the error tests) and a
# copy of diagrams/ to run in, so that the seeds' `extends:` and subsystem files resolve.
find_program(TANDEM_FUZZ_PYTHON3 python3 REQUIRED)
add_custom_target(fuzz_corpus
  COMMAND ${TANDEM_FUZZ_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Collecting the seed corpus of fuzz_diagram"
  VERBATIM)
add_dependencies(fuzz_diagram fuzz_corpus)
