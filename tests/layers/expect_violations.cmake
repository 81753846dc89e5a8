# Runs the layer check on the tree upward/ and requires it to fail with exactly the violations
# planted there, each named by file and line (and nothing about the allowed includes).
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${ROOT} -DTABLE=${TABLE} -P ${CHECKER}
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(log "${out}${err}")
message("${log}")
if(result EQUAL 0)
  message(FATAL_ERROR "the layer check accepted upward/, which includes layers upward")
endif()
set(expected
  "generator/description/reads_model.cpp:6: the description layer includes generator/model/kinematic_model.hpp of the model layer"
  "runtime/control/uses_generator.hpp:5: the runtime layer includes generator/symbolic/rotation.hpp of the symbolic layer"
  "runtime/control/uses_generator.hpp:6: the runtime layer includes tests/runtime/hand_kernels.hpp, which is in no layer"
  "generator/somewhere/unlisted.cpp:1: belongs to no layer")
foreach(line ${expected})
  string(FIND "${log}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "missing from the layer check's report: ${line}")
  endif()
endforeach()
string(REGEX MATCHALL "\\.(cpp|hpp):[0-9]+:" reported "${log}")
list(LENGTH reported n)
if(NOT n EQUAL 4)
  message(FATAL_ERROR "expected 4 violations, the check reported ${n}")
endif()
