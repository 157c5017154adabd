# microdex-dashboard: the lab's live dashboard, a gRPC client of microdex-server that
# serves the page (embedded at build time) and its JSON and Server-Sent Events API
# over cpp-httplib.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(assets ${CMAKE_CURRENT_SOURCE_DIR}/assets)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/assets.cc)
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DINDEX=${assets}/index.html -DAPP_JS=${assets}/app.js
          -DAPP_CSS=${assets}/app.css -DOUTPUT=${generated}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${assets}/index.html ${assets}/app.js ${assets}/app.css
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "embedding the dashboard's assets")

# The CLI pieces the pages share with `microdex` (flags, object setup, the study's
# flags), so that a form means what the same flags mean to the CLI.
set(cli ${PROJECT_SOURCE_DIR}/client)
add_executable(microdex-dashboard main.cc event_topic.cc http_api.cc image_upload.cc
  live_execution.cc plan_answer.cc requests.cc upstreams.cc
  ${generated} ${cli}/object_setup.cc ${cli}/server_flags.cc ${cli}/compare_sides.cc
  ${cli}/experiment_command.cc ${cli}/progress_bar.cc ${cli}/image_file.cc ${cli}/replay_summary.cc)
target_include_directories(microdex-dashboard PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(microdex-dashboard PRIVATE microdex::flags microdex::planner microdex::common microdex::client
  PkgConfig::HTTPLIB OpenSSL::SSL OpenSSL::Crypto Threads::Threads)
# Its viewers' tokens and the loopback check of --http, as the server's.
target_link_libraries(microdex-dashboard PRIVATE microdex::server_access)
# The recording viewer reads recordings as `microdex replay` does.
target_link_libraries(microdex-dashboard PRIVATE microdex::device_recording)
# An uploaded image becomes an object as `microdex contour` makes it.
target_link_libraries(microdex-dashboard PRIVATE microdex::vision opencv_imgcodecs)
target_compile_options(microdex-dashboard PRIVATE -Wall -Wextra)
