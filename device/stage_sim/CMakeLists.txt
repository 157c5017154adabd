# microdex-stage-sim: a stage controller simulator on loopback, the test peer of the
# daemon's TCP stage driver (device/core/tcp_stage.h).
add_library(microdex_stage_sim STATIC stage_controller.cc)
target_link_libraries(microdex_stage_sim PUBLIC microdex::device_core)
target_compile_options(microdex_stage_sim PRIVATE -Wall -Wextra)

add_executable(microdex-stage-sim main.cc)
target_link_libraries(microdex-stage-sim PRIVATE microdex_stage_sim microdex::flags microdex::common)
target_compile_definitions(microdex-stage-sim PRIVATE MICRODEX_VERSION="${PROJECT_VERSION}")
target_compile_options(microdex-stage-sim PRIVATE -Wall -Wextra)
