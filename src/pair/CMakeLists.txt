servodem_layer(pair DEPS servodem_contact servodem_core servodem_script servodem_util)

# The four-lane pair kernel: AVX2 code in one file, chosen at run time, so the program still
# runs on any x86-64. No FMA (-mavx2 does not enable it; -ffp-contract=off says so): every
# lane must round as the two-lane and scalar laws do.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 SERVODEM_HAVE_MAVX2)
if(SERVODEM_HAVE_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(pair_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx2;-mno-fma;-ffp-contract=off")
endif()
