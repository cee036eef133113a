add_executable(tandem_bench bench_simulator.cpp bench_sweep.cpp bench_fmu.cpp figure8_direct.cpp
                            impedance_friction_direct.cpp)
target_link_libraries(tandem_bench PRIVATE tandem_blocks_whole benchmark::benchmark Threads::Threads)
# bench_fmu.cpp runs the test FMUs (tests/fmu).
target_compile_definitions(tandem_bench PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           TANDEM_TEST_FMU_DIR="${PROJECT_BINARY_DIR}/tests/fmu")
add_dependencies(tandem_bench tandem_test_fmus)

# How load and compile scale with the number of blocks (generated chains, each phase timed, the
# memory the compiled diagram keeps): a program of its own, not Google Benchmark, since each
# size runs once in a fresh process. `tandem check` is timed on the same files.
add_executable(tandem_scale_bench scale_bench.cpp)
target_link_libraries(tandem_scale_bench PRIVATE tandem_blocks_whole)
target_compile_definitions(tandem_scale_bench PRIVATE TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(tandem_scale_bench tandem)
