cmake_minimum_required(VERSION 3.20)
project(microdex VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MICRODEX_BUILD_TESTS "Build the tests and benchmarks" ON)

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PNG REQUIRED)

add_subdirectory(planner)
add_subdirectory(client)

if(MICRODEX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
