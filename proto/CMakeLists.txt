# microdex::proto: the generated protobuf and gRPC code of microdex.v1 (and the
# standard health protocol's client stubs), built once as its own library, as gRPC's
# examples/cpp/route_guide does.
find_program(MICRODEX_GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)

set(MICRODEX_PROTOS microdex/v1/microdex.proto microdex/v1/device.proto
                    grpc/health/v1/health.proto)
set(MICRODEX_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${MICRODEX_PROTO_OUT})
set(MICRODEX_PROTO_SOURCES "")
foreach(proto ${MICRODEX_PROTOS})
  string(REGEX REPLACE "\\.proto$" "" stem ${proto})
  set(outputs ${MICRODEX_PROTO_OUT}/${stem}.pb.cc ${MICRODEX_PROTO_OUT}/${stem}.pb.h
              ${MICRODEX_PROTO_OUT}/${stem}.grpc.pb.cc ${MICRODEX_PROTO_OUT}/${stem}.grpc.pb.h)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND protobuf::protoc
    ARGS --grpc_out ${MICRODEX_PROTO_OUT} --cpp_out ${MICRODEX_PROTO_OUT}
         -I ${CMAKE_CURRENT_SOURCE_DIR}
         --plugin=protoc-gen-grpc=${MICRODEX_GRPC_CPP_PLUGIN}
         ${CMAKE_CURRENT_SOURCE_DIR}/${proto}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${proto}
    COMMENT "protoc ${proto}")
  list(APPEND MICRODEX_PROTO_SOURCES ${outputs})
endforeach()

add_library(microdex_proto STATIC ${MICRODEX_PROTO_SOURCES})
add_library(microdex::proto ALIAS microdex_proto)
target_include_directories(microdex_proto PUBLIC ${MICRODEX_PROTO_OUT})
target_link_libraries(microdex_proto PUBLIC gRPC::grpc++ protobuf::libprotobuf)

# microdex::proto_convert: planner values <-> microdex.v1 messages (adapters only).
add_library(microdex_proto_convert STATIC convert.cc status_code.cc)
add_library(microdex::proto_convert ALIAS microdex_proto_convert)
target_link_libraries(microdex_proto_convert PUBLIC microdex::proto microdex::planner)
target_compile_options(microdex_proto_convert PRIVATE -Wall -Wextra)
