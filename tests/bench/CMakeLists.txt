# Benchmarks: built with the tests, run by hand (see README), never timed in tests.
find_package(benchmark REQUIRED)
file(GLOB MICRODEX_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(src ${MICRODEX_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE microdex_test_support benchmark::benchmark)
endforeach()
if(TARGET tracking_bench)
  target_link_libraries(tracking_bench PRIVATE microdex::vision)
endif()
# plan_bench compares the search against its previous version, frozen in baseline/.
target_sources(plan_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/baseline/previous_graph_search.cc)
