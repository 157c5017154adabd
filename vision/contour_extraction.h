#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "planner/geometry/contour.h"

namespace microdex::vision {

/// Tuning of ExtractContour and ExtractObject.
struct ExtractionOptions {
  /// True for an object darker than its background (inverts the image first).
  bool dark_object = false;
  /// Subpixel upsampling factor before the iso-contour is traced.
  int upsample = 4;
  /// Douglas-Peucker tolerance of the returned contour, in image pixels.
  double tolerance_px = 0.25;
  /// Gaussian smoothing of the traced boundary along its length before it is
  /// simplified (a curve's pixel staircase goes, its shape stays): the kernel's sd in
  /// image pixels, 0 for none. A round part of radius R moves inward by about
  /// smoothing_px^2 / (2 R).
  double smoothing_px = 0.0;
  /// ExtractObject reports a polygon when a simplification within
  /// `polygon_tolerance_px` has at most `max_polygon_vertices` sides (its vertices are
  /// then the intersections of lines fitted to the sides, see internal::FitPolygon).
  double polygon_tolerance_px = 1.0;
  /// Above this many sides the object is a curve.
  int max_polygon_vertices = 12;
};

/// The outer boundary of the largest object in a gray image (any depth; colour is
/// converted to gray), in micrometres: an Otsu split into object and background, then
/// the iso-contour at the level halfway between their mean levels (where a blurred edge
/// crosses its true position), traced on an upsampled copy (subpixel; the half-pixel
/// inward bias of the traced pixel chain is corrected), simplified within
/// `tolerance_px`. Coordinates are not centred: x = column * um_per_px, y = -row *
/// um_per_px (y up, as on the stage), rounded to 0.001 um, counter-clockwise.
/// @throws std::invalid_argument naming the problem: an empty image, a non-positive
/// or non-finite `um_per_px`, a uniform image, no object found, an object touching
/// the image border, or an option out of range.
std::vector<Vec2> ExtractContour(const cv::Mat& image, double um_per_px,
                                 const ExtractionOptions& options = {});

/// ExtractContour as an object (write it with microdex::ObjectToJson, the planner's
/// object-file writer): kind polygon with few vertices when the boundary is a polygon
/// within `polygon_tolerance_px`, otherwise kind curve with the dense points.
/// @throws std::invalid_argument as ExtractContour does.
ObjectShape ExtractObject(const cv::Mat& image, double um_per_px, const std::string& name,
                          const ExtractionOptions& options = {});

}  // namespace microdex::vision
