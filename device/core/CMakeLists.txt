# microdex::device_core: stage driver interface, simulated stage and object,
# trajectory checks and follower, in-process simulated execution. No DDS, no OpenCV.
file(GLOB MICRODEX_DEVICE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(microdex_device_core STATIC ${MICRODEX_DEVICE_CORE_SOURCES})
add_library(microdex::device_core ALIAS microdex_device_core)
target_link_libraries(microdex_device_core PUBLIC microdex::planner)
target_compile_options(microdex_device_core PRIVATE -Wall -Wextra)
