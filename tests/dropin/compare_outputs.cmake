# Runs two programs and fails unless they print the same text.
# cmake -DFIRST=exe -DSECOND=exe -P compare_outputs.cmake
execute_process(COMMAND ${FIRST} OUTPUT_VARIABLE a RESULT_VARIABLE ra)
execute_process(COMMAND ${SECOND} OUTPUT_VARIABLE b RESULT_VARIABLE rb)
if(NOT ra EQUAL 0 OR NOT rb EQUAL 0)
  message(FATAL_ERROR "a program failed: ${FIRST} -> ${ra}, ${SECOND} -> ${rb}")
endif()
if(NOT a STREQUAL b)
  message(FATAL_ERROR "outputs differ:\n--- ${FIRST}\n${a}--- ${SECOND}\n${b}")
endif()
message(STATUS "same output:\n${a}")
