# device/: the device side. core/ is the DDS-free part (stage driver, simulation,
# follower, safety checks); recording/ the execution recordings; dds/ the DDS types
# and their C++ wrapper; daemon/ the microdex-device executable; stage_sim/ the stage
# controller simulator.
add_subdirectory(core)
add_subdirectory(recording)
add_subdirectory(dds)
add_subdirectory(daemon)
add_subdirectory(stage_sim)
