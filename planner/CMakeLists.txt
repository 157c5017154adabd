# microdex::planner: the pure planning library (no gRPC, DDS or OpenCV; see
# docs/architecture.md). Every .cc below this folder belongs to it.
file(GLOB_RECURSE MICRODEX_PLANNER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(microdex_planner STATIC ${MICRODEX_PLANNER_SOURCES})
add_library(microdex::planner ALIAS microdex_planner)
target_include_directories(microdex_planner PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(microdex_planner
  PUBLIC nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
  PRIVATE PNG::PNG pugixml::pugixml)  # pugixml: the SVG reader (io/svg_outline.cc) only
target_compile_options(microdex_planner PRIVATE -Wall -Wextra)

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
target_sources(microdex_planner PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/embedded_objects.cc)
