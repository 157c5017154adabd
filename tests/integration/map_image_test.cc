// GetMapImage against a real microdex-server: the PNG it returns is the figure drawn
// in this process from maps computed in this process (independent of the server, its
// cache and its transport), with the title `microdex maps` gives the same figure
// offline (the object, condition and parameters), and a valid PNG of the size it states.
#include <cstdint>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "client/lib/remote_client.h"
#include "planner/contact/grasp_model.h"
#include "planner/geometry/sampling.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"
#include "planner/figures/map_figures.h"
#include "planner/maps/d3_share.h"
#include "planner/maps/full_maps.h"
#include "tests/integration/server_process.h"

namespace microdex {
namespace {

using client::RemoteClient;
using testing::ServerProcess;
using testing::TempDir;

// The big-endian 32-bit integer at `at` of `bytes`.
std::uint32_t BigEndian32(const std::string& bytes, size_t at) {
  std::uint32_t value = 0;
  for (size_t i = 0; i < 4; ++i) value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

// Checks the PNG signature and that the IHDR chunk states `width` x `height`.
void ExpectPngOfSize(const std::string& png, int width, int height) {
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(BigEndian32(png, 16), static_cast<std::uint32_t>(width));
  EXPECT_EQ(BigEndian32(png, 20), static_cast<std::uint32_t>(height));
}

class MapImageTest : public ::testing::Test {
 protected:
  MapImageTest() : server_(dir_.path() / "cache"), client_(server_.connect()) {
    const ModelParams params = DefaultParamsFor("builtin:polygon");
    sampled_ = std::make_shared<const SampledContour>(Contour::Make(BuiltinObject("polygon")), params);
    ComputeFullMaps(GraspModel(sampled_, params), kMaxFullK, 2, StopCondition(), nullptr, maps_);
  }

  v1::MapImage Fetch(v1::MapImageKind kind, int slice_sample) const {
    v1::MapImageRequest request;
    request.mutable_object()->set_builtin("polygon");
    request.set_kind(kind);
    request.set_slice_sample(slice_sample);
    grpc::ClientContext context;
    client_.Prepare(context, std::chrono::seconds(120));
    v1::MapImage image;
    const grpc::Status status = client_.stub().GetMapImage(&context, request, &image);
    EXPECT_TRUE(status.ok()) << status.error_message();
    return image;
  }

  TempDir dir_;
  ServerProcess server_;
  RemoteClient client_;
  std::shared_ptr<const SampledContour> sampled_;
  FullMaps maps_;
};

TEST_F(MapImageTest, M2ImageIsTheOfflineFigure) {
  const Figure figure = M2Figure(maps_, M2Title("polygon", DefaultParamsFor("builtin:polygon")));
  const v1::MapImage image = Fetch(v1::MAP_IMAGE_KIND_M2, 0);
  EXPECT_EQ(image.width(), figure.width);
  EXPECT_EQ(image.height(), figure.height);
  ExpectPngOfSize(image.png(), figure.width, figure.height);
  EXPECT_TRUE(image.png() == FigurePng(figure)) << "the server's PNG differs from the offline one";
}

TEST_F(MapImageTest, D3SliceImageIsTheOfflineFigure) {
  const int removed = DefaultD3RemovedSample(ComputeD3Share(maps_), *sampled_);
  ASSERT_GE(removed, 0);
  const Figure figure =
      D3SliceFigure(maps_, nullptr, removed,
                    D3SliceTitle("polygon", sampled_->sample(removed).s_um, DefaultParamsFor("builtin:polygon")));
  const v1::MapImage image = Fetch(v1::MAP_IMAGE_KIND_D3_SLICE, removed);
  ExpectPngOfSize(image.png(), figure.width, figure.height);
  EXPECT_TRUE(image.png() == FigurePng(figure)) << "the server's PNG differs from the offline one";
}

}  // namespace
}  // namespace microdex
