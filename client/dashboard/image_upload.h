#pragma once

#include <cstdint>
#include <string>

namespace microdex::dashboard {

/// The largest image the dashboard turns into an object, in pixels (4096 x 4096): the
/// contour tracer works on a 4x upsampled copy of the object's region, so this bounds
/// its memory too.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{4096} * 4096;

/// Whether the uploaded file at `path` is an image by its name (.png, .jpg or .jpeg,
/// any case), which the pages turn into an object as `microdex contour` does.
bool IsImageUpload(const std::string& path);

/// The outline of the image at `path` as an object file next to it (`path` + ".json"),
/// the object `microdex contour IMAGE --um-per-px X [--dark-object]` writes, named
/// after the image's file stem; returns that file's path. Only PNG and JPEG images of
/// at most kMaxImagePixels are decoded (their size is read from the header first).
/// @throws std::invalid_argument naming the image and the problem: not PNG or JPEG,
/// too many pixels, or what `microdex contour` refuses (no object, a uniform image, an
/// object touching the border, a non-positive scale).
std::string ImageToObjectFile(const std::string& path, double um_per_px, bool dark_object);

}  // namespace microdex::dashboard
