# The libFuzzer targets (README.md here): one executable per input format, each built
# from the libraries it exercises (instrumented by MICRODEX_FUZZ in the top level) and
# nothing else. scripts/fuzz.sh configures this build (build-fuzz/, clang-15).
function(microdex_fuzzer name)
  add_executable(${name}_fuzzer ${name}_fuzzer.cc ${ARGN})
  target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name}_fuzzer PRIVATE microdex::planner)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_options(${name}_fuzzer PRIVATE -Wall -Wextra)
endfunction()

microdex_fuzzer(object_json object_check.cc)
microdex_fuzzer(object_svg object_check.cc)
microdex_fuzzer(object_dxf object_check.cc)
microdex_fuzzer(config)
microdex_fuzzer(map_entry ${PROJECT_SOURCE_DIR}/server/map_store.cc)
microdex_fuzzer(experiment_merge)
microdex_fuzzer(proto_model ${PROJECT_SOURCE_DIR}/server/problem.cc
                ${PROJECT_SOURCE_DIR}/server/map_key.cc ${PROJECT_SOURCE_DIR}/server/map_store.cc
                ${PROJECT_SOURCE_DIR}/server/disk_store.cc)
target_link_libraries(proto_model_fuzzer PRIVATE microdex::proto_convert microdex::identity)
microdex_fuzzer(dashboard_form ${PROJECT_SOURCE_DIR}/client/dashboard/requests.cc
                ${PROJECT_SOURCE_DIR}/client/dashboard/image_upload.cc
                ${PROJECT_SOURCE_DIR}/client/image_file.cc
                ${PROJECT_SOURCE_DIR}/client/compare_sides.cc
                ${PROJECT_SOURCE_DIR}/client/object_setup.cc)
target_link_libraries(dashboard_form_fuzzer PRIVATE microdex::client microdex::flags
                      microdex::vision opencv_imgcodecs)

# What scripts/fuzz.sh builds and CI replays: every target.
add_custom_target(microdex_fuzzers DEPENDS object_json_fuzzer object_svg_fuzzer
                  object_dxf_fuzzer config_fuzzer map_entry_fuzzer experiment_merge_fuzzer
                  proto_model_fuzzer dashboard_form_fuzzer)
