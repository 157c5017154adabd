find_package(GTest REQUIRED)
include(GoogleTest)
find_package(PkgConfig REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)

# Test-only helpers: the generic LP reference (GLPK) and brute-force oracles.
file(GLOB MICRODEX_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cc)
add_library(microdex_test_support STATIC ${MICRODEX_TEST_SUPPORT})
target_include_directories(microdex_test_support PUBLIC ${PROJECT_SOURCE_DIR} ${GLPK_INCLUDE_DIR})
target_link_libraries(microdex_test_support PUBLIC microdex::planner ${GLPK_LIBRARY})

# One test executable per component; tests/<component>/ mirrors <component>/. Each
# executable labels its tests with its name (scripts/sanitize.sh picks its tests by it).
file(GLOB_RECURSE MICRODEX_PLANNER_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/planner/*_test.cc)
add_executable(planner_tests ${MICRODEX_PLANNER_TESTS})
target_link_libraries(planner_tests PRIVATE microdex_test_support GTest::gtest_main)
target_compile_definitions(planner_tests PRIVATE
  MICRODEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MICRODEX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS planner_tests)

# The shared flag parser (flags/).
add_executable(flags_tests ${CMAKE_CURRENT_SOURCE_DIR}/flags/flag_parser_test.cc)
target_link_libraries(flags_tests PRIVATE microdex::flags GTest::gtest_main)
target_compile_options(flags_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(flags_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS flags_tests)

file(GLOB_RECURSE MICRODEX_VISION_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/vision/*_test.cc)
add_executable(vision_tests ${MICRODEX_VISION_TESTS})
target_link_libraries(vision_tests PRIVATE microdex::vision GTest::gtest_main GTest::gmock)
target_compile_definitions(vision_tests PRIVATE MICRODEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(vision_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(vision_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS vision_tests)

file(GLOB_RECURSE MICRODEX_CLIENT_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/client/*_test.cc)
if(MICRODEX_CLIENT_TESTS AND TARGET microdex)
  # progress_bar_test.cc tests the client's progress line directly.
  add_executable(client_tests ${MICRODEX_CLIENT_TESTS} ${PROJECT_SOURCE_DIR}/client/progress_bar.cc)
  target_link_libraries(client_tests PRIVATE microdex::flags microdex_test_support GTest::gtest_main)
  target_compile_definitions(client_tests PRIVATE
    MICRODEX_CLI="$<TARGET_FILE:microdex>"
    MICRODEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MICRODEX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(client_tests microdex)
  # contour_command_test renders and writes images.
  target_link_libraries(client_tests PRIVATE microdex::vision opencv_imgcodecs)
  gtest_discover_tests(client_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS client_tests)
endif()

# The process helpers shared by the executables (common/).
file(GLOB MICRODEX_COMMON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*_test.cc)
add_executable(common_tests ${MICRODEX_COMMON_TESTS})
target_link_libraries(common_tests PRIVATE microdex::common GTest::gtest_main GTest::gmock)
gtest_discover_tests(common_tests DISCOVERY_TIMEOUT 60)

# The device core (device/core): stage, simulation, follower, checks, execution; the
# recordings (device/recording) and the stage controller simulator (device/stage_sim).
file(GLOB MICRODEX_DEVICE_CORE_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/device/core/*_test.cc ${CMAKE_CURRENT_SOURCE_DIR}/device/recording/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/device/stage_sim/*_test.cc)
add_executable(device_tests ${MICRODEX_DEVICE_CORE_TESTS})
target_link_libraries(device_tests PRIVATE microdex::device_core microdex::device_recording microdex_stage_sim
  GTest::gtest_main)
gtest_discover_tests(device_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS device_tests)

# The planner's include layering: the check on the tree (the build runs it too), and the
# check itself on small good and bad trees (the bad ones must fail).
string(REPLACE ";" "," layer_order "${MICRODEX_PLANNER_LAYERS}")
add_test(NAME layers_planner_tree
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DLAYERS=${layer_order}
                 -P ${PROJECT_SOURCE_DIR}/scripts/check_layers.cmake)
add_test(NAME layers_check_catches_higher_includes
         COMMAND ${CMAKE_COMMAND} -DCHECK=${PROJECT_SOURCE_DIR}/scripts/check_layers.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layers_check_test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers_test.cmake)

# scripts/lint.sh: the tree is clang-format and clang-tidy clean. clang-tidy takes two
# cores for several minutes. Disabled until the tree-wide clang-format commit and the
# clang-tidy fixes of planner/search/ land: delete the DISABLED line then.
add_test(NAME lint_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/lint.sh format)
add_test(NAME lint_tidy COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/lint.sh tidy)
set_tests_properties(lint_tidy PROPERTIES TIMEOUT 3600 PROCESSORS 2)
set_tests_properties(lint_format lint_tidy PROPERTIES DISABLED TRUE)

add_subdirectory(bench)
if(TARGET microdex)
  add_subdirectory(docs)
endif()

# Every libFuzzer target once over each input of its committed corpus (fuzz/README.md).
# The targets are a clang build of their own (build-fuzz/, `scripts/fuzz.sh build`,
# which scripts/test.sh runs before ctest).
add_test(NAME fuzz_corpus_replay COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh replay)
set_tests_properties(fuzz_corpus_replay PROPERTIES TIMEOUT 600)
