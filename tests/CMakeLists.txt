find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB TANDEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(tandem_tests ${TANDEM_TEST_SOURCES} harness.cpp)
target_link_libraries(tandem_tests PRIVATE tandem_blocks_whole GTest::gtest_main)
target_compile_definitions(tandem_tests PRIVATE
  TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(tandem_tests tandem)
gtest_discover_tests(tandem_tests DISCOVERY_TIMEOUT 60)

# Counts heap allocations while diagrams step; interposes malloc, so it is a program of its own.
add_executable(tandem_no_allocation_tests no_allocation/test_no_allocation.cpp)
target_link_libraries(tandem_no_allocation_tests PRIVATE tandem_blocks_whole GTest::gtest_main)
target_compile_definitions(tandem_no_allocation_tests PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tandem_no_allocation_tests DISCOVERY_TIMEOUT 60)
