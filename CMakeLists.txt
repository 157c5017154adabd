cmake_minimum_required(VERSION 3.20)
# C is enabled for Cyclone DDS (its CMake package and idlc's generated C code).
project(microdex VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MICRODEX_BUILD_TESTS "Build the tests and benchmarks" ON)
# CI builds with it (scripts/test.sh), so that a change that warns does not land.
option(MICRODEX_WERROR "Treat compiler warnings as errors" OFF)
if(MICRODEX_WERROR)
  add_compile_options(-Werror)
endif()

# The libFuzzer targets (fuzz/): a clang build of its own (scripts/fuzz.sh), every
# library instrumented for coverage under ASan and UBSan.
option(MICRODEX_FUZZ "Build the libFuzzer targets (clang only; see fuzz/README.md)" OFF)
if(MICRODEX_FUZZ)
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)  # number formatting with a chosen precision, everywhere
find_package(PNG REQUIRED)
find_package(pugixml REQUIRED)
# The service (proto/, server/, client/lib/): gRPC, protobuf, prometheus-cpp, OpenSSL.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(prometheus-cpp CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)
# The device side (device/, vision/, the server's DDS bridge): Cyclone DDS and OpenCV.
find_package(CycloneDDS REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc video calib3d imgcodecs)

add_subdirectory(common)
add_subdirectory(flags)
add_subdirectory(planner)
add_subdirectory(identity)
add_subdirectory(vision)
add_subdirectory(device)
add_subdirectory(client)
add_subdirectory(proto)
add_subdirectory(server)
add_subdirectory(client/lib)
add_subdirectory(client/dashboard)
add_subdirectory(client/python)

if(MICRODEX_FUZZ)
  add_subdirectory(fuzz)
endif()
if(MICRODEX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/server)
  add_subdirectory(tests/integration)
  add_subdirectory(tests/deploy)
  add_subdirectory(tests/dashboard)
endif()
