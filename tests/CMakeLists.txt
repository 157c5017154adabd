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

# One test executable per component; tests/<component>/ mirrors <component>/.
file(GLOB_RECURSE MICRODEX_PLANNER_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/planner/*_test.cc)
add_executable(planner_tests ${MICRODEX_PLANNER_TESTS})
target_link_libraries(planner_tests PRIVATE microdex_test_support GTest::gtest_main)
target_compile_definitions(planner_tests PRIVATE
  MICRODEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MICRODEX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60)

file(GLOB_RECURSE MICRODEX_VISION_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/vision/*_test.cc)
add_executable(vision_tests ${MICRODEX_VISION_TESTS})
target_link_libraries(vision_tests PRIVATE microdex::vision GTest::gtest_main GTest::gmock)
target_compile_options(vision_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(vision_tests DISCOVERY_TIMEOUT 60)

file(GLOB_RECURSE MICRODEX_CLIENT_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/client/*_test.cc)
if(MICRODEX_CLIENT_TESTS AND TARGET microdex)
  # progress_bar_test.cc tests the client's progress line directly.
  add_executable(client_tests ${MICRODEX_CLIENT_TESTS} ${PROJECT_SOURCE_DIR}/client/progress_bar.cc
                 ${PROJECT_SOURCE_DIR}/client/cli_options.cc)
  target_link_libraries(client_tests PRIVATE microdex_test_support GTest::gtest_main)
  target_compile_definitions(client_tests PRIVATE
    MICRODEX_CLI="$<TARGET_FILE:microdex>"
    MICRODEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MICRODEX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(client_tests microdex)
  # contour_command_test renders and writes images.
  target_link_libraries(client_tests PRIVATE microdex::vision opencv_imgcodecs)
  gtest_discover_tests(client_tests DISCOVERY_TIMEOUT 60)
endif()

# The process helpers shared by the executables (common/).
file(GLOB MICRODEX_COMMON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*_test.cc)
add_executable(common_tests ${MICRODEX_COMMON_TESTS})
target_link_libraries(common_tests PRIVATE microdex::common GTest::gtest_main GTest::gmock)
gtest_discover_tests(common_tests DISCOVERY_TIMEOUT 60)

# The device core (device/core): stage, simulation, follower, checks, execution.
file(GLOB MICRODEX_DEVICE_CORE_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/device/core/*_test.cc)
add_executable(device_tests ${MICRODEX_DEVICE_CORE_TESTS})
target_link_libraries(device_tests PRIVATE microdex::device_core GTest::gtest_main)
gtest_discover_tests(device_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(bench)
if(TARGET microdex)
  add_subdirectory(docs)
endif()
