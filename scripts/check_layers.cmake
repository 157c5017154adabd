# Checks the planner's layering: every file of ROOT/planner/ lies in a layer folder, and
# includes planner headers of its own layer or of lower ones only.
#   cmake -DROOT=<tree holding planner/> -DLAYERS=geometry,contact,... -P check_layers.cmake
# LAYERS lists the folders lowest first (planner/CMakeLists.txt declares them). Fails,
# naming each file, its bad include and the order, when a file breaks the rule.
if(NOT DEFINED ROOT OR NOT DEFINED LAYERS)
  message(FATAL_ERROR "usage: cmake -DROOT=DIR -DLAYERS=a,b,... -P check_layers.cmake")
endif()
string(REPLACE "," ";" layers "${LAYERS}")
get_filename_component(ROOT "${ROOT}" ABSOLUTE)

# The layer of a path below planner/ ("planner/maps/x.h" -> index of maps), -1 when its
# first folder is no layer (or it has none).
function(layer_index path out)
  set(index -1)
  if(path MATCHES "^planner/([^/]+)/")
    list(FIND layers "${CMAKE_MATCH_1}" index)
  endif()
  set(${out} ${index} PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE files RELATIVE ${ROOT}
     ${ROOT}/planner/*.h ${ROOT}/planner/*.cc ${ROOT}/planner/*.in)
set(problems "")
foreach(file ${files})
  layer_index(${file} own)
  if(own EQUAL -1)
    string(APPEND problems "  ${file}: not in a layer folder\n")
    continue()
  endif()
  list(GET layers ${own} own_name)
  file(STRINGS ${ROOT}/${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]planner/")
  foreach(line ${includes})
    string(REGEX REPLACE "^[^\"<]*[\"<]([^\">]*).*$" "\\1" header "${line}")
    layer_index(${header} used)
    if(used EQUAL -1)
      string(APPEND problems "  ${file}: includes ${header}, which is in no layer\n")
    elseif(used GREATER own)
      list(GET layers ${used} used_name)
      string(APPEND problems
             "  ${file}: includes ${header} of the higher layer ${used_name} (from ${own_name})\n")
    endif()
  endforeach()
endforeach()

list(LENGTH files count)
string(REPLACE ";" " < " order "${layers}")
if(problems)
  message(FATAL_ERROR "planner layering broken (layers, lowest first: ${order}):\n${problems}")
endif()
message(STATUS "planner layering: ${count} files include only their own or lower layers")
