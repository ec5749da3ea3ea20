# Layering check (issue 15, part 7): every layer library gets the whole src/ as include path, so
# the compiler cannot catch an upward include of a header-only file. This script reads the
# layers' includes and their CMake link lists and fails when
#   - a file includes a layer at its own level or above ("upward include"),
#   - a file includes a lower layer that its CMakeLists.txt does not link ("undeclared include"),
#   - a CMakeLists.txt links a layer that none of its files include ("unused dependency"),
#   - a CMakeLists.txt links a layer at its own level or above ("upward dependency"),
#   - a quoted include has no layer prefix and names no file beside it ("unprefixed include"),
#   - a folder under src/ is not in the graph below ("unknown layer").
#
# Usage: cmake -DSOURCE_DIR=<folder holding the layer folders> -P check_layers.cmake
#
# The allowed graph, as levels: a layer may link and include only layers on lower levels.
# util at the bottom; script above it (tokens, arguments, formulas); core, contact and mesh
# are independent siblings above those (contact and mesh use util only).
# (CMake lists do not nest, so a level's layers are separated by commas.)
set(levels util script core,contact,mesh pair,compute fix,io interp app)

cmake_minimum_required(VERSION 3.25)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "check_layers: pass -DSOURCE_DIR=<src folder>")
endif()

set(rank 0)
set(all_layers "")
foreach(level IN LISTS levels)
  string(REPLACE "," ";" level_layers "${level}")
  foreach(layer IN LISTS level_layers)
    set(rank_${layer} ${rank})
    list(APPEND all_layers ${layer})
  endforeach()
  math(EXPR rank "${rank} + 1")
endforeach()

set(errors "")
macro(layer_error text)
  list(APPEND errors "${text}")
endmacro()

file(GLOB entries RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/*)
set(layers "")
foreach(entry IN LISTS entries)
  if(IS_DIRECTORY ${SOURCE_DIR}/${entry})
    if(NOT DEFINED rank_${entry})
      layer_error("src/${entry}: unknown layer (not in the graph of tests/layering/check_layers.cmake)")
    else()
      list(APPEND layers ${entry})
    endif()
  endif()
endforeach()

foreach(layer IN LISTS layers)
  # Declared dependencies: every servodem_<layer> target the folder's CMakeLists.txt names.
  set(declared "")
  set(cmake_file ${SOURCE_DIR}/${layer}/CMakeLists.txt)
  if(EXISTS ${cmake_file})
    file(READ ${cmake_file} cmake_text)
    string(REGEX MATCHALL "servodem_[a-z_]+" targets "${cmake_text}")
    foreach(target IN LISTS targets)
      string(REGEX REPLACE "^servodem_" "" dep "${target}")
      if(dep STREQUAL layer OR dep STREQUAL "layer" OR dep STREQUAL "warnings")
        continue()
      endif()
      if(NOT DEFINED rank_${dep})
        continue()
      endif()
      list(APPEND declared ${dep})
    endforeach()
    list(REMOVE_DUPLICATES declared)
  endif()
  foreach(dep IN LISTS declared)
    if(NOT rank_${dep} LESS rank_${layer})
      layer_error("src/${layer}/CMakeLists.txt: upward dependency on ${dep}")
    endif()
  endforeach()

  # Included layers: the first path component of every #include naming a layer.
  set(included "")
  file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/${layer}/*.h
       ${SOURCE_DIR}/${layer}/*.cpp)
  list(SORT files)
  foreach(file IN LISTS files)
    file(STRINGS ${SOURCE_DIR}/${file} lines REGEX "^[ \t]*#[ \t]*include")
    get_filename_component(file_dir ${SOURCE_DIR}/${file} DIRECTORY)
    foreach(line IN LISTS lines)
      if(line MATCHES "include[ \t]*\"([^\"]+)\"")
        set(path ${CMAKE_MATCH_1})
        set(quoted TRUE)
      elseif(line MATCHES "include[ \t]*<([^>]+)>")
        set(path ${CMAKE_MATCH_1})
        set(quoted FALSE)
      else()
        continue()
      endif()
      if(NOT path MATCHES "/")
        if(quoted AND NOT EXISTS ${file_dir}/${path})
          layer_error("src/${file}: unprefixed include \"${path}\" (write <layer>/${path})")
        endif()
        continue()
      endif()
      string(REGEX REPLACE "/.*" "" prefix "${path}")
      if(prefix STREQUAL "..")
        layer_error("src/${file}: relative include \"${path}\" (write <layer>/file.h)")
        continue()
      endif()
      if(NOT DEFINED rank_${prefix})
        if(quoted)
          layer_error("src/${file}: include \"${path}\" names no layer")
        endif()
        continue() # a third-party header such as <fmt/format.h>
      endif()
      if(prefix STREQUAL layer)
        continue()
      endif()
      list(APPEND included ${prefix})
      if(NOT rank_${prefix} LESS rank_${layer})
        layer_error("src/${file}: upward include \"${path}\" (${layer} may not include ${prefix})")
      elseif(NOT prefix IN_LIST declared)
        layer_error("src/${file}: undeclared include \"${path}\" (src/${layer}/CMakeLists.txt does not link servodem_${prefix})")
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES included)

  foreach(dep IN LISTS declared)
    if(NOT dep IN_LIST included)
      layer_error("src/${layer}/CMakeLists.txt: unused dependency servodem_${dep} (no file of ${layer} includes ${dep}/)")
    endif()
  endforeach()
  list(SORT declared)
  string(REPLACE ";" " " declared_text "${declared}")
  message(STATUS "${layer} -> ${declared_text}")
endforeach()

if(errors)
  list(LENGTH errors count)
  string(REPLACE ";" "\n" text "${errors}")
  message(FATAL_ERROR "layering: ${count} error(s)\n${text}")
endif()
message(STATUS "layering ok")
