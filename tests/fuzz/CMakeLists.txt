# Fuzzing (issue 10). The entry functions and the replay test build with every compiler; the
# libFuzzer targets only with -DSERVODEM_FUZZ=ON and clang (the `sanitize` preset, which also
# instruments every library with -fsanitize=fuzzer-no-link,address,undefined).
add_library(servodem_fuzz_entry STATIC fuzz_entry.cpp)
target_link_libraries(servodem_fuzz_entry PUBLIC servodem_interp PRIVATE servodem_warnings)

# Every input kept under regressions/ (past findings) and the seed corpus must run clean.
add_executable(fuzz_replay fuzz_replay.cpp)
target_link_libraries(fuzz_replay PRIVATE servodem_fuzz_entry servodem_warnings)
add_test(NAME fuzz_regressions_script
         COMMAND fuzz_replay script ${CMAKE_CURRENT_SOURCE_DIR}/regressions/script
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/script)
add_test(NAME fuzz_regressions_restart
         COMMAND fuzz_replay restart ${CMAKE_CURRENT_SOURCE_DIR}/regressions/restart
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/restart)
add_test(NAME fuzz_regressions_mesh
         COMMAND fuzz_replay mesh ${CMAKE_CURRENT_SOURCE_DIR}/regressions/mesh
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/mesh)

if(SERVODEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SERVODEM_FUZZ needs clang (libFuzzer); configure with the sanitize preset")
  endif()
  foreach(target fuzz_script fuzz_restart fuzz_mesh)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE servodem_fuzz_entry servodem_warnings)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
