# Checks that the algorithm folders include only their own headers and those of the folders below
# them (engine/CMakeLists.txt: config < control, vision < behavior < sim): an include of another
# algorithm folder is named with the file, its line and the folder (issue 16, item 7).
#
#   cmake -DROOT=engine -DLAYERS="config|control:config|..." -P check_includes.cmake
#
# LAYERS: folder[:allowed,folders] separated by '|'. Exit status 1 on an include against the order.
cmake_minimum_required(VERSION 3.20)  # IN_LIST
string(REPLACE "|" ";" layers "${LAYERS}")
set(folders "")
foreach(entry IN LISTS layers)
  string(REGEX MATCH "^([^:]+)(:(.*))?$" m "${entry}")
  if(NOT m)
    message(FATAL_ERROR "check_includes: malformed entry '${entry}'")
  endif()
  list(APPEND folders "${CMAKE_MATCH_1}")
  string(REPLACE "," ";" allowed_${CMAKE_MATCH_1} "${CMAKE_MATCH_1},${CMAKE_MATCH_3}")
endforeach()

set(edges 0)
foreach(folder IN LISTS folders)
  file(GLOB files "${ROOT}/${folder}/*.h" "${ROOT}/${folder}/*.cpp")
  if(NOT files)
    message(FATAL_ERROR "check_includes: no sources in ${ROOT}/${folder}")
  endif()
  foreach(f IN LISTS files)
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"[a-z_]+/")
    foreach(line IN LISTS lines)
      string(REGEX MATCH "\"([a-z_]+)/" m "${line}")
      set(inc "${CMAKE_MATCH_1}")
      if(inc IN_LIST folders AND NOT inc IN_LIST allowed_${folder})
        file(RELATIVE_PATH rel "${ROOT}" "${f}")
        message("check_includes: ${rel} includes ${inc}: ${line}")
        math(EXPR edges "${edges} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()
if(edges GREATER 0)
  message(FATAL_ERROR "check_includes: ${edges} include(s) against the layer order")
endif()
list(LENGTH folders n)
message("check_includes: ${n} folders, no include against the order")
