# device/: the device side. core/ is the DDS-free part (stage driver, simulation,
# follower, safety checks); dds/ holds the daemon over Cyclone DDS.
add_subdirectory(core)
