# Cross-process tests of microdex-server: each test starts the real binary on
# 127.0.0.1 (kernel-chosen ports) and talks to it through microdex::client.
find_package(GTest REQUIRED)
include(GoogleTest)

# The sanitized trees (scripts/sanitize.sh) run the same processes several times slower:
# their ctest timeouts grow by this whole factor, as the helpers' waits by
# MICRODEX_TIMEOUT_SCALE (wait_until.h).
set(MICRODEX_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor of the integration tests' ctest timeouts")
math(EXPR timeout_240 "240 * ${MICRODEX_TEST_TIMEOUT_SCALE}")
math(EXPR timeout_300 "300 * ${MICRODEX_TEST_TIMEOUT_SCALE}")

add_library(microdex_server_process STATIC server_process.cc)
target_include_directories(microdex_server_process PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(microdex_server_process PUBLIC microdex::client)
target_compile_definitions(microdex_server_process PRIVATE
  MICRODEX_SERVER_BIN="$<TARGET_FILE:microdex-server>")

# The job calls that the jobs tests share (they check with gtest).
add_library(microdex_job_calls STATIC job_calls.cc)
target_link_libraries(microdex_job_calls PUBLIC microdex_server_process GTest::gtest)

add_executable(integration_tests service_test.cc remote_client_test.cc experiment_rpc_test.cc
  map_image_test.cc jobs_test.cc)
target_link_libraries(integration_tests PRIVATE microdex_server_process microdex_job_calls microdex::identity
  GTest::gtest_main)
add_dependencies(integration_tests microdex-server)
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS integration_tests TIMEOUT ${timeout_300})

# The real `microdex` binary offline and with --server against a real server: the
# same stdout and files.
add_executable(cli_integration_tests cli_test.cc cli_exit_codes_test.cc cli_process.cc)
target_link_libraries(cli_integration_tests PRIVATE microdex_server_process GTest::gtest_main)
target_compile_definitions(cli_integration_tests PRIVATE MICRODEX_CLI_BIN="$<TARGET_FILE:microdex>")
add_dependencies(cli_integration_tests microdex microdex-server)
gtest_discover_tests(cli_integration_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS cli_integration_tests TIMEOUT ${timeout_300})

# Shared deployments: replicas and batch shards sharing a real redis-server on loopback.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIREDIS REQUIRED IMPORTED_TARGET hiredis)
add_executable(shared_cache_tests shared_cache_test.cc redis_outage_test.cc redis_process.cc
  shared_jobs_test.cc)
target_link_libraries(shared_cache_tests PRIVATE microdex_server_process microdex_job_calls PkgConfig::HIREDIS
                      GTest::gtest_main)
add_dependencies(shared_cache_tests microdex-server)
gtest_discover_tests(shared_cache_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS shared_cache_tests TIMEOUT ${timeout_300})

# The load benchmark (run by hand, see tests/bench/README.md): its own server and
# 16 concurrent callers planning from cached maps.
add_executable(microdex_load_bench load_bench.cc)
target_link_libraries(microdex_load_bench PRIVATE microdex_server_process)
add_dependencies(microdex_load_bench microdex-server)

# The Python package and its example (examples/plan_rotation.py) against the real server.
add_test(NAME python_client
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.py
                 $<TARGET_FILE:microdex-server> ${PROJECT_BINARY_DIR}/client/python/package
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(python_client PROPERTIES TIMEOUT 300)
add_test(NAME python_package_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_install_test.sh ${PROJECT_BINARY_DIR})

# The device side over real Cyclone DDS on loopback: microdex-device, microdex-server
# with --device-domain and the `microdex` client, each test in a DDS domain of its own.
add_executable(device_integration_tests device_test.cc device_cli_test.cc device_process.cc
  cli_process.cc device_localisation_test.cc device_placement_test.cc)
target_link_libraries(device_integration_tests PRIVATE microdex_server_process microdex::device_dds
  GTest::gtest_main)
target_compile_definitions(device_integration_tests PRIVATE
  MICRODEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MICRODEX_DEVICE_BIN="$<TARGET_FILE:microdex-device>"
  MICRODEX_STAGE_SIM_BIN="$<TARGET_FILE:microdex-stage-sim>"
  MICRODEX_CLI_BIN="$<TARGET_FILE:microdex>"
  MICRODEX_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/cyclonedds-loopback.xml")
add_dependencies(device_integration_tests microdex-device microdex-stage-sim microdex-server microdex)
gtest_discover_tests(device_integration_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS device_integration_tests TIMEOUT ${timeout_240})

# A day of executions on one daemon (Home and ResetScene between them) against fresh
# daemons: its own executable for its longer timeout (some 25 executions).
add_executable(device_day_tests device_day_test.cc device_process.cc)
target_link_libraries(device_day_tests PRIVATE microdex_server_process microdex::device_dds
  microdex::device_recording GTest::gtest_main)
target_compile_definitions(device_day_tests PRIVATE
  MICRODEX_DEVICE_BIN="$<TARGET_FILE:microdex-device>"
  MICRODEX_STAGE_SIM_BIN="$<TARGET_FILE:microdex-stage-sim>"
  MICRODEX_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/cyclonedds-loopback.xml")
add_dependencies(device_day_tests microdex-device microdex-stage-sim microdex-server)
gtest_discover_tests(device_day_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS device_day_tests TIMEOUT 900)

# The soak (microdex_soak --minutes N): both kinds of server, Redis and the daemon under
# mixed traffic and injected faults, checked against offline answers. CI runs two
# minutes of it; the long run is by hand (tests/bench/README.md).
add_executable(microdex_soak soak_main.cc soak_oracle.cc soak_rig.cc device_process.cc
  redis_process.cc)
target_link_libraries(microdex_soak PRIVATE microdex_server_process microdex::device_dds
  PkgConfig::HIREDIS)
target_compile_definitions(microdex_soak PRIVATE
  MICRODEX_DEVICE_BIN="$<TARGET_FILE:microdex-device>"
  MICRODEX_STAGE_SIM_BIN="$<TARGET_FILE:microdex-stage-sim>"
  MICRODEX_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/cyclonedds-loopback.xml")
add_dependencies(microdex_soak microdex-device microdex-stage-sim microdex-server)
add_test(NAME soak_2min COMMAND microdex_soak --minutes 2 --fault-every-s 3)
set_tests_properties(soak_2min PROPERTIES TIMEOUT 900)
