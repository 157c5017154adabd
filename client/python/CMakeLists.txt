# The Python client's stubs, generated with protoc and Debian's grpc_python_plugin.
find_program(MICRODEX_GRPC_PYTHON_PLUGIN grpc_python_plugin REQUIRED)
set(MICRODEX_PYTHON_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(MICRODEX_PYTHON_STUBS ${MICRODEX_PYTHON_GEN}/microdex/v1/microdex_pb2.py
                          ${MICRODEX_PYTHON_GEN}/microdex/v1/microdex_pb2_grpc.py)
add_custom_command(
  OUTPUT ${MICRODEX_PYTHON_STUBS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MICRODEX_PYTHON_GEN}
  COMMAND protobuf::protoc -I ${PROJECT_SOURCE_DIR}/proto --python_out ${MICRODEX_PYTHON_GEN}
          --grpc_out ${MICRODEX_PYTHON_GEN}
          --plugin=protoc-gen-grpc=${MICRODEX_GRPC_PYTHON_PLUGIN}
          ${PROJECT_SOURCE_DIR}/proto/microdex/v1/microdex.proto
  DEPENDS ${PROJECT_SOURCE_DIR}/proto/microdex/v1/microdex.proto
  COMMENT "Python stubs of microdex.v1")
add_custom_target(microdex_python_stubs ALL DEPENDS ${MICRODEX_PYTHON_STUBS})
