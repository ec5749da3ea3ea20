# The LIGGGHTS compatibility suite: each case of cases.py runs unchanged in servodem and in
# LIGGGHTS 3.8 (serial and mpirun -np 2) and compares what both print (compat.py). One ctest
# entry per case, label `liggghts`: `ctest --preset release -L liggghts` runs the suite alone.
# Without Debian's liggghts a case is skipped (exit 77); CI sets SERVODEM_REQUIRE_LIGGGHTS=1,
# which turns a missing oracle into a failure.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: the LIGGGHTS compatibility suite is not registered")
  return()
endif()
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compat.py --list
  OUTPUT_VARIABLE compat_cases OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE listed)
if(NOT listed EQUAL 0)
  message(FATAL_ERROR "tests/liggghts/compat.py --list failed")
endif()
file(GLOB area_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases_*.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/cases.py ${CMAKE_CURRENT_SOURCE_DIR}/compat.py ${area_cases})
string(REPLACE "\n" ";" compat_cases "${compat_cases}")
foreach(name IN LISTS compat_cases)
  add_test(NAME liggghts:${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compat.py
      --servodem $<TARGET_FILE:servodem> ${name})
  # Each case runs mpirun -np 2: two at a time already fill a 2-core machine.
  set_tests_properties(liggghts:${name} PROPERTIES LABELS liggghts SKIP_RETURN_CODE 77
    TIMEOUT 1800 PROCESSORS 2)
endforeach()
