# deploy/ kept honest: the deployment modes of the binaries (--check-config,
# --health-check), every command line of the manifests, compose file, units and
# Containerfile through --check-config, and the compose stack as processes on loopback.
# The dashboard's binary joins once its target exists.
set(MICRODEX_DEPLOY_BINARIES $<TARGET_FILE:microdex-server> $<TARGET_FILE:microdex-device>
    $<TARGET_FILE:microdex>)
if(TARGET microdex-dashboard)
  list(APPEND MICRODEX_DEPLOY_BINARIES $<TARGET_FILE:microdex-dashboard>)
endif()

add_test(NAME deploy_modes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/modes_test.py
                 $<TARGET_FILE:microdex-server> $<TARGET_FILE:microdex-device> $<TARGET_FILE:microdex>
                 ${PROJECT_SOURCE_DIR}/deploy/dds/cyclonedds-loopback.xml)
add_test(NAME deploy_manifests
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/manifests_test.py ${MICRODEX_DEPLOY_BINARIES})
add_test(NAME deploy_stack
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stack_test.py ${MICRODEX_DEPLOY_BINARIES})
set_tests_properties(deploy_modes deploy_manifests deploy_stack PROPERTIES TIMEOUT 600 LABELS deploy)

# The images (podman, root, runc): minutes, and the base image must exist
# (deploy/containers/make-base.sh), so only with -DMICRODEX_CONTAINER_TESTS=ON.
option(MICRODEX_CONTAINER_TESTS "Build and start the container images in a test (podman)" OFF)
if(MICRODEX_CONTAINER_TESTS)
  add_test(NAME deploy_images
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/images_test.py ${PROJECT_BINARY_DIR})
  set_tests_properties(deploy_images PROPERTIES TIMEOUT 1800 LABELS "deploy;containers" RUN_SERIAL TRUE
                       SKIP_RETURN_CODE 77)
endif()
