# The framework, laid out by stage. Each stage is a folder and an object library: its headers in
# STAGE/include (tandem/ for the block and plugin API, tandem/embed/ for embedding tandem), its
# sources and private headers in STAGE/src. A stage sees only its own headers and those of the
# stages it depends on below, so that an include that runs against the order fails the build.
# All stages together are one shared library, tandem_framework: the program and the plugins it
# loads share one copy of it (one block registry, the framework functions a plugin calls).
#
#   model     block, declarations, parameters, registry, value tree, diagram spec
#   load      YAML reader, loader, builder, plugin loader, sweep spec       (model)
#   compile   compiler, passes, graph, run instances                         (model, load)
#   solve     the Solver interface and factory, RK, ERK, ESDIRK, CVODE       (model)
#   record    log writer, CSV, MAT, durable file, row queue                   (compile)
#   realtime  pacer, scheduling, latency histogram                            (model)
#   run       simulator, schedule, interruption, scope buffer                 (compile, solve, record, realtime)
#   sweep     sweep model, runner, isolated runs, table and merge, resume     (run, load)
#   describe  block catalog, diagram schema                                   (model, load)

set(TANDEM_STAGES)
function(tandem_stage name)
  cmake_parse_arguments(STAGE "" "" "DEPENDS;PRIVATE" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/*.cpp)
  add_library(tandem_${name} OBJECT ${sources})
  set_target_properties(tandem_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_features(tandem_${name} PUBLIC cxx_std_20)
  target_include_directories(tandem_${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src)
  # Calls inside the library need not go through the PLT: nothing is meant to interpose them.
  target_compile_options(tandem_${name} PRIVATE -fno-semantic-interposition)
  foreach(dependency ${STAGE_DEPENDS})
    target_link_libraries(tandem_${name} PUBLIC tandem_${dependency})
  endforeach()
  target_link_libraries(tandem_${name} PRIVATE ${STAGE_PRIVATE})
  set(TANDEM_STAGES ${TANDEM_STAGES} ${name} PARENT_SCOPE)
endfunction()

tandem_stage(model PRIVATE muparser::muparser)
target_link_libraries(tandem_model PUBLIC Eigen3::Eigen)
tandem_stage(load DEPENDS model PRIVATE yaml-cpp ${CMAKE_DL_LIBS})
tandem_stage(compile DEPENDS model load)
tandem_stage(solve DEPENDS model
             PRIVATE SUNDIALS::arkode_shared SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                     SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
tandem_stage(record DEPENDS compile PRIVATE tandem_matio_header)
tandem_stage(realtime DEPENDS model)
tandem_stage(run DEPENDS compile solve record realtime PRIVATE nlohmann_json::nlohmann_json)
tandem_stage(sweep DEPENDS run load)
tandem_stage(describe DEPENDS model load PRIVATE nlohmann_json::nlohmann_json)

add_library(tandem_framework SHARED)
add_library(tandem::framework ALIAS tandem_framework)
foreach(stage ${TANDEM_STAGES})
  target_sources(tandem_framework PRIVATE $<TARGET_OBJECTS:tandem_${stage}>)
  target_include_directories(tandem_framework PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${stage}/include>)
endforeach()
target_include_directories(tandem_framework PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tandem_framework PUBLIC cxx_std_20)
target_link_libraries(tandem_framework
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json muparser::muparser
          SUNDIALS::arkode_shared SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared Threads::Threads
          ${CMAKE_DL_LIBS})
set_target_properties(tandem_framework PROPERTIES
  EXPORT_NAME framework
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# The private headers of every stage, for the tests of internals (solvers, YAML reader, passes).
set(TANDEM_FRAMEWORK_PRIVATE_INCLUDES)
foreach(stage ${TANDEM_STAGES})
  list(APPEND TANDEM_FRAMEWORK_PRIVATE_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/src)
endforeach()
set(TANDEM_FRAMEWORK_PRIVATE_INCLUDES ${TANDEM_FRAMEWORK_PRIVATE_INCLUDES} PARENT_SCOPE)
set(TANDEM_STAGES ${TANDEM_STAGES} PARENT_SCOPE)
