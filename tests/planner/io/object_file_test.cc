#include "planner/io/object_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace microdex {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

using Points = std::vector<std::pair<double, double>>;

/// `points` as (x, y) pairs, which gtest prints readably.
Points AsPairs(const std::vector<Vec2>& points) {
  Points pairs;
  for (const Vec2& p : points) pairs.emplace_back(p.x, p.y);
  return pairs;
}

/// The message of the invalid_argument that ParseObjectJson throws for `text`.
std::string ParseError(const std::string& text) {
  try {
    ParseObjectJson(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

/// The message of the invalid_argument that ReadObjectFile throws for `path`.
std::string ReadError(const std::string& path) {
  try {
    ReadObjectFile(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

/// Writes `text` to a file named `name` in a folder of its own for this test.
std::string WriteFile(const std::string& name, const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / (std::string("object_file_") + info->name());
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

TEST(ParseObjectJsonTest, ReadsPolygon) {
  const ObjectShape shape = ParseObjectJson(
      R"({"name": "tri", "kind": "polygon", "vertices_um": [[0, 0], [10.5, 0], [0, -2]]})");
  EXPECT_EQ(shape.name, "tri");
  EXPECT_EQ(shape.kind, ContourKind::kPolygon);
  EXPECT_EQ(AsPairs(shape.points_um), (Points{{0, 0}, {10.5, 0}, {0, -2}}));
}

TEST(ParseObjectJsonTest, ReadsCurve) {
  const ObjectShape shape =
      ParseObjectJson(R"({"kind": "curve", "points_um": [[1, 2], [3, 4], [5, 7]], "name": "c"})");
  EXPECT_EQ(shape.name, "c");
  EXPECT_EQ(shape.kind, ContourKind::kCurve);
  EXPECT_EQ(AsPairs(shape.points_um), (Points{{1, 2}, {3, 4}, {5, 7}}));
}

TEST(ParseObjectJsonTest, NameIsOptional) {
  EXPECT_EQ(ParseObjectJson(R"({"kind": "polygon", "vertices_um": []})").name, "");
}

TEST(ParseObjectJsonTest, ObjectToJsonRoundTripsExactly) {
  for (ContourKind kind : {ContourKind::kPolygon, ContourKind::kCurve}) {
    const ObjectShape shape{"odd \"name\"", kind, {{0.1, -2.5}, {123.456, 1e-3}, {1.0 / 3, 7}}};
    const ObjectShape back = ParseObjectJson(ObjectToJson(shape));
    EXPECT_EQ(back.name, shape.name);
    EXPECT_EQ(back.kind, shape.kind);
    EXPECT_EQ(back.points_um, shape.points_um);
  }
}

TEST(ParseObjectJsonTest, ObjectToJsonUsesTheListKeyOfTheKind) {
  EXPECT_THAT(ObjectToJson({"p", ContourKind::kPolygon, {{1, 2}}}),
              HasSubstr(R"("vertices_um":[[1.0,2.0]])"));
  EXPECT_THAT(ObjectToJson({"c", ContourKind::kCurve, {{1, 2}}}),
              HasSubstr(R"("points_um":[[1.0,2.0]])"));
}

TEST(ParseObjectJsonTest, RejectsUnknownKey) {
  EXPECT_EQ(ParseError(R"({"kind": "polygon", "vertices_um": [], "color": "red"})"),
            "unknown key \"color\" in object JSON of kind polygon (expected name, kind, "
            "vertices_um)");
}

TEST(ParseObjectJsonTest, RejectsTheListOfTheOtherKind) {
  EXPECT_EQ(ParseError(R"({"kind": "polygon", "points_um": []})"),
            "object JSON of kind polygon needs \"vertices_um\"");
  EXPECT_THAT(ParseError(R"({"kind": "curve", "points_um": [], "vertices_um": []})"),
              HasSubstr("unknown key \"vertices_um\""));
}

TEST(ParseObjectJsonTest, RejectsMissingOrUnknownKind) {
  EXPECT_THAT(ParseError(R"({"vertices_um": []})"), HasSubstr("needs \"kind\""));
  EXPECT_EQ(ParseError(R"({"kind": "blob", "vertices_um": []})"),
            "kind must be \"polygon\" or \"curve\", got \"blob\"");
}

TEST(ParseObjectJsonTest, RejectsPointsOfWrongType) {
  EXPECT_EQ(ParseError(R"({"kind": "polygon", "vertices_um": [[0, 0], [1, "a"]]})"),
            R"(vertices_um[1] must be [x, y] (two numbers), got [1,"a"])");
  EXPECT_EQ(ParseError(R"({"kind": "curve", "points_um": [[0, 0, 1]]})"),
            "points_um[0] must be [x, y] (two numbers), got [0,0,1]");
  EXPECT_EQ(ParseError(R"({"kind": "curve", "points_um": 5})"),
            "points_um must be a list of [x, y], got 5");
}

TEST(ParseObjectJsonTest, RejectsNonStringName) {
  EXPECT_EQ(ParseError(R"({"name": 1, "kind": "curve", "points_um": []})"),
            "name must be a string, got 1");
}

TEST(ParseObjectJsonTest, RejectsInvalidJsonAndNonObjects) {
  EXPECT_THAT(ParseError("{\"kind\": "), HasSubstr("object JSON is not valid JSON"));
  EXPECT_EQ(ParseError("[1, 2]"), "object JSON must be an object, got [1,2]");
}

TEST(ReadObjectFileTest, ReadsJsonAndNamesItAfterTheStemWhenUnnamed) {
  const std::string path =
      WriteFile("plate.json", R"({"kind": "polygon", "vertices_um": [[0, 0], [1, 0], [0, 1]]})");
  const ObjectShape shape = ReadObjectFile(path);
  EXPECT_EQ(shape.name, "plate");
  EXPECT_EQ(AsPairs(shape.points_um), (Points{{0, 0}, {1, 0}, {0, 1}}));
}

TEST(ReadObjectFileTest, JsonErrorsNameThePath) {
  const std::string path = WriteFile("bad.json", R"({"kind": "polygon"})");
  EXPECT_EQ(ReadError(path),
            "object file '" + path + "': object JSON of kind polygon needs \"vertices_um\"");
}

TEST(ReadObjectFileTest, EmptyFileIsInvalidJson) {
  const std::string path = WriteFile("empty.json", "");
  EXPECT_THAT(ReadError(path),
              HasSubstr("object file '" + path + "': object JSON is not valid JSON"));
}

TEST(ReadObjectFileTest, RejectsMissingFile) {
  EXPECT_EQ(ReadError("/nonexistent/part.json"),
            "cannot read object file '/nonexistent/part.json': it does not exist");
}

TEST(ReadObjectFileTest, RejectsUnknownExtension) {
  const std::string path = WriteFile("part.stl", "solid");
  EXPECT_EQ(ReadError(path),
            "object file '" + path + "': unknown extension '.stl' (expected .json, .svg or .dxf)");
}

// Verifies that SVG's downward y axis is flipped, so the object is as drawn.
TEST(ReadObjectFileTest, ReadsSvgPolygonWithYNegated) {
  const std::string path =
      WriteFile("wedge.svg", R"(<svg xmlns="http://www.w3.org/2000/svg"><polygon fill="red"
      points="0,0 10,0 10,5"/></svg>)");
  const ObjectShape shape = ReadObjectFile(path);
  EXPECT_EQ(shape.name, "wedge");
  EXPECT_EQ(shape.kind, ContourKind::kPolygon);
  EXPECT_EQ(AsPairs(shape.points_um), (Points{{0, 0}, {10, 0}, {10, -5}}));
}

TEST(ReadObjectFileTest, ExtensionIsCaseInsensitive) {
  const std::string path = WriteFile("wedge.SVG", R"(<svg><polygon points="0 0 4 0 0 4"/></svg>)");
  EXPECT_EQ(ReadObjectFile(path).points_um.size(), 3u);
}

TEST(ReadObjectFileTest, ReadsSvgPathWithAbsoluteCommands) {
  const std::string path = WriteFile("p.svg", R"(<svg><path d="M0,0H10V-10L0-10Z"/></svg>)");
  EXPECT_EQ(AsPairs(ReadObjectFile(path).points_um), (Points{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
}

// Verifies relative commands and the implicit lineto after a moveto (SVG 1.1, 8.3.2).
TEST(ReadObjectFileTest, ReadsSvgPathWithRelativeCommands) {
  const std::string path =
      WriteFile("p.svg", R"(<svg><path d='m 1 -1 10 0 v -10 h -10.5 l +0.5 10 z'/></svg>)");
  EXPECT_EQ(AsPairs(ReadObjectFile(path).points_um),
            (Points{{1, 1}, {11, 1}, {11, 11}, {0.5, 11}, {1, 1}}));
}

TEST(ReadObjectFileTest, ReadsTheOneSvgShapeSkippingComments) {
  const std::string path = WriteFile("p.svg", R"(<svg><!-- <path d="M 5 5 L 6 6 L 5 6"/> -->
      <g><svg:path d="M 0 0 L 2 0 L 2 -2"/></g></svg>)");
  EXPECT_EQ(AsPairs(ReadObjectFile(path).points_um), (Points{{0, 0}, {2, 0}, {2, 2}}));
}

TEST(ReadObjectFileTest, RejectsUnknownSvgPathCommand) {
  const std::string path = WriteFile("c.svg", R"(<svg><path d="M 0 0 X 1 1 2 2 3 0 Z"/></svg>)");
  EXPECT_EQ(ReadError(path), "object file '" + path +
                                 "': <path> on line 1: svg path command 'X' at offset 6 is not an "
                                 "SVG path command");
}

TEST(ReadObjectFileTest, RejectsTwoSvgSubpathsNamingBoth) {
  const std::string path =
      WriteFile("two.svg", R"(<svg><path d="M 0 0 L 1 0 L 1 1 Z M 5 5 L 6 5 L 6 6"/></svg>)");
  EXPECT_THAT(ReadError(path), HasSubstr("svg has 2 closed outlines, an object is one: <path> on "
                                         "line 1 subpath 1 (1 x 1 um); <path> on line 1 subpath 2"));
}

TEST(ReadObjectFileTest, AppliesSvgTransform) {
  const std::string path = WriteFile(
      "t.svg", R"svg(<svg><polygon transform="scale(2)" points="0 0 1 0 0 1"/></svg>)svg");
  EXPECT_EQ(AsPairs(ReadObjectFile(path).points_um), (Points{{0, 0}, {2, 0}, {0, -2}}));
}

TEST(ReadObjectFileTest, RejectsSvgWithoutShape) {
  const std::string path = WriteFile("empty.svg", R"(<svg><line x2="5" y2="5"/></svg>)");
  EXPECT_EQ(ReadError(path),
            "object file '" + path + "': svg has no closed outline that encloses an area");
}

TEST(ReadObjectFileTest, RejectsOddSvgPolygonPointCount) {
  const std::string path = WriteFile("odd.svg", R"(<svg><polygon points="0 0 1 0 1"/></svg>)");
  EXPECT_THAT(ReadError(path),
              HasSubstr("svg <polygon> points must hold x, y pairs, got 5 numbers"));
}

std::string Dxf(const std::vector<std::string>& pairs) {
  std::string text;
  for (const std::string& line : pairs) text += line + "\r\n";
  return text;
}

// Verifies that the LINE and the degenerate LWPOLYLINE, enclosing nothing, are not outlines.
TEST(ReadObjectFileTest, ReadsTheOneClosedDxfLwpolyline) {
  const std::string path = WriteFile(
      "plate.dxf",
      Dxf({"  0", "SECTION", "  2",        "ENTITIES", "  0", "LINE",   " 10",        "50",  " 20",
           "50",  "  0",     "LWPOLYLINE", "  8",      "0",   " 90",    "3",          " 70", "1",
           " 10", "0.0",     " 20",        "0.0",      " 10", "20.5",   " 20",        "0",   " 42",
           "0",   " 10",     "0",          " 20",      "-7",  "  0",    "LWPOLYLINE", " 90", "1",
           " 10", "9",       " 20",        "9",        "  0", "ENDSEC", "  0",        "EOF"}));
  const ObjectShape shape = ReadObjectFile(path);
  EXPECT_EQ(shape.name, "plate");
  EXPECT_EQ(shape.kind, ContourKind::kPolygon);
  EXPECT_EQ(AsPairs(shape.points_um), (Points{{0, 0}, {20.5, 0}, {0, -7}}));
}

TEST(ReadObjectFileTest, ReadsDxfBulgeAsACurve) {
  const std::string path =
      WriteFile("arc.dxf", Dxf({"0", "LWPOLYLINE", "70", "1", "10", "0", "20", "0", "42", "0.5",
                                "10", "1", "20", "0", "10", "1", "20", "1", "0", "EOF"}));
  EXPECT_EQ(ReadObjectFile(path).kind, ContourKind::kCurve);
}

TEST(ReadObjectFileTest, RejectsDxfVertexCountMismatch) {
  const std::string path =
      WriteFile("n.dxf", Dxf({"0", "LWPOLYLINE", "90", "4", "10", "0", "20", "0", "10", "1", "20",
                              "0", "10", "1", "20", "1", "0", "EOF"}));
  EXPECT_THAT(ReadError(path),
              HasSubstr("dxf LWPOLYLINE declares 4 vertices (group 90 on line 4) but lists 3"));
}

// Verifies the fuzzer's finding: a count of nan is named as such, not as a huge integer.
TEST(ReadObjectFileTest, RejectsDxfVertexCountNanNamingIt) {
  const std::string path =
      WriteFile("n.dxf", Dxf({"0", "LWPOLYLINE", "90", "nan", "10", "0", "20", "0", "0", "EOF"}));
  EXPECT_THAT(ReadError(path),
              HasSubstr("dxf group 90 value \"nan\" on line 4 is not a finite number"));
}

TEST(ReadObjectFileTest, RejectsDxfWithoutClosedOutline) {
  const std::string path = WriteFile("line.dxf", Dxf({"0", "LINE", "10", "0", "0", "EOF"}));
  EXPECT_THAT(ReadError(path), HasSubstr("dxf has no closed outline that encloses an area; open: "
                                         "LINE on line 2 (layer 0) from (0, 0) to "
                                         "(0, 0) um"));
}

// Verifies "FILE.svg#ID" and "FILE.dxf#LAYER": the part after '#' picks the outline,
// the file is read without it, and messages name the whole spec.
TEST(ReadObjectFileTest, HashPicksAnOutlineOfADrawing) {
  const std::string svg = WriteFile("two.svg", R"(<svg><polygon id="a" points="0 0 1 0 0 1"/>
      <polygon id="b" points="0 0 3 0 0 3"/></svg>)");
  EXPECT_EQ(ReadObjectFile(svg + "#b").points_um.size(), 3u);
  EXPECT_EQ(ReadObjectFile(svg + "#b").points_um[1].x, 3);
  EXPECT_EQ(ReadObjectFile(svg + "#b").name, "two");
  EXPECT_THAT(ReadError(svg + "#c"),
              HasSubstr("object file '" + svg + "#c': svg has no drawn element with id \"c\""));
  const std::string dxf = WriteFile("two.dxf", Dxf({"0", "CIRCLE", "8", "A", "40", "1", "0",
                                                    "CIRCLE", "8", "B", "40", "2", "0", "EOF"}));
  EXPECT_NEAR(ReadObjectFile(dxf + "#B").points_um[0].x, 2, 1e-9);
  // A '#' that does not follow the extension is part of the file name.
  const std::string hashed = WriteFile("part#1.svg", R"(<svg><circle r="2"/></svg>)");
  EXPECT_EQ(ReadObjectFile(hashed).name, "part#1");
}

TEST(ResolveObjectTest, ResolvesBuiltinNames) {
  const ObjectShape disk = ResolveObject("builtin:disk");
  EXPECT_EQ(disk.name, "disk");
  EXPECT_EQ(disk.points_um.size(), 720u);
  EXPECT_THAT([] { ResolveObject("builtin:cube"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown built-in object \"cube\"")));
}

TEST(ResolveObjectTest, ReadsAnythingElseAsAPath) {
  const std::string path =
      WriteFile("builtin_disk.svg", R"(<svg><polygon points="0 0 1 0 0 1"/></svg>)");
  EXPECT_EQ(ResolveObject(path).name, "builtin_disk");
}

}  // namespace
}  // namespace microdex

namespace microdex {
namespace {

// Verifies the finding "deeply nested JSON in --object crashes (stack overflow while
// the message is built)": a million levels inside the point list are refused.
TEST(ReadObjectFileTest, RefusesDeeplyNestedJsonNamingTheFile) {
  const std::string deep = std::string(1'000'000, '[') + std::string(1'000'000, ']');
  const std::string path = WriteFile("deep.json", R"({"kind": "polygon", "points": )" + deep + "}");
  EXPECT_EQ(ReadError(path), "object file '" + path + "': object JSON nests deeper than 64 levels");
}

TEST(ReadObjectFileTest, RefusesAnEndlessFile) {
  EXPECT_EQ(ReadError("/dev/zero"), "'/dev/zero' is larger than the 64 MiB limit of an input file");
}

}  // namespace
}  // namespace microdex
