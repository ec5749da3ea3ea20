# Unit tests: one doctest executable per layer folder under tests/unit/, so a layer's tests
# link only that layer and what it needs.
function(servodem_unit_tests folder)
  cmake_parse_arguments(T "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${folder} ${CMAKE_CURRENT_SOURCE_DIR}/unit/doctest_main.cpp ${sources})
  target_link_libraries(test_${folder} PRIVATE ${T_DEPS} doctest::doctest servodem_warnings)
  target_compile_definitions(test_${folder} PRIVATE
    SERVODEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SERVODEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_test(NAME unit_${folder} COMMAND test_${folder})
endfunction()

servodem_unit_tests(util DEPS servodem_util)
servodem_unit_tests(script DEPS servodem_script)
servodem_unit_tests(core DEPS servodem_core)
servodem_unit_tests(contact DEPS servodem_contact)
servodem_unit_tests(mesh DEPS servodem_mesh)
servodem_unit_tests(pair DEPS servodem_pair)
servodem_unit_tests(fix DEPS servodem_fix)
servodem_unit_tests(fix_mesh DEPS servodem_fix)
servodem_unit_tests(io DEPS servodem_io)
servodem_unit_tests(interp DEPS servodem_interp)

# The four-lane (AVX2) contact law against the scalar law, where the processor that builds can
# run it (src/pair/CMakeLists.txt checks): the lane test built a second time for AVX2 (its own
# program, so no AVX2 code can stand in for the portable tests' code at link time).
if(SERVODEM_BUILD_MACHINE_HAS_AVX2)
  add_executable(test_contact_avx2 ${CMAKE_CURRENT_SOURCE_DIR}/unit/doctest_main.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/unit/contact/contact_law_lanes_test.cpp)
  target_compile_options(test_contact_avx2 PRIVATE -mavx2 -mno-fma -ffp-contract=off)
  target_link_libraries(test_contact_avx2 PRIVATE servodem_contact doctest::doctest
                        servodem_warnings)
  add_test(NAME unit_contact_avx2 COMMAND test_contact_avx2)
endif()
# Only optimised builds promise it (see src/pair/CMakeLists.txt).
if(CMAKE_NM AND SERVODEM_AVX2_KERNEL AND NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  add_test(NAME isa_symbols COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
           "-DOBJECTS=$<TARGET_OBJECTS:servodem_pair>"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_isa_symbols.cmake)
endif()

# Layering (issue 15): every layer compiles with the whole src/ on its include path, so an
# upward include of a header-only file would build; this check reads the includes and the link
# lists instead. Its self-test plants bad includes in a copy of src/ and expects failures.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/src
         -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake)
add_test(NAME layering_selftest COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/src
         -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layering_selftest
         -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers_selftest.cmake)

# Install rules: `cmake --install` into a scratch prefix gives a working program, plot tool
# and man pages.
add_test(NAME install COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
         -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_prefix
         -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)

# servodem-plot reads each thermo block's columns by name.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME plot_tool COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plot/check_plot.py)
endif()

add_subdirectory(bench)
add_subdirectory(liggghts)

# End-to-end tests: the real binary on scripts (tests/e2e/*.cpp).
file(GLOB e2e_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.cpp)
add_executable(test_e2e ${CMAKE_CURRENT_SOURCE_DIR}/unit/doctest_main.cpp ${e2e_sources})
target_link_libraries(test_e2e PRIVATE doctest::doctest servodem_warnings)
target_compile_definitions(test_e2e PRIVATE SERVODEM_BINARY="$<TARGET_FILE:servodem>"
  SERVODEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_e2e servodem)
# One ctest entry per test case, so `ctest -j2` runs the end-to-end scripts two at a time.
# A ';' in a test name would split it into CMake list items that match no test case (and
# "pass" with nothing run): refuse such names here.
foreach(source ${e2e_sources})
  file(STRINGS ${source} bad_names REGEX "TEST_CASE\\(\"[^\"]*;")
  if(bad_names)
    message(FATAL_ERROR "${source}: a TEST_CASE name contains ';' (ctest would skip it): ${bad_names}")
  endif()
endforeach()
include("${doctest_DIR}/doctest.cmake")
doctest_discover_tests(test_e2e TEST_PREFIX "e2e: ")
