# microdex::device_recording: the recording format of executions (docs/recording.md):
# its entries, the one writer and the one reader, and the summary `microdex replay`
# prints. No DDS, no OpenCV, so that the CLI and the dashboard can read recordings.
add_library(microdex_device_recording STATIC
  recording_lines.cc recording_reader.cc recording_summary.cc recording_writer.cc)
add_library(microdex::device_recording ALIAS microdex_device_recording)
target_link_libraries(microdex_device_recording PUBLIC microdex::device_core)
target_compile_options(microdex_device_recording PRIVATE -Wall -Wextra)
