# microdex::identity: content ids shared by the server and the device (the SHA-256 id
# of an object, the digest of a hand), so that both name what they hold alike. Planner
# types only: no gRPC, DDS or OpenCV.
add_library(microdex_identity STATIC content_id.cc sha256.cc)
add_library(microdex::identity ALIAS microdex_identity)
target_link_libraries(microdex_identity PUBLIC microdex::planner PRIVATE OpenSSL::Crypto)
target_compile_options(microdex_identity PRIVATE -Wall -Wextra)
