find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB TANDEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(tandem_tests ${TANDEM_TEST_SOURCES} harness.cpp)
target_link_libraries(tandem_tests PRIVATE tandem_blocks_whole GTest::gtest_main
                                           nlohmann_json::nlohmann_json tandem_matio)
# The solver tests compare tandem's internal solvers (framework/solve/src) with ARKODE's own.
target_include_directories(tandem_tests PRIVATE ${TANDEM_FRAMEWORK_PRIVATE_INCLUDES})
target_link_libraries(tandem_tests PRIVATE SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
target_compile_definitions(tandem_tests PRIVATE
  TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(tandem_tests tandem)
# test_figure8_direct.cpp compares the hand-written Figure 8 loop of the benchmarks with a run.
# test_minor_steps.cpp does the same for impedance_friction.yaml.
target_sources(tandem_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench/figure8_direct.cpp
                                    ${PROJECT_SOURCE_DIR}/tools/bench/impedance_friction_direct.cpp)
target_include_directories(tandem_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench)
gtest_discover_tests(tandem_tests DISCOVERY_TIMEOUT 60)

# Counts heap allocations while diagrams step; interposes malloc, so it is a program of its own,
# and not built under the sanitizers, which replace malloc themselves.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_executable(tandem_no_allocation_tests no_allocation/test_no_allocation.cpp)
  target_link_libraries(tandem_no_allocation_tests PRIVATE tandem_blocks_whole GTest::gtest_main
                                                           tandem_matio)
  target_compile_definitions(tandem_no_allocation_tests PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_sources(tandem_no_allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench/figure8_direct.cpp)
  target_include_directories(tandem_no_allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench)
  gtest_discover_tests(tandem_no_allocation_tests DISCOVERY_TIMEOUT 60)
endif()

# --- plugins: small test plugins, each a MODULE library like a real one, for test_plugins.cpp
set(TANDEM_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_library(tandem_test_plugin_scale MODULE plugins/scale_plugin.cpp)
add_library(tandem_test_plugin_scale_twin MODULE plugins/scale_plugin.cpp)
add_library(tandem_test_plugin_clash MODULE plugins/clash_plugin.cpp)
add_library(tandem_test_plugin_other_version MODULE plugins/other_version_plugin.cpp)
add_library(tandem_test_plugin_no_entry MODULE plugins/no_entry_plugin.cpp)
add_library(tandem_test_plugin_faulty MODULE plugins/faulty_plugin.cpp)
add_library(tandem_test_plugin_crash MODULE plugins/crash_plugin.cpp)
foreach(plugin scale scale_twin clash other_version no_entry faulty crash)
  set_target_properties(tandem_test_plugin_${plugin} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${TANDEM_TEST_PLUGIN_DIR})
  if(NOT plugin STREQUAL "no_entry")
    target_link_libraries(tandem_test_plugin_${plugin} PRIVATE tandem_framework)
  endif()
  add_dependencies(tandem_tests tandem_test_plugin_${plugin})
endforeach()
target_compile_definitions(tandem_tests PRIVATE TANDEM_TEST_PLUGIN_DIR="${TANDEM_TEST_PLUGIN_DIR}")

# The example plugin, built as an outside project would: install tandem into a temporary
# prefix, configure and build plugins/example against it, run its diagram with bin/tandem.
add_test(NAME plugin_example_build
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_example_build.sh ${CMAKE_COMMAND}
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/plugins/example ${CMAKE_CXX_COMPILER})
set_tests_properties(plugin_example_build PROPERTIES TIMEOUT 600 LABELS plugin)

# --- editor support: the diagram schema against every diagram (Debian's python3-jsonschema and
# python3-yaml, which /usr/bin/python3 has and a pyenv python3 may not), and docs/blocks.md
# against `tandem blocks --markdown`. `ctest -R Schema` runs these and the Schema.* gtests.
find_program(TANDEM_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(TANDEM_SYSTEM_PYTHON3 python3)
add_test(NAME Schema.validates_diagrams
         COMMAND ${TANDEM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_diagrams.py
                 $<TARGET_FILE:tandem> ${PROJECT_SOURCE_DIR})
add_test(NAME Schema.blocks_doc_up_to_date
         COMMAND ${TANDEM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_blocks_doc.py
                 $<TARGET_FILE:tandem> ${PROJECT_SOURCE_DIR})

# --- the user-study statistics and figures (tools/study, tools/analyze-study) on a synthetic
# sweep; Debian's python3-numpy, -scipy, -pandas, -statsmodels, -matplotlib, -yaml.
add_test(NAME study_statistics
         COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/study
                 -p "test_*.py")
set_tests_properties(study_statistics PROPERTIES TIMEOUT 120 LABELS study)

# --- `tandem plot` (tools/tandem_plot.py) on logs of the shipped diagrams, headless (Agg), and
# its MAT reader on v5 and v7.3 files; Debian's python3-matplotlib, -numpy, -scipy, -h5py. The
# install test installs tandem into a temporary prefix to check bin/tandem finds share/tandem.
add_test(NAME plot_tandem_plot
         COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/plot
                 -p "test_*.py")
set(TANDEM_PLOT_TEST_ENVIRONMENT MPLBACKEND=Agg TANDEM_BINARY=$<TARGET_FILE:tandem>
    TANDEM_CMAKE=${CMAKE_COMMAND} TANDEM_BUILD_DIR=${PROJECT_BINARY_DIR})
set_tests_properties(plot_tandem_plot PROPERTIES TIMEOUT 120 LABELS plot
  ENVIRONMENT "${TANDEM_PLOT_TEST_ENVIRONMENT}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")

# --- MAT-file logs as Python reads them: a short Figure 8 run logged to .mat and .csv, the MAT
# file loaded with h5py (7.3) or scipy.io.loadmat (5) and compared value for value (Debian's
# python3-h5py, -numpy, -scipy). `ctest -L mat` runs it.
add_test(NAME MatLog.python_reads_what_the_csv_holds
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mat/test_mat_log.py
                 $<TARGET_FILE:tandem> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mat_scratch)
set_tests_properties(MatLog.python_reads_what_the_csv_holds PROPERTIES TIMEOUT 120 LABELS mat)

# --- the editor, as an editor uses it: yaml-language-server (npm, installed into tests/editor by
# tools/install-dependencies.sh) driven over stdio with the schema of `tandem schema`.
find_program(TANDEM_NODE node)
if(TANDEM_NODE)
  add_test(NAME Editor.language_server
           COMMAND ${TANDEM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/editor/lsp_diagram_test.js
                   $<TARGET_FILE:tandem> $<TARGET_FILE:tandem_test_plugin_scale>
                   ${CMAKE_CURRENT_BINARY_DIR}/editor_scratch)
  set_tests_properties(Editor.language_server PROPERTIES TIMEOUT 120 LABELS editor)
else()
  message(WARNING "node not found: the language-server test (Editor.language_server) is not run")
endif()

# --- the live scope in a browser: `tandem run diagrams/figure8_wpra.yaml --realtime --scope 0`,
# its page opened during the run in Debian's Chromium, driven by playwright-core (npm, installed
# into tests/browser by tools/install-dependencies.sh); the screenshot goes to the build tree
# (docs/figures/scope.png is made the same way, see scope_test.js).
if(TANDEM_NODE AND EXISTS /usr/bin/chromium)
  add_test(NAME Browser.scope
           COMMAND ${TANDEM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/scope_test.js
                   $<TARGET_FILE:tandem> ${PROJECT_SOURCE_DIR}/diagrams/figure8_wpra.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/scope.png ${CMAKE_CURRENT_BINARY_DIR}/browser_scratch)
  set_tests_properties(Browser.scope PROPERTIES TIMEOUT 120 LABELS browser)
else()
  message(WARNING "node or /usr/bin/chromium not found: the scope's browser test (Browser.scope) "
                  "is not run")
endif()

# --- faults: signals during a run, a full disk, two writers of one log (tests/faults).
add_test(NAME Faults.signals_full_disk_and_locks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/test_faults.sh $<TARGET_FILE:tandem>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/faults_scratch)
set_tests_properties(Faults.signals_full_disk_and_locks PROPERTIES TIMEOUT 120 LABELS faults)
# --- sweeps: SIGKILL and --resume, SIGINT/SIGTERM, /dev/full, --merge checks, --isolate.
add_test(NAME Faults.sweep_kill_resume_merge_isolate
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/test_sweep_faults.sh $<TARGET_FILE:tandem>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_faults_scratch
                 $<TARGET_FILE:tandem_test_plugin_faulty>)
set_tests_properties(Faults.sweep_kill_resume_merge_isolate PROPERTIES TIMEOUT 300 LABELS faults)

# --- a sweep as a Slurm job array on a one-node Slurm the test starts and stops (Debian's
# slurm-wlm and munge, as root): a cancelled task, its resubmission, the merge. `ctest -L slurm`.
add_test(NAME Slurm.job_array_cancelled_task_resubmitted_and_merged
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_array.sh $<TARGET_FILE:tandem>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_scratch)
set_tests_properties(Slurm.job_array_cancelled_task_resubmitted_and_merged PROPERTIES
  TIMEOUT 180 LABELS slurm RUN_SERIAL TRUE)

# --- fuzzing: `tools/fuzz 60` (builds the fuzz preset in build-fuzz/ with clang++-14 and
# libFuzzer, then fuzzes the loader and compiler for 60 s) as a ctest test, only when
# TANDEM_RUN_FUZZ_TEST is ON: it is a second full build, so plain `ctest` does not run it.
# tools/run-tests runs tools/fuzz itself.
option(TANDEM_RUN_FUZZ_TEST "Register tools/fuzz 60 as the ctest test fuzz_diagram (label fuzz)"
       OFF)
if(TANDEM_RUN_FUZZ_TEST)
  add_test(NAME fuzz_diagram COMMAND bash ${PROJECT_SOURCE_DIR}/tools/fuzz 60)
  set_tests_properties(fuzz_diagram PROPERTIES TIMEOUT 900 LABELS fuzz)
endif()

# --- the robot link: Figure 8 split in two processes over UDP loopback (diagrams/hil,
# tools/run-hil), in lockstep, 8 s of the course, against figure8_transport_delay.yaml (exactly)
# and figure8.yaml (within the tolerance the delay explains). Ports are picked free at run time.
add_test(NAME Hil.lockstep_split_figure8_against_single_process
         COMMAND ${TANDEM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/hil/test_hil_lockstep.py
                 $<TARGET_FILE:tandem> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/hil_scratch 8)
set_tests_properties(Hil.lockstep_split_figure8_against_single_process PROPERTIES
  TIMEOUT 120 LABELS hil)
# --- wake-up latency: tools/compare-latency for 2 s per run (cyclictest from Debian's rt-tests,
# and tandem --realtime, each at normal priority and SCHED_FIFO). Alone, so that it measures the
# machine and not the other tests. `ctest -L realtime`.
add_test(NAME Realtime.compare_latency_short_run
         COMMAND ${TANDEM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/hil/test_compare_latency.py
                 $<TARGET_FILE:tandem> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/latency_scratch)
set_tests_properties(Realtime.compare_latency_short_run PROPERTIES
  TIMEOUT 60 LABELS realtime RUN_SERIAL TRUE)

# --- docs (issue 18): README.md and docs/**/*.md against the code (tests/docs/run_doc_blocks.py,
# Python's standard library only). docs_runnable_blocks runs every ```sh runnable block, each in
# an empty temporary folder with build/bin on PATH and TANDEM_SOURCE set; docs_plugin_walkthrough
# checks that every block after `<!-- file: PATH -->` (the plugin walk-through of docs/plugins.md
# among them) equals that file byte for byte; docs_links that every relative link leads to a file
# and heading that exist. `ctest -L docs` runs the three.
add_test(NAME docs_runnable_blocks
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_blocks.py
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
add_test(NAME docs_plugin_walkthrough
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_blocks.py --quoted-files
                 ${PROJECT_SOURCE_DIR})
add_test(NAME docs_links
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_blocks.py --links
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_runnable_blocks docs_plugin_walkthrough docs_links PROPERTIES
  TIMEOUT 120 LABELS docs)
# --- end of docs
# --- the embedding example of docs/user-guide.md (docs/examples/embed_msd.cpp): built against
# the framework, run, and each of its five results checked against the closed form.
add_executable(docs_embed_msd ${PROJECT_SOURCE_DIR}/docs/examples/embed_msd.cpp)
target_link_libraries(docs_embed_msd PRIVATE tandem_blocks_whole)
add_test(NAME docs_embed_example
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_embed_example.py
                 $<TARGET_FILE:docs_embed_msd>)
set_tests_properties(docs_embed_example PROPERTIES TIMEOUT 60 LABELS docs)
# --- the framework's stages (framework/CMakeLists.txt): a stage sees only its own headers and
# those below it. The model stage's include folders, as its object library gets them, compile
# the model's own header and refuse the compiler's.
add_test(NAME Layout.a_stage_cannot_include_a_later_stage
         COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER}
                 "-DINCLUDES=$<TARGET_PROPERTY:tandem_model,INTERFACE_INCLUDE_DIRECTORIES>"
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/layout/model_includes_compiler.cpp
                 -DCONTROL=${CMAKE_CURRENT_SOURCE_DIR}/layout/model_includes_value.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layout/expect_include_failure.cmake)
set_tests_properties(Layout.a_stage_cannot_include_a_later_stage PROPERTIES TIMEOUT 60)

# --- the live scope marks events: the bouncing ball's /events stream read as a page reads it
add_test(NAME scope_marks_events
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scope/test_scope_events.py
                 $<TARGET_FILE:tandem> ${PROJECT_SOURCE_DIR})
set_tests_properties(scope_marks_events PROPERTIES TIMEOUT 60 LABELS scope)

# --- the Python module (python/, docs/python.md): pytest (Debian's python3-pytest) on
# build/python, one ctest per file, label `python` (ctest -L python). The threads' timing test
# runs alone (RUN_SERIAL), so that the other tests do not take its second core.
if(TANDEM_BUILD_PYTHON)
  file(GLOB TANDEM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${TANDEM_PYTHON_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" test_name ${test_name})
    add_test(NAME python.${test_name}
             COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${test_name} PROPERTIES TIMEOUT 300 LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TANDEM_SOURCE=${PROJECT_SOURCE_DIR};TANDEM_BINARY=$<TARGET_FILE:tandem>;TANDEM_TEST_PLUGIN_DIR=${TANDEM_TEST_PLUGIN_DIR}")
  endforeach()
  set_tests_properties(python.threads_and_interrupts PROPERTIES RUN_SERIAL TRUE)
  add_test(NAME python.install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/install_check.sh ${CMAKE_COMMAND}
                   ${PROJECT_BINARY_DIR} ${TANDEM_PYTHON_INSTALL_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.install PROPERTIES TIMEOUT 300 LABELS python)
endif()

# `tandem graph` of every diagram renders with Graphviz, every wire an edge (Debian's dot).
find_program(TANDEM_DOT dot)
if(TANDEM_DOT)
  add_test(NAME graph.renders_every_diagram
           COMMAND ${TANDEM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/graph/test_graph_renders.py
                   $<TARGET_FILE:tandem> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/graph_scratch)
  set_tests_properties(graph.renders_every_diagram PROPERTIES TIMEOUT 300 LABELS graph)
endif()

add_subdirectory(fmu)
