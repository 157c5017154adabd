#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

namespace microdex::vision::internal {

/// The polygon whose sides are straight-line fits to a dense closed boundary (image
/// px): a Douglas-Peucker simplification within `tolerance_px` splits the boundary
/// into sides; sides shorter than `min_side_px` are corners rounded by blur and are
/// dropped; a least-squares line is fitted to the middle of each remaining side,
/// away from the rounded corners; the vertices are the intersections of consecutive
/// lines, so blur-rounded corners come back sharp. Empty when fewer than 3 sides
/// remain or two consecutive sides are (nearly) parallel.
std::vector<cv::Point2f> FitPolygon(const std::vector<cv::Point2f>& boundary, double tolerance_px,
                                    double min_side_px);

}  // namespace microdex::vision::internal
