#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

namespace microdex::cli {

/// The image at `path` as `microdex contour` reads it: any format OpenCV reads, any
/// depth, colour kept (vision::ExtractContour turns it gray).
/// @throws std::invalid_argument naming the path: not a readable file, or not an image
/// format OpenCV reads.
cv::Mat ReadObjectImage(const std::string& path);

}  // namespace microdex::cli
