# microdex::flags: the one flag parser of the CLI, the server, the device daemon and
# the dashboard (flag_parser.h). It depends on nothing of microdex.
add_library(microdex_flags STATIC flag_parser.cc)
add_library(microdex::flags ALIAS microdex_flags)
target_include_directories(microdex_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(microdex_flags PUBLIC nlohmann_json::nlohmann_json)
target_compile_options(microdex_flags PRIVATE -Wall -Wextra)
