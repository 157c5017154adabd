# microdex-device: the daemon on the stage computer. The library holds everything
# but main(), so that tests could link the same code.
add_library(microdex_device_daemon STATIC
  daemon_config.cc device_node.cc recorder.cc scene_camera.cc scene_request.cc simulated_lab.cc)
add_library(microdex::device_daemon ALIAS microdex_device_daemon)
target_link_libraries(microdex_device_daemon
  PUBLIC microdex::flags microdex::device_dds microdex::device_core microdex::device_recording microdex::vision microdex::identity Threads::Threads)
target_compile_definitions(microdex_device_daemon PRIVATE MICRODEX_VERSION="${PROJECT_VERSION}")
target_compile_options(microdex_device_daemon PRIVATE -Wall -Wextra)

add_executable(microdex-device main.cc)
target_link_libraries(microdex-device PRIVATE microdex::device_daemon microdex::common)
target_compile_options(microdex-device PRIVATE -Wall -Wextra)
