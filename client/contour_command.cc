// `microdex contour`: an object file from an image of the object (vision/), for
// `microdex plan --object FILE`.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>


#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "client/image_file.h"
#include "planner/base/file_io.h"
#include "planner/io/object_file.h"
#include "vision/contour_extraction.h"

namespace microdex::cli {
namespace {

struct ContourOptions {
  std::optional<double> um_per_px;
  std::optional<double> epsilon_um;
  std::optional<double> smooth_um;
  std::optional<std::string> out;
  std::optional<std::string> name;
  bool dark_object = false;
  bool help = false;
};

FlagParser MakeParser(ContourOptions& o) {
  FlagParser p;
  p.AddDouble("um-per-px", &o.um_per_px, "X", "image scale in micrometres per pixel (required)");
  p.AddDouble("epsilon-um", &o.epsilon_um, "X",
              "Douglas-Peucker tolerance of a curve's points, in um [a quarter pixel]");
  p.AddDouble("smooth-um", &o.smooth_um, "X",
              "smooth a curve's traced boundary along its length first (Gaussian sd in um; "
              "its pixel staircase goes; a radius R shrinks by about X^2/2R) [none]");
  p.AddString("out", &o.out, "FILE", "write the object JSON here [standard output]");
  p.AddString("name", &o.name, "N", "object name [the image file stem]");
  p.AddBool("dark-object", &o.dark_object, "the object is darker than the background");
  p.AddBool("help", &o.help, "print this help");
  return p;
}

std::string Usage(const FlagParser& parser) {
  return "usage: microdex contour IMAGE --um-per-px X [flags]\n\n"
         "Extracts the outer contour of the largest object in IMAGE (any format OpenCV reads;\n"
         "the object brighter than the background unless --dark-object) and writes it as an\n"
         "object file (docs/formats.md): kind polygon when a few straight sides fit it,\n"
         "otherwise kind curve, its traced boundary (smoothed with --smooth-um) simplified\n"
         "within --epsilon-um. Prints the fitted error: the largest distance from the traced\n"
         "boundary (unsmoothed) to the object.\n"
         "y points up: y = -row * scale.\n\nflags:\n" +
         parser.Help() + std::string(kExitStatusHelp);
}

/// The largest distance, in um, from the traced boundary (simplified only within a
/// hundredth of a pixel, i.e. as traced) to the outline of `object`.
double FittedErrorUm(const cv::Mat& image, double um_per_px, vision::ExtractionOptions options,
                     const Contour& object) {
  options.tolerance_px = 0.01;
  options.smoothing_px = 0;  // against the boundary as traced
  double worst = 0;
  for (const Vec2& p : vision::ExtractContour(image, um_per_px, options)) {
    // The object's frame is centred on its centroid; the traced points are not.
    worst = std::max(worst, object.DistanceTo(p - object.centroid_input()));
  }
  return worst;
}

}  // namespace

int RunContourCommand(std::span<const std::string> args) {
  ContourOptions options;
  const FlagParser parser = MakeParser(options);
  const std::vector<std::string> positional = parser.Parse(args);
  if (options.help) {
    std::cout << Usage(parser);
    return kExitOk;
  }
  if (positional.size() != 1) {
    throw UsageError("contour expects one IMAGE argument, got " + std::to_string(positional.size()) +
                     " (see 'microdex contour --help')");
  }
  if (!options.um_per_px) throw UsageError("contour needs --um-per-px (the image scale)");
  const std::string& path = positional[0];
  const cv::Mat image = ReadObjectImage(path);

  vision::ExtractionOptions extraction;
  extraction.dark_object = options.dark_object;
  if (options.epsilon_um) {
    if (!(*options.epsilon_um > 0)) {
      throw UsageError("--epsilon-um must be positive, got " + fmt::format("{:g}", *options.epsilon_um));
    }
    extraction.tolerance_px = *options.epsilon_um / *options.um_per_px;
  }
  if (options.smooth_um) {
    if (!(*options.smooth_um > 0)) {
      throw UsageError("--smooth-um must be positive, got " + fmt::format("{:g}", *options.smooth_um));
    }
    extraction.smoothing_px = *options.smooth_um / *options.um_per_px;
  }
  const std::string name = options.name.value_or(std::filesystem::path(path).stem().string());
  const ObjectShape shape = vision::ExtractObject(image, *options.um_per_px, name, extraction);
  const Contour contour = Contour::Make(shape);  // what `plan` will check
  const std::string fit =
      fmt::format("fitted within {:.3g} um", FittedErrorUm(image, *options.um_per_px, extraction, contour));
  const std::string json = ObjectToJson(shape);
  if (!options.out) {
    std::cout << json;
    std::cerr << (shape.kind == ContourKind::kPolygon ? "polygon, " : "curve, ")
              << shape.points_um.size() << " points, " << fit << "\n";
    return kExitOk;
  }
  WriteFile(*options.out, json);
  std::cout << "wrote " << *options.out << ": " << (shape.kind == ContourKind::kPolygon ? "polygon" : "curve")
            << ", " << shape.points_um.size() << " points, area " << fmt::format("{:.1f}", contour.area_um2())
            << " um^2, perimeter " << fmt::format("{:.1f}", contour.perimeter_um()) << " um, " << fit << "\n";
  return kExitOk;
}

}  // namespace microdex::cli
