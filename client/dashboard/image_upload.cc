#include "client/dashboard/image_upload.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "client/image_file.h"
#include "planner/base/file_io.h"
#include "planner/io/json_values.h"
#include "planner/io/object_file.h"
#include "vision/contour_extraction.h"

namespace microdex::dashboard {
namespace {

// A big-endian unsigned integer of `bytes` bytes at `at` of `data` (in range).
std::uint64_t BigEndian(std::string_view data, std::size_t at, int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value = (value << 8) | static_cast<unsigned char>(data[at + i]);
  return value;
}

// Width and height from a PNG's IHDR chunk, which the format puts first.
std::optional<std::pair<std::uint64_t, std::uint64_t>> PngSize(std::string_view data) {
  constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
  if (data.size() < 24 || !data.starts_with(kSignature) || data.substr(12, 4) != "IHDR") {
    return std::nullopt;
  }
  return std::pair{BigEndian(data, 16, 4), BigEndian(data, 20, 4)};
}

// Width and height from a JPEG's start-of-frame segment (SOF0..SOF15 but the DHT, JPG
// and DAC markers C4, C8, CC), found by walking the segments before it.
std::optional<std::pair<std::uint64_t, std::uint64_t>> JpegSize(std::string_view data) {
  if (data.size() < 4 || static_cast<unsigned char>(data[0]) != 0xFF ||
      static_cast<unsigned char>(data[1]) != 0xD8) {
    return std::nullopt;
  }
  for (std::size_t at = 2; at + 4 <= data.size();) {
    if (static_cast<unsigned char>(data[at]) != 0xFF) return std::nullopt;
    const unsigned marker = static_cast<unsigned char>(data[at + 1]);
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length
      at += 2;
      continue;
    }
    const std::uint64_t length = BigEndian(data, at + 2, 2);
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 &&
                       marker != 0xCC;
    if (frame) {
      if (at + 9 > data.size()) return std::nullopt;
      return std::pair{BigEndian(data, at + 7, 2), BigEndian(data, at + 5, 2)};
    }
    at += 2 + length;
  }
  return std::nullopt;
}

}  // namespace

bool IsImageUpload(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return extension == ".png" || extension == ".jpg" || extension == ".jpeg";
}

std::string ImageToObjectFile(const std::string& path, double um_per_px, bool dark_object) {
  const std::string bytes = ReadFile(path, "image");
  std::optional<std::pair<std::uint64_t, std::uint64_t>> size = PngSize(bytes);
  if (!size) size = JpegSize(bytes);
  if (!size) {
    throw std::invalid_argument("cannot read an image from '" + path +
                                "': the dashboard reads PNG and JPEG images, and this is neither");
  }
  const auto [width, height] = *size;
  // Each side first, so that the product cannot overflow.
  if (width > kMaxImagePixels || height > kMaxImagePixels || width * height > kMaxImagePixels) {
    throw std::invalid_argument("the image '" + path + "' has " + std::to_string(width) + " x " +
                                std::to_string(height) + " pixels, more than " +
                                std::to_string(kMaxImagePixels) + " (4096 x 4096)");
  }
  vision::ExtractionOptions extraction;
  extraction.dark_object = dark_object;
  const ObjectShape shape =
      vision::ExtractObject(cli::ReadObjectImage(path), um_per_px,
                            std::filesystem::path(path).stem().string(), extraction);
  std::string object_path = path + ".json";
  WriteFile(object_path, ObjectToJson(shape));
  return object_path;
}

}  // namespace microdex::dashboard
