# Compiles SOURCE and CONTROL with the include folders INCLUDES (a stage's own, as its object
# library sees them): CONTROL must compile, SOURCE must fail because the header it includes is
# not there, so that an include against the stages' order fails the build.
set(flags)
foreach(folder ${INCLUDES})
  list(APPEND flags "-I${folder}")
endforeach()
execute_process(COMMAND ${COMPILER} -std=c++20 -fsyntax-only ${flags} ${CONTROL}
                RESULT_VARIABLE control_result ERROR_VARIABLE control_error)
if(NOT control_result EQUAL 0)
  message(FATAL_ERROR "the control ${CONTROL} does not compile with ${flags}:\n${control_error}")
endif()
execute_process(COMMAND ${COMPILER} -std=c++20 -fsyntax-only ${flags} ${SOURCE}
                RESULT_VARIABLE result ERROR_VARIABLE error)
if(result EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled: a stage sees a later stage's headers")
endif()
if(NOT error MATCHES "tandem/embed/compiler.hpp: No such file")
  message(FATAL_ERROR "${SOURCE} failed for another reason:\n${error}")
endif()
message(STATUS "the model stage cannot include the compiler's header")
