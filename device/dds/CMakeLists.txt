# microdex::device_types: the C code that idlc generates from microdex_device.idl.
# microdex::device_dds: the C++ wrapper over it (participant, typed readers and
# writers, every topic with its QoS), used by the daemon, the server's bridge and the
# tests.
find_program(IDLC idlc REQUIRED)

set(MICRODEX_IDL ${CMAKE_CURRENT_SOURCE_DIR}/microdex_device.idl)
set(MICRODEX_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen/device/dds)
file(MAKE_DIRECTORY ${MICRODEX_IDL_OUT})
add_custom_command(
  OUTPUT ${MICRODEX_IDL_OUT}/microdex_device.c ${MICRODEX_IDL_OUT}/microdex_device.h
  COMMAND ${IDLC} -l c -o ${MICRODEX_IDL_OUT} ${MICRODEX_IDL}
  DEPENDS ${MICRODEX_IDL}
  COMMENT "idlc microdex_device.idl")

add_library(microdex_device_types STATIC ${MICRODEX_IDL_OUT}/microdex_device.c)
add_library(microdex::device_types ALIAS microdex_device_types)
target_include_directories(microdex_device_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/gen)
target_link_libraries(microdex_device_types PUBLIC CycloneDDS::ddsc)

add_library(microdex_device_dds STATIC codec.cc participant.cc)
add_library(microdex::device_dds ALIAS microdex_device_dds)
target_include_directories(microdex_device_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(microdex_device_dds PUBLIC microdex::device_types microdex::device_core)
target_compile_options(microdex_device_dds PRIVATE -Wall -Wextra)
