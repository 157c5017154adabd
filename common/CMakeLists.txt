# microdex::common: the small process helpers that the executables share and that need
# no planner (the ready file, the wait for SIGTERM or SIGINT).
add_library(microdex_common STATIC ready_file.cc stop_signals.cc)
add_library(microdex::common ALIAS microdex_common)
target_include_directories(microdex_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(microdex_common PRIVATE Threads::Threads)
target_compile_options(microdex_common PRIVATE -Wall -Wextra)
