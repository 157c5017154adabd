# Unit tests of the service's parts (no process, no network).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB MICRODEX_SERVER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(server_tests ${MICRODEX_SERVER_TESTS})
target_link_libraries(server_tests PRIVATE microdex::server_core GTest::gtest_main)
gtest_discover_tests(server_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS server_tests)
