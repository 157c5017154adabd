# microdex: the command-line client. Offline mode links the planner in-process;
# --server mode calls microdex-server through microdex::client (client/lib).
file(GLOB MICRODEX_CLIENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(MICRODEX_CLIENT_SOURCES)
  add_executable(microdex ${MICRODEX_CLIENT_SOURCES})
  target_link_libraries(microdex PRIVATE microdex::flags microdex::planner microdex::client microdex::device_core
                                         microdex::device_recording)
  target_compile_options(microdex PRIVATE -Wall -Wextra)
  # `microdex contour` (client/contour_command.cc) reads images.
  target_link_libraries(microdex PRIVATE microdex::vision opencv_imgcodecs)
  # docs/cli.md from the --help texts (tests/docs checks that it is up to date).
  add_custom_target(cli_docs
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/make_cli_docs.py $<TARGET_FILE:microdex>
            ${PROJECT_SOURCE_DIR}/docs/cli.md
    DEPENDS microdex
    COMMENT "docs/cli.md from microdex --help")
endif()
