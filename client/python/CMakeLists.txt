# The Python package `microdex` (client/python/microdex) with its stubs, generated with
# protoc and Debian's grpc_python_plugin, assembled in <build>/client/python/package
# (what the tests put on sys.path) and installed (component "python", scripts/install.sh)
# where Debian's python3 looks: its first site-packages directory,
# /usr/local/lib/python3.X/dist-packages.
find_program(MICRODEX_GRPC_PYTHON_PLUGIN grpc_python_plugin REQUIRED)
set(MICRODEX_PYTHON /usr/bin/python3 CACHE FILEPATH "the Python interpreter the package is for")
if(NOT DEFINED MICRODEX_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${MICRODEX_PYTHON} -c "import site; print(site.getsitepackages()[0])"
                  OUTPUT_VARIABLE MICRODEX_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(MICRODEX_PYTHON_INSTALL_DIR ${MICRODEX_PYTHON_SITE} CACHE PATH
      "where `cmake --install --component python` puts the package microdex")
endif()

set(MICRODEX_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/package)
set(MICRODEX_PROTOS ${PROJECT_SOURCE_DIR}/proto/microdex/v1/microdex.proto
                    ${PROJECT_SOURCE_DIR}/proto/microdex/v1/device.proto)
set(MICRODEX_PYTHON_STUBS ${MICRODEX_PYTHON_PACKAGE}/microdex/v1/microdex_pb2.py
                          ${MICRODEX_PYTHON_PACKAGE}/microdex/v1/microdex_pb2_grpc.py
                          ${MICRODEX_PYTHON_PACKAGE}/microdex/v1/device_pb2.py
                          ${MICRODEX_PYTHON_PACKAGE}/microdex/v1/device_pb2_grpc.py)
add_custom_command(
  OUTPUT ${MICRODEX_PYTHON_STUBS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MICRODEX_PYTHON_PACKAGE}
  COMMAND protobuf::protoc -I ${PROJECT_SOURCE_DIR}/proto --python_out ${MICRODEX_PYTHON_PACKAGE}
          --grpc_out ${MICRODEX_PYTHON_PACKAGE}
          --plugin=protoc-gen-grpc=${MICRODEX_GRPC_PYTHON_PLUGIN} ${MICRODEX_PROTOS}
  COMMAND ${CMAKE_COMMAND} -E touch ${MICRODEX_PYTHON_PACKAGE}/microdex/v1/__init__.py
  DEPENDS ${MICRODEX_PROTOS}
  COMMENT "Python stubs of microdex.v1")

# The package's own modules, copied next to the stubs.
file(GLOB MICRODEX_PYTHON_MODULES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/microdex/*.py)
set(MICRODEX_PYTHON_COPIES "")
foreach(module ${MICRODEX_PYTHON_MODULES})
  get_filename_component(name ${module} NAME)
  set(copy ${MICRODEX_PYTHON_PACKAGE}/microdex/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${module} ${copy}
                     DEPENDS ${module})
  list(APPEND MICRODEX_PYTHON_COPIES ${copy})
endforeach()
add_custom_target(microdex_python_package ALL DEPENDS ${MICRODEX_PYTHON_STUBS} ${MICRODEX_PYTHON_COPIES})

install(DIRECTORY ${MICRODEX_PYTHON_PACKAGE}/microdex DESTINATION ${MICRODEX_PYTHON_INSTALL_DIR}
        COMPONENT python FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
