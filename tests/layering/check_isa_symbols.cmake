# The AVX2 pair kernel's object file may define, with external linkage, only its two entry
# points and functions of the isa_avx2 namespace (util/lanes.h). Any other global or weak
# symbol there (an inline function of a header compiled with AVX2, say) could be picked by the
# linker for the portable code too, and the program would then fault on a processor without
# AVX2. Run as: cmake -DNM=… -DOBJECTS="a.o;b.o" -P check_isa_symbols.cmake
set(kernel "")
foreach(object ${OBJECTS})
  if(object MATCHES "pair_kernel_avx2")
    set(kernel ${object})
  endif()
endforeach()
if(NOT kernel)
  message(FATAL_ERROR "no pair_kernel_avx2 object among: ${OBJECTS}")
endif()
execute_process(COMMAND ${NM} -C --defined-only ${kernel} OUTPUT_VARIABLE symbols
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${kernel}")
endif()
string(REPLACE "\n" ";" lines "${symbols}")
set(bad "")
set(entries 0)
foreach(line ${lines})
  # "address type name": lower-case types are local, upper-case (and V, W, u) global or weak.
  if(NOT line MATCHES "^[0-9a-fA-F]* ([A-Zuvw]) (.*)$")
    continue()
  endif()
  set(name "${CMAKE_MATCH_2}")
  if(name MATCHES "^servodem::pair::pair_pass_avx2(_built)?\\(")
    math(EXPR entries "${entries} + 1")
  elseif(name MATCHES "^typeinfo (name )?for ")
    # Type descriptions (UBSan's function checks emit them): data, the same for any target.
  elseif(NOT name MATCHES "isa_avx2")
    list(APPEND bad "${line}")
  endif()
endforeach()
if(bad)
  list(JOIN bad "\n  " text)
  message(FATAL_ERROR "pair_kernel_avx2 defines symbols the portable code could share:\n  ${text}")
endif()
if(NOT entries EQUAL 2)
  message(FATAL_ERROR "expected the two entry points in ${kernel}, found ${entries}")
endif()
message(STATUS "pair_kernel_avx2: only its entry points and isa_avx2 functions are global")
