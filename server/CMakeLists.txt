# Who may call: bearer tokens and the loopback check, shared with microdex-dashboard
# (which guards its own HTTP address the same way).
add_library(microdex_server_access STATIC loopback_address.cc token_auth.cc)
add_library(microdex::server_access ALIAS microdex_server_access)
target_include_directories(microdex_server_access PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(microdex_server_access PRIVATE OpenSSL::Crypto)
target_compile_options(microdex_server_access PRIVATE -Wall -Wextra)

# microdex-server: the gRPC service over the planner (docs/architecture.md). The library
# holds everything but main(), so that tests link the same code.
add_library(microdex_server_core STATIC
  call_runner.cc calls.cc device_bridge.cc device_bridge_command.cc device_bridge_execution.cc device_bridge_service.cc goal_plan.cc
  disk_store.cc experiment_call.cc job.cc job_registry.cc job_store.cc map_cache.cc map_key.cc map_store.cc planner_service.cc
  precompute.cc problem.cc redis_store.cc server_config.cc server_metrics.cc worker_pool.cc)
add_library(microdex::server_core ALIAS microdex_server_core)
target_link_libraries(microdex_server_core PUBLIC microdex::server_access)
# The jobs of every replica in the shared Redis store.
target_sources(microdex_server_core PRIVATE shared_jobs.cc)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIREDIS REQUIRED IMPORTED_TARGET hiredis)
target_link_libraries(microdex_server_core
  PUBLIC microdex::flags microdex::planner microdex::identity microdex::proto_convert microdex::device_dds gRPC::grpc++
  PRIVATE prometheus-cpp::pull OpenSSL::Crypto PkgConfig::HIREDIS)
target_compile_definitions(microdex_server_core PRIVATE MICRODEX_VERSION="${PROJECT_VERSION}")
target_compile_options(microdex_server_core PRIVATE -Wall -Wextra)

# health_check.cc (`--health-check ADDR`) asks the health service as a client would.
add_executable(microdex-server main.cc health_check.cc)
target_link_libraries(microdex-server PRIVATE microdex::server_core microdex::common microdex::client gRPC::grpc++_reflection)
target_compile_options(microdex-server PRIVATE -Wall -Wextra)
