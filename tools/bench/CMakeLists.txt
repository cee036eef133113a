add_executable(tandem_bench bench_simulator.cpp figure8_direct.cpp)
target_link_libraries(tandem_bench PRIVATE tandem_blocks_whole benchmark::benchmark Threads::Threads)
target_compile_definitions(tandem_bench PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
