# Installs the build into a scratch prefix and checks what a user gets: the program runs from
# there, servodem-plot is executable, and both man pages are where `man` looks (and render,
# when man-db is installed). Run by ctest (`install`) with -DBUILD_DIR, -DWORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}"
                RESULT_VARIABLE installed OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT installed EQUAL 0)
  message(FATAL_ERROR "cmake --install failed:\n${out}${err}")
endif()
foreach(path bin/servodem bin/servodem-plot share/man/man1/servodem.1
        share/man/man7/servodem-script.7)
  if(NOT EXISTS "${WORK_DIR}/${path}")
    message(FATAL_ERROR "cmake --install did not install ${path}")
  endif()
endforeach()
execute_process(COMMAND "${WORK_DIR}/bin/servodem" -version RESULT_VARIABLE ran
                OUTPUT_VARIABLE version ERROR_VARIABLE err)
if(NOT ran EQUAL 0 OR NOT version MATCHES "servodem [0-9]+\\.[0-9]+")
  message(FATAL_ERROR "the installed servodem -version failed (${ran}): ${version}${err}")
endif()
execute_process(COMMAND "${WORK_DIR}/bin/servodem-plot" --help RESULT_VARIABLE plot_ran
                OUTPUT_VARIABLE plot_out ERROR_VARIABLE plot_err)
if(NOT plot_ran EQUAL 0)
  message(FATAL_ERROR "the installed servodem-plot --help failed: ${plot_out}${plot_err}")
endif()
find_program(MAN man)
if(MAN)
  foreach(page servodem servodem-script)
    execute_process(COMMAND ${MAN} -M "${WORK_DIR}/share/man" ${page} RESULT_VARIABLE shown
                    OUTPUT_VARIABLE text ERROR_VARIABLE err)
    if(NOT shown EQUAL 0 OR NOT text MATCHES "servodem")
      message(FATAL_ERROR "man -M ${WORK_DIR}/share/man ${page} failed (${shown}): ${err}")
    endif()
  endforeach()
else()
  message(STATUS "man is not installed: the man pages' places are checked, not their rendering")
endif()
string(STRIP "${version}" version)
message(STATUS "installed into ${WORK_DIR}: ${version}")
