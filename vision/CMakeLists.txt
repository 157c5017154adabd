# microdex::vision: synthetic camera, calibration, pose tracking and contour
# extraction (OpenCV; depends on the planner's geometry only, see docs/architecture.md).
file(GLOB MICRODEX_VISION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(microdex_vision STATIC ${MICRODEX_VISION_SOURCES})
add_library(microdex::vision ALIAS microdex_vision)
target_include_directories(microdex_vision PUBLIC ${PROJECT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(microdex_vision
  PUBLIC microdex::planner opencv_core opencv_imgproc opencv_video opencv_calib3d)
target_compile_options(microdex_vision PRIVATE -Wall -Wextra)
