servodem_layer(pair DEPS servodem_contact servodem_core servodem_script servodem_util)

# The four-lane pair kernel: AVX2 code in one file, chosen at run time, so the program still
# runs on any x86-64. No FMA (-mavx2 does not enable it; -ffp-contract=off says so): every
# lane must round as the two-lane and scalar laws do.
include(CheckCXXCompilerFlag)
include(CheckCXXSourceRuns)
check_cxx_compiler_flag(-mavx2 SERVODEM_HAVE_MAVX2)
if(SERVODEM_HAVE_MAVX2)
  set(CMAKE_REQUIRED_FLAGS -mavx2)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }"
                        SERVODEM_BUILD_MACHINE_HAS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
endif()
# Optimised builds keep the AVX2 file's code to itself (every inline function it uses is
# inlined; ctest isa_symbols checks). The sanitize build (-O1, instrumented) leaves small
# helpers of other headers as calls, emitted in AVX2 form, which the linker may then use for the
# portable code as well: there the kernel is built only where the building machine runs AVX2.
if(SERVODEM_HAVE_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64" AND
   (NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize" OR SERVODEM_BUILD_MACHINE_HAS_AVX2))
  set(SERVODEM_AVX2_KERNEL ON CACHE INTERNAL "the pair kernel has its AVX2 form")
  set_source_files_properties(pair_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx2;-mno-fma;-ffp-contract=off")
else()
  set(SERVODEM_AVX2_KERNEL OFF CACHE INTERNAL "the pair kernel has its AVX2 form")
endif()
