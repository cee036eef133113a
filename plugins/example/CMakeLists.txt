# An example tandem plugin: a shared library of blocks built against an installed tandem.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/tandem/is/installed
#   cmake --build build
#   TANDEM_PLUGIN_PATH=build tandem run diagrams/example.yaml
cmake_minimum_required(VERSION 3.25)
project(tandem_example_plugin VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# tandem::framework brings the headers, C++20 and the library the blocks' code calls into.
find_package(tandem 0.1 CONFIG REQUIRED)

# A MODULE library is meant to be opened with dlopen, never linked to: libexample_blocks.so.
add_library(example_blocks MODULE example_plugin.cpp)
target_link_libraries(example_blocks PRIVATE tandem::framework)
target_compile_options(example_blocks PRIVATE -Wall -Wextra)

# `ctest` in the build folder runs the example diagram with the installed tandem.
enable_testing()
add_test(NAME example_diagram
         COMMAND tandem::tandem run ${CMAKE_CURRENT_SOURCE_DIR}/diagrams/example.yaml --no-log)
set_tests_properties(example_diagram PROPERTIES
  ENVIRONMENT "TANDEM_PLUGIN_PATH=$<TARGET_FILE_DIR:example_blocks>")
