# microdex::client: the small C++ client library of microdex-server (the `--server`
# mode of the CLI, the integration tests and the load benchmark use it).
add_library(microdex_client STATIC remote_client.cc)
add_library(microdex::client ALIAS microdex_client)
target_link_libraries(microdex_client PUBLIC microdex::proto_convert gRPC::grpc++)
target_compile_options(microdex_client PRIVATE -Wall -Wextra)
