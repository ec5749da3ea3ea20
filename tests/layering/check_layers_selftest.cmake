# Self-test of check_layers.cmake: copies the real src/ layer folders (sources and
# CMakeLists.txt) into WORK_DIR, checks that the clean copy passes, then plants one fault at a
# time and checks that the checker fails with the expected message.
#
# Usage: cmake -DSOURCE_DIR=<repo>/src -DWORK_DIR=<scratch folder> -P check_layers_selftest.cmake
cmake_minimum_required(VERSION 3.25)

if(NOT SOURCE_DIR OR NOT WORK_DIR)
  message(FATAL_ERROR "check_layers_selftest: pass -DSOURCE_DIR=<src folder> -DWORK_DIR=<scratch>")
endif()
set(checker ${CMAKE_CURRENT_LIST_DIR}/check_layers.cmake)
set(copy ${WORK_DIR}/src)

function(fresh_copy)
  file(REMOVE_RECURSE ${copy})
  file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/*.h ${SOURCE_DIR}/*.cpp
       ${SOURCE_DIR}/*/CMakeLists.txt)
  foreach(file IN LISTS files)
    configure_file(${SOURCE_DIR}/${file} ${copy}/${file} COPYONLY)
  endforeach()
endfunction()

# Runs the checker on the copy; `expected` is a regex for its output, empty for a clean pass.
function(expect name expected)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${copy} -P ${checker}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(all "${out}${err}")
  # CMake wraps long FATAL_ERROR lines; join them again before matching.
  string(REGEX REPLACE "\n  +" " " all "${all}")
  if(expected STREQUAL "")
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "selftest ${name}: the clean tree failed the check:\n${all}")
    endif()
  else()
    if(rc EQUAL 0)
      message(FATAL_ERROR "selftest ${name}: the planted fault passed the check:\n${all}")
    endif()
    if(NOT all MATCHES "${expected}")
      message(FATAL_ERROR "selftest ${name}: expected /${expected}/ in:\n${all}")
    endif()
  endif()
  message(STATUS "selftest ${name}: ok")
endfunction()

function(plant_include file include)
  file(READ ${copy}/${file} text)
  file(WRITE ${copy}/${file} "#include \"${include}\"\n${text}")
endfunction()

function(set_cmake layer text)
  file(WRITE ${copy}/${layer}/CMakeLists.txt "${text}\n")
endfunction()

fresh_copy()
expect(clean "")

# core and mesh are siblings: core may not include the mesh layer (not even a header).
plant_include(core/box.h mesh/tri_mesh.h)
expect(upward_sibling "src/core/box.h: upward include \"mesh/tri_mesh.h\"")

fresh_copy()
plant_include(util/strings.h core/box.h)
expect(upward_from_util "src/util/strings.h: upward include \"core/box.h\"")

# pair is below io, but io does not link it.
fresh_copy()
plant_include(io/restart.h pair/pair_gran.h)
expect(undeclared "src/io/restart.h: undeclared include \"pair/pair_gran.h\"")

fresh_copy()
plant_include(fix/print.cpp print.h)
plant_include(fix/print.cpp gravity_typo.h)
expect(unprefixed "src/fix/print.cpp: unprefixed include \"gravity_typo.h\"")

fresh_copy()
set_cmake(mesh "servodem_layer(mesh DEPS servodem_core servodem_util assimp::assimp)")
expect(unused_and_upward_dependency
       "src/mesh/CMakeLists.txt: upward dependency on core.*unused dependency servodem_core")

fresh_copy()
file(MAKE_DIRECTORY ${copy}/extra)
expect(unknown_layer "src/extra: unknown layer")

file(REMOVE_RECURSE ${copy})
message(STATUS "check_layers selftest ok")
