#include "client/image_file.h"

#include <filesystem>
#include <stdexcept>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include "planner/io/file_problem.h"

namespace microdex::cli {

cv::Mat ReadObjectImage(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::invalid_argument(UnreadableFileMessage("image", path));
  }
  // OpenCV's own warning lines ("[ WARN:0@...] imread_(...)") would repeat our message.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  cv::Mat image = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  if (image.empty()) {
    throw std::invalid_argument("cannot read an image from '" + path +
                                "': not an image format OpenCV reads (PNG, JPEG, TIFF, BMP, ...)");
  }
  return image;
}

}  // namespace microdex::cli
