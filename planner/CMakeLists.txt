# microdex::planner: the pure planning library (no gRPC, DDS or OpenCV; see
# docs/architecture.md), one static library per folder. The folders are layers, lowest
# first: a layer uses only the layers before it in this list. The list is the one
# declaration of the order; the build checks every include against it (below).
set(MICRODEX_PLANNER_LAYERS base geometry contact maps search trajectory io figures experiment)
set(MICRODEX_PLANNER_LAYERS ${MICRODEX_PLANNER_LAYERS} PARENT_SCOPE)  # for the check's tests

set(lower_layer "")
foreach(layer ${MICRODEX_PLANNER_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cc)
  add_library(microdex_planner_${layer} STATIC ${layer_sources})
  target_compile_options(microdex_planner_${layer} PRIVATE -Wall -Wextra)
  if(lower_layer)
    target_link_libraries(microdex_planner_${layer} PUBLIC microdex_planner_${lower_layer})
  else()
    target_include_directories(microdex_planner_${layer}
                               PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  endif()
  set(lower_layer ${layer})
endforeach()

# gcc 12 at -O3 warns that std::sort over the first k of a std::array<int, 5> may index
# past it (-Warray-bounds, a false positive: k <= 5), which -Werror would make fatal.
set_source_files_properties(search/coverage_bound.cc PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
# base (number text, file reads and writes) and fmt serve every layer above it.
target_link_libraries(microdex_planner_base PUBLIC fmt::fmt)
target_link_libraries(microdex_planner_maps PUBLIC Threads::Threads)
target_link_libraries(microdex_planner_io
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE pugixml::pugixml)  # the SVG reader (io/svg_outline.cc) only
target_link_libraries(microdex_planner_figures PRIVATE PNG::PNG)

# The built-in objects (data/*.json) are compiled in, so the binaries need no data
# files at run time: each file becomes one entry of a generated table.
file(GLOB MICRODEX_BUILTIN_OBJECTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/*.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MICRODEX_BUILTIN_OBJECTS})
set(MICRODEX_EMBEDDED_OBJECTS "")
foreach(object_file ${MICRODEX_BUILTIN_OBJECTS})
  get_filename_component(object_name ${object_file} NAME_WE)
  file(READ ${object_file} object_text)
  string(APPEND MICRODEX_EMBEDDED_OBJECTS
         "    {\"${object_name}\", R\"microdex_json(${object_text})microdex_json\"},\n")
endforeach()
configure_file(io/embedded_objects.cc.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_objects.cc @ONLY)
target_sources(microdex_planner_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/embedded_objects.cc)

# The include-layer check: the targets cannot enforce the order by themselves (one
# include root for all, and a header-only use links anyway), so every build runs
# scripts/check_layers.cmake over planner/ and fails on an include of a higher layer.
# It reruns only when a planner file changes.
file(GLOB_RECURSE MICRODEX_PLANNER_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/*.in)
string(REPLACE ";" "," layer_order "${MICRODEX_PLANNER_LAYERS}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layers_checked.stamp
  COMMAND ${CMAKE_COMMAND} -DLAYERS=${layer_order} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/scripts/check_layers.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/layers_checked.stamp
  DEPENDS ${MICRODEX_PLANNER_FILES} ${PROJECT_SOURCE_DIR}/scripts/check_layers.cmake
  COMMENT "Checking that planner/ includes only lower layers"
  VERBATIM)
add_custom_target(microdex_planner_layers DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/layers_checked.stamp)
add_dependencies(microdex_planner_base microdex_planner_layers)  # every layer builds on it

# The whole library, for everything outside planner/.
add_library(microdex_planner INTERFACE)
target_link_libraries(microdex_planner INTERFACE microdex_planner_experiment)
add_library(microdex::planner ALIAS microdex_planner)
