cmake_minimum_required(VERSION 3.25)
project(tandem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TANDEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TANDEM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TANDEM_BUILD_PYTHON "Build the Python module (pybind11, docs/python.md)" ON)
option(TANDEM_BUILD_FUZZERS "Build the libFuzzer targets (clang only; see the fuzz preset)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
# libzip by pkg-config: Debian's CMake package for it also wants its command-line tools.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)
find_package(muparser REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# cpp-httplib, the live scope's server. Debian's is built as a library (httplib.h declares,
# libcpp-httplib.so defines), with the feature macros of its pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# libmatio writes MAT-file logs; 1.5.17 or newer appends to MAT 7.3 (HDF5) variables. Debian's
# libmatio-dev has matio.pc; without pkg-config the library and header are searched for.
pkg_check_modules(MATIO QUIET IMPORTED_TARGET matio>=1.5.17)
add_library(tandem_matio INTERFACE)
if(TARGET PkgConfig::MATIO)
  target_link_libraries(tandem_matio INTERFACE PkgConfig::MATIO)
  # Built with HDF5 (it writes MAT 7.3): the framework calls HDF5 once too (mat_logger.cpp).
  if(MATIO_LIBRARIES MATCHES "hdf5")
    target_compile_definitions(tandem_matio INTERFACE TANDEM_MATIO_HDF5=1)
  endif()
else()
  find_library(TANDEM_MATIO_LIBRARY matio)
  find_path(TANDEM_MATIO_INCLUDE_DIR matio.h)
  if(NOT TANDEM_MATIO_LIBRARY OR NOT TANDEM_MATIO_INCLUDE_DIR)
    message(FATAL_ERROR "libmatio (1.5.17 or newer) not found: install libmatio-dev")
  endif()
  target_link_libraries(tandem_matio INTERFACE ${TANDEM_MATIO_LIBRARY})
  target_include_directories(tandem_matio INTERFACE ${TANDEM_MATIO_INCLUDE_DIR})
endif()

# The framework does not link the libraries only some runs use: it loads them with dlopen when
# a run needs them (framework/load: OptionalLibrary), so that a start does not pay for loading
# HDF5's tree of libraries, or OpenSSL's. tandem_optional_soname(VAR lib) sets VAR to the
# soname of library `lib` (what dlopen is given) as the linker would record it.
function(tandem_optional_soname var library)
  find_library(TANDEM_${var}_FILE NAMES ${library} REQUIRED)
  execute_process(COMMAND objdump -p ${TANDEM_${var}_FILE} OUTPUT_VARIABLE dynamic
                  RESULT_VARIABLE failed)
  if(failed OR NOT dynamic MATCHES "SONAME +([^ \n]+)")
    message(FATAL_ERROR "cannot read the soname of ${TANDEM_${var}_FILE}")
  endif()
  set(${var} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()
tandem_optional_soname(TANDEM_MATIO_SONAME matio)
# libmatio's header and definitions only, for the framework's MAT logger (which loads it).
add_library(tandem_matio_header INTERFACE)
target_include_directories(tandem_matio_header INTERFACE ${MATIO_INCLUDE_DIRS}
                           ${TANDEM_MATIO_INCLUDE_DIR})
target_compile_definitions(tandem_matio_header INTERFACE
                           TANDEM_MATIO_SONAME="${TANDEM_MATIO_SONAME}")
if(MATIO_LIBRARIES MATCHES "hdf5")
  target_compile_definitions(tandem_matio_header INTERFACE TANDEM_MATIO_HDF5=1)
endif()

# -Wno-restrict: GCC 12 reports false positives inside std::string concatenation (GCC bug 105329);
# clang has no such warning (and warns about the option).
add_compile_options(-Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
# -fno-math-errno: nothing here reads errno after a math function, and without it the compiler
# must treat sin, cos, sqrt ... as writing memory, so it can neither merge the same call made
# twice (a rotation built twice from one angle) nor use the sqrt instruction alone. The values
# are the same: the same libm functions compute them.
add_compile_options(-fno-math-errno)

# --- framework: the runtime, laid out by stage (framework/CMakeLists.txt): one shared library
include(GNUInstallDirs)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_subdirectory(framework)

# --- blocks: the built-in library; registered by static initialisers, so linked whole
file(GLOB_RECURSE TANDEM_BLOCK_SOURCES CONFIGURE_DEPENDS blocks/*.cpp)
add_library(tandem_blocks STATIC ${TANDEM_BLOCK_SOURCES})
# Position-independent: the Python module (a shared object) links the blocks too.
set_target_properties(tandem_blocks PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The fmu block: libzip unpacks an FMU, pugixml reads its modelDescription.xml, dlopen loads it.
# libzip is loaded when the first FMU is unpacked (OptionalLibrary); only its header is used here.
tandem_optional_soname(TANDEM_LIBZIP_SONAME zip)
target_link_libraries(tandem_blocks PUBLIC tandem_framework PRIVATE muparser::muparser
                      pugixml::pugixml spdlog::spdlog fmt::fmt ${CMAKE_DL_LIBS})
target_include_directories(tandem_blocks PRIVATE ${LIBZIP_INCLUDE_DIRS})
target_compile_definitions(tandem_blocks PRIVATE TANDEM_LIBZIP_SONAME="${TANDEM_LIBZIP_SONAME}")
target_include_directories(tandem_blocks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/blocks)
add_library(tandem_blocks_whole INTERFACE)
target_link_libraries(tandem_blocks_whole INTERFACE
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,tandem_blocks>" muparser::muparser tandem_framework
  pugixml::pugixml spdlog::spdlog fmt::fmt ${CMAKE_DL_LIBS})

# --- the command line
file(GLOB TANDEM_CLI_SOURCES CONFIGURE_DEPENDS tools/tandem/*.cpp)
list(REMOVE_ITEM TANDEM_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tools/tandem/scope_server.cpp)
add_executable(tandem ${TANDEM_CLI_SOURCES})
target_link_libraries(tandem PRIVATE tandem_blocks_whole CLI11::CLI11 spdlog::spdlog fmt::fmt
                                     nlohmann_json::nlohmann_json Threads::Threads)
# The live scope's HTTP server: a module of its own, loaded by `tandem run --scope` only, so that
# cpp-httplib and OpenSSL are not loaded at every start (tools/tandem/live_scope.hpp).
add_library(tandem_scope MODULE tools/tandem/scope_server.cpp)
target_link_libraries(tandem_scope PRIVATE tandem_framework fmt::fmt nlohmann_json::nlohmann_json
                                           PkgConfig::HTTPLIB Threads::Threads)
set_target_properties(tandem_scope PROPERTIES PREFIX "lib" INSTALL_RPATH "$ORIGIN")
add_dependencies(tandem tandem_scope)
# Installed, bin/tandem finds the framework in ../lib (the build tree uses absolute paths).
file(RELATIVE_PATH TANDEM_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(tandem PROPERTIES INSTALL_RPATH "$ORIGIN/${TANDEM_BIN_TO_LIB}")
target_compile_definitions(tandem PRIVATE TANDEM_BIN_TO_LIB="${TANDEM_BIN_TO_LIB}")
# `tandem plot` runs tools/tandem_plot.py: installed as <prefix>/share/tandem/tandem_plot.py,
# found from bin/tandem by this relative path; in the build tree, at its source path.
file(RELATIVE_PATH TANDEM_BIN_TO_DATA ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR})
target_compile_definitions(tandem PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          TANDEM_BIN_TO_DATA="${TANDEM_BIN_TO_DATA}")

# --- the live scope's page (`tandem run --scope`): tools/scope/scope.html and scope.js, and uPlot
# (npm, pinned by tools/scope/package-lock.json, installed into tools/scope/node_modules by
# tools/install-dependencies.sh), copied to share/tandem/scope beside bin/, in the build tree as
# in the install prefix; bin/tandem serves them from ../share/tandem/scope.
set(TANDEM_SCOPE_BUILD_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/tandem/scope)
set(TANDEM_UPLOT_DIST ${CMAKE_CURRENT_SOURCE_DIR}/tools/scope/node_modules/uplot/dist)
set(TANDEM_SCOPE_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/tools/scope/scope.html=scope.html
    ${CMAKE_CURRENT_SOURCE_DIR}/tools/scope/scope.js=scope.js)
if(EXISTS ${TANDEM_UPLOT_DIST}/uPlot.iife.min.js)
  list(APPEND TANDEM_SCOPE_FILES ${TANDEM_UPLOT_DIST}/uPlot.iife.min.js=uplot.iife.min.js
                                 ${TANDEM_UPLOT_DIST}/uPlot.min.css=uplot.min.css)
else()
  message(WARNING "uPlot is not in tools/scope/node_modules: `tandem run --scope` will refuse to "
                  "start; run tools/install-dependencies.sh, then cmake again")
endif()
set(TANDEM_SCOPE_OUTPUTS)
foreach(entry ${TANDEM_SCOPE_FILES})
  string(REPLACE "=" ";" pair ${entry})
  list(GET pair 0 source)
  list(GET pair 1 name)
  add_custom_command(OUTPUT ${TANDEM_SCOPE_BUILD_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${source} ${TANDEM_SCOPE_BUILD_DIR}/${name}
                     DEPENDS ${source} COMMENT "scope page: ${name}")
  list(APPEND TANDEM_SCOPE_OUTPUTS ${TANDEM_SCOPE_BUILD_DIR}/${name})
endforeach()
add_custom_target(tandem_scope_page DEPENDS ${TANDEM_SCOPE_OUTPUTS})
add_dependencies(tandem tandem_scope_page)
file(RELATIVE_PATH TANDEM_BIN_TO_SCOPE ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/tandem/scope)
target_compile_definitions(tandem PRIVATE TANDEM_SCOPE_RELATIVE_TO_BIN="${TANDEM_BIN_TO_SCOPE}")

# --- install: headers, the framework library, the command and the CMake package `tandem`, so
# that a plugin project does find_package(tandem CONFIG) and links tandem::framework
include(CMakePackageConfigHelpers)
set(TANDEM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tandem)
install(TARGETS tandem_framework tandem EXPORT tandemTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS tandem_scope LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(stage ${TANDEM_STAGES})
  install(DIRECTORY framework/${stage}/include/tandem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES tools/tandem_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/tandem)
install(FILES ${TANDEM_SCOPE_OUTPUTS} DESTINATION ${CMAKE_INSTALL_DATADIR}/tandem/scope)
install(EXPORT tandemTargets NAMESPACE tandem:: DESTINATION ${TANDEM_CMAKE_DIR})
configure_package_config_file(cmake/tandemConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tandemConfig.cmake INSTALL_DESTINATION ${TANDEM_CMAKE_DIR})
# The plugin API may change with any 0.x minor version (see TANDEM_PLUGIN_API_VERSION).
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tandemConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tandemConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tandemConfigVersion.cmake
        DESTINATION ${TANDEM_CMAKE_DIR})

# --- the Python module `tandem` (python/)
if(TANDEM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(TANDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TANDEM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TANDEM_BUILD_FUZZERS needs clang (libFuzzer); use the fuzz preset")
  endif()
  add_subdirectory(tests/fuzz)
endif()
if(TANDEM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tools/bench)
endif()
