// The CLI with drawings (docs/object-formats.md): the documented example commands as
// written, --um-per-unit and the object warnings.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/client/run_cli.h"

namespace microdex {
namespace {

using testing::CliResult;
using testing::RunCli;
using testing::TestDir;
using ::testing::HasSubstr;
using ::testing::Not;

/// A test directory in which examples/ is the repository's, so that the documented
/// commands run as written.
std::filesystem::path DirWithExamples() {
  std::filesystem::path dir = TestDir();
  const std::filesystem::path source =
      std::filesystem::path(MICRODEX_TEST_DATA_DIR).parent_path().parent_path();
  std::filesystem::create_directory_symlink(source / "examples", dir / "examples");
  return dir;
}

// The commands of docs/object-formats.md, section Examples.
TEST(ObjectImportTest, DocumentedSvgExampleRuns) {
  const CliResult run = RunCli(DirWithExamples(),
                               "maps --object examples/bracket_inkscape.svg --step-um 1 --no-images");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("bracket_inkscape"));
  EXPECT_THAT(run.err, Not(HasSubstr("warning")));
}

TEST(ObjectImportTest, DocumentedDxfExampleRuns) {
  const CliResult run =
      RunCli(DirWithExamples(), "plan --object examples/slot_arcs.dxf --rotate 30 --no-files");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("status    found"));
  EXPECT_THAT(run.err, Not(HasSubstr("warning")));
}

// Verifies that a drawing in the wrong units is warned about, with its size, and that
// --um-per-unit brings it to its intended size without a warning.
TEST(ObjectImportTest, UmPerUnitOverridesTheDocumentUnits) {
  const auto dir = TestDir();
  testing::WriteText(dir, "part.svg",
                     R"svg(<svg width="20mm" height="20mm" viewBox="0 0 20 20">
                       <rect x="5" y="5" width="10" height="8"/></svg>)svg");
  const CliResult as_drawn = RunCli(dir, "maps --object part.svg --step-um 400 --no-images");
  ASSERT_EQ(as_drawn.exit_code, 0) << as_drawn.err;
  EXPECT_THAT(as_drawn.err, HasSubstr("warning: object 'part' is 1e+04 x 8000 um, outside the "
                                      "usual 1 to 200 um"));
  const CliResult scaled =
      RunCli(dir, "maps --object part.svg --um-per-unit 5 --step-um 2 --no-images");
  ASSERT_EQ(scaled.exit_code, 0) << scaled.err;
  EXPECT_THAT(scaled.err, Not(HasSubstr("warning")));
  EXPECT_THAT(scaled.out, HasSubstr("samples   90 at step 2 um"));  // 180 um of perimeter at a 2 um step
  const CliResult bad = RunCli(dir, "maps --object part.svg --um-per-unit -1 --no-images");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("um per drawing unit must be a positive number, got -1"));
}

TEST(ObjectImportTest, WarnsOfAFingerLargerThanTheObject) {
  const auto dir = TestDir();
  testing::WriteText(dir, "tiny.svg", R"svg(<svg><circle r="3"/></svg>)svg");
  const CliResult run = RunCli(dir, "maps --object tiny.svg --step-um 0.5 --no-images");
  // 3.001 um: the chords' vertices, rounded to 0.001 um, about the polygon's centroid.
  EXPECT_THAT(run.err, HasSubstr("warning: the finger radius 5 um is larger than object 'tiny' "
                                 "(3.001 um from its centroid to its farthest point)"));
}

}  // namespace
}  // namespace microdex
