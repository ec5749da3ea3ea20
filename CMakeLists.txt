cmake_minimum_required(VERSION 3.25)
project(servodem VERSION 0.1.0 LANGUAGES CXX)

# Release with -O3 unless the user asks otherwise: the program exists to be fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# -fno-math-errno: sqrt needs no errno fallback call (results are unchanged).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SERVODEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SERVODEM_WERROR "Treat warnings as errors" OFF)
option(SERVODEM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; the sanitize preset)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(assimp REQUIRED)
find_package(doctest REQUIRED)

add_library(servodem_warnings INTERFACE)
target_compile_options(servodem_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict inside std::string for short assignments (GCC bug 105329), a false
# positive that -Werror would turn into a failed build.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(servodem_warnings INTERFACE -Wno-restrict)
endif()
if(SERVODEM_WERROR)
  target_compile_options(servodem_warnings INTERFACE -Werror)
endif()
if(SERVODEM_SANITIZE)
  target_compile_options(servodem_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(servodem_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(SERVODEM_FUZZ)
  # Coverage counters for libFuzzer in every library the fuzz targets reach; the other programs
  # link without the fuzzer runtime (the sanitizer runtime carries no-op hooks).
  target_compile_options(servodem_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

# One library per layer, lowest first; a layer links exactly the layers its files include. All
# layers share src/ as include path, so a wrong include of a header-only file would still build:
# the ctest `layering` (tests/layering/check_layers.cmake) checks includes against link lists.
function(servodem_layer name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(servodem_${name} STATIC ${sources})
  target_include_directories(servodem_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(servodem_${name} PUBLIC ${L_DEPS} PRIVATE servodem_warnings)
endfunction()

add_subdirectory(src)

# `cmake --install build/release --prefix P`: the program, the plot tool and both man pages
# (`man servodem`, `man servodem-script`); `cpack` in the build folder makes a .deb of them.
include(GNUInstallDirs)
install(TARGETS servodem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS examples/plot/servodem-plot DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES man/servodem.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES man/servodem-script.7 DESTINATION ${CMAKE_INSTALL_MANDIR}/man7)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME servodem)
set(CPACK_PACKAGE_CONTACT "servodem developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Serial, fast and exact DEM for LIGGGHTS 3.8 scripts, centred on the servo wall")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# servodem-plot needs python3 and gnuplot; LIGGGHTS is where a script goes to run in parallel.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "liggghts, openmpi-bin")
find_program(SERVODEM_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(SERVODEM_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the shared libraries the binary links, by package
endif()
include(CPack)

enable_testing()
add_subdirectory(tests)
# Fuzz entry functions and their regression replay always; the libFuzzer targets with SERVODEM_FUZZ.
add_subdirectory(tests/fuzz)
