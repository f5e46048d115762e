# Every name in tests/slow_tests.cmake is a test that ctest has, labelled slow: a renamed or
# removed test must leave the list too. cmake -DCTEST=... -DBUILD=... -DLIST=... -P this file.
set(EODBENCH_SLOW_TESTS_ONLY_LIST ON)
include(${LIST})
list(LENGTH eodbench_slow_tests listed)
execute_process(COMMAND ${CTEST} --test-dir ${BUILD} -N -L "^slow$"
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "ctest -N -L slow failed (${status}): ${err}")
endif()
foreach(name IN LISTS eodbench_slow_tests)
  string(FIND "${out}" ": ${name}\n" at)
  if(at EQUAL -1)
    list(APPEND missing "${name}")
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "${LIST} names tests that ctest does not label slow (renamed or removed?): "
                      "${missing}")
endif()
string(REGEX MATCH "Total Tests: ([0-9]+)" _ "${out}")
message(STATUS "${CMAKE_MATCH_1} tests labelled slow, ${listed} of them by ${LIST}")
