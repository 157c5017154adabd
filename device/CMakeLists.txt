# device/: the device side. core/ is the DDS-free part (stage driver, simulation,
# follower, safety checks); dds/ the DDS types and their C++ wrapper; daemon/ the
# microdex-device executable.
add_subdirectory(core)
add_subdirectory(dds)
add_subdirectory(daemon)
