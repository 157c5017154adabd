#include "client/image_file.h"

#include <stdexcept>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include "planner/base/file_io.h"

namespace microdex::cli {

cv::Mat ReadObjectImage(const std::string& path) {
  const std::string bytes = ReadFile(path, "image");
  // OpenCV's own warning lines ("[ WARN:0@...] imdecode_(...)") would repeat our message.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  cv::Mat image = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data())),
                               cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  if (image.empty()) {
    throw std::invalid_argument("cannot read an image from '" + path +
                                "': not an image format OpenCV reads (PNG, JPEG, TIFF, BMP, ...)");
  }
  return image;
}

}  // namespace microdex::cli
