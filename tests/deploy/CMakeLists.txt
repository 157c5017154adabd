# deploy/ kept honest: the deployment modes of the binaries (--check-config,
# --health-check).
add_test(NAME deploy_modes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/modes_test.py
                 $<TARGET_FILE:microdex-server> $<TARGET_FILE:microdex-device> $<TARGET_FILE:microdex>
                 ${PROJECT_SOURCE_DIR}/deploy/dds/cyclonedds-loopback.xml)
set_tests_properties(deploy_modes PROPERTIES TIMEOUT 600 LABELS deploy)
