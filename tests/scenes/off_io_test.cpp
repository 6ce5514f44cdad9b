#include "mapsim/scenes/off_io.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "mapsim/common/error.hpp"
#include "mapsim/scenes/cad_library.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

fs::path write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string read_error(const fs::path& path) {
  try {
    read_off(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(OffIo, WrittenModelReadsBackBitExact) {
  TempDir dir;
  const CadModel model = make_cad_model(modelnet40_class_id("guitar"), 3, 1);
  write_off(dir / "guitar.off", model.positions, model.triangles);
  const OffMesh mesh = read_off(dir / "guitar.off");
  EXPECT_EQ(mesh.positions, model.positions);
  EXPECT_EQ(mesh.triangles, model.triangles);
  EXPECT_FALSE(fs::exists(dir / "guitar.off.tmp"));
}

TEST(OffIo, FormatHasTheStandardHeaderAndTriangleLines) {
  const std::vector<Vec3f> positions = {{0, 0, 0}, {1, 0, 0}, {0, 0.5f, 0}};
  const std::vector<Vec3u> triangles = {{0, 1, 2}};
  EXPECT_EQ(format_off(positions, triangles), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 0.5 0\n3 0 1 2\n");
}

// Many ModelNet40 files glue the counts to the keyword, like airplane_0001's "OFF490 518 0".
TEST(OffIo, ModelNetHeaderWithCountsOnTheOffLineReads) {
  TempDir dir;
  std::string text = "OFF490 518 0\n";
  for (int i = 0; i < 490; ++i) text += std::to_string(i) + " " + std::to_string(i % 7) + ".5 -1e-3\n";
  for (int f = 0; f < 518; ++f)
    text += "3 " + std::to_string(f % 488) + " " + std::to_string(f % 488 + 1) + " 489\n";
  const OffMesh mesh = read_off(write(dir / "airplane_0001.off", text));
  ASSERT_EQ(mesh.positions.size(), 490u);
  ASSERT_EQ(mesh.triangles.size(), 518u);
  EXPECT_EQ(mesh.positions[3], Vec3f(3, 3.5f, -1e-3f));
  EXPECT_EQ(mesh.triangles[517], Vec3u(517 % 488, 517 % 488 + 1, 489));
}

TEST(OffIo, CommentsBlankLinesPolygonsAndFaceColoursAreAccepted) {
  TempDir dir;
  const std::string text =
      "# made by hand\nOFF\n\n# counts\n5 2 0\n"
      "0 0 0\n1 0 0  # a trailing comment\n1 1 0\n0 1 0\r\n0.5 1.5 0\n\n"
      "4 0 1 2 3 255 0 0\n"  // a quad with a colour
      "3 3 2 4\n";
  const OffMesh mesh = read_off(write(dir / "quad.off", text));
  ASSERT_EQ(mesh.positions.size(), 5u);
  const std::vector<Vec3u> expected = {{0, 1, 2}, {0, 2, 3}, {3, 2, 4}};
  EXPECT_EQ(mesh.triangles, expected);
}

TEST(OffIo, PolygonsAreFanTriangulated) {
  TempDir dir;
  const OffMesh mesh =
      read_off(write(dir / "penta.off", "OFF\n5 1 0\n0 0 0\n1 0 0\n1 1 0\n0.5 2 0\n0 1 0\n5 0 1 2 3 4\n"));
  const std::vector<Vec3u> expected = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  EXPECT_EQ(mesh.triangles, expected);
}

struct BadOff {
  const char* name;
  const char* text;  // nullptr: no file at all
  const char* message;
};

class OffIoBadInput : public testing::TestWithParam<BadOff> {};

TEST_P(OffIoBadInput, ThrowsNamingTheFileAndTheProblem) {
  TempDir dir;
  const BadOff& bad = GetParam();
  const fs::path path = dir / (std::string(bad.name) + ".off");
  if (bad.text) write(path, bad.text);
  const std::string error = read_error(path);
  EXPECT_NE(error.find(path.string()), std::string::npos) << error;
  EXPECT_NE(error.find(bad.message), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, OffIoBadInput,
    testing::Values(
        BadOff{"missing", nullptr, "no such file"}, BadOff{"empty", "", "empty file"},
        BadOff{"only_comments", "# nothing\n\n", "empty file"},
        BadOff{"not_off", "PLY\n3 1 0\n", ":1: expected an OFF header"},
        BadOff{"no_counts", "OFF\n", "truncated after the header"},
        BadOff{"bad_counts", "OFF\nthree 1 0\n", ":2: bad vertex count 'three'"},
        BadOff{"negative_counts", "OFF -3 1 0\n", "out of range"},
        BadOff{"one_count", "OFF\n3\n", "bad counts"},
        BadOff{"truncated_vertices", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "truncated: 2 of 3 vertices"},
        BadOff{"truncated_faces", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "truncated: 1 of 2 faces"},
        BadOff{"short_vertex", "OFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n", ":3: vertex 0: expected 3"},
        BadOff{"index_out_of_range", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
               ":6: face 0: vertex index 3 out of range"},
        BadOff{"negative_index", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
               "vertex index -1 out of range"},
        BadOff{"short_face", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "lists 3 vertices but gives 2"},
        BadOff{"two_gon", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "at least 3 vertices"},
        BadOff{"nan", "OFF\n3 1 0\n0 nan 0\n1 0 0\n0 1 0\n3 0 1 2\n", ":3: coordinate 'nan' is not finite"},
        BadOff{"inf", "OFF\n3 1 0\n0 0 0\n-inf 0 0\n0 1 0\n3 0 1 2\n", "coordinate '-inf' is not finite"},
        BadOff{"garbage_number", "OFF\n3 1 0\n0 0 0\n1 0x 0\n0 1 0\n3 0 1 2\n", "bad coordinate '0x'"}),
    [](const testing::TestParamInfo<BadOff>& param) { return std::string(param.param.name); });

TEST(OffIo, FolderIsNotAFile) {
  TempDir dir;
  fs::create_directories(dir / "x.off");
  EXPECT_NE(read_error(dir / "x.off").find("not a regular file"), std::string::npos);
}

std::string scan_error(const fs::path& root) {
  try {
    scan_modelnet_folder(root);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ModelNetFolder, ListsEveryOffFileByClassSplitAndName) {
  TempDir dir;
  const fs::path root = dir / "ModelNet40";
  for (const char* file :
       {"chair/train/chair_0002.off", "chair/train/chair_0001.off", "chair/test/chair_0890.off",
        "airplane/test/airplane_0627.off", "airplane/train/airplane_0001.OFF"})
    write(root / file, "OFF\n0 0 0\n");
  write(root / "README.txt", "not a class\n");
  write(root / "chair/train/.DS_Store", "");
  write(root / "chair/train/notes.txt", "");
  const auto entries = scan_modelnet_folder(root);
  std::vector<std::string> listed;
  for (const auto& e : entries)
    listed.push_back(e.class_name + " " + e.split + " " + e.path.filename().string());
  const std::vector<std::string> expected = {"airplane train airplane_0001.OFF",
                                             "airplane test airplane_0627.off", "chair train chair_0001.off",
                                             "chair train chair_0002.off", "chair test chair_0890.off"};
  EXPECT_EQ(listed, expected);
  EXPECT_EQ(entries[0].path, root / "airplane/train/airplane_0001.OFF");
}

TEST(ModelNetFolder, WrongLayoutsFailNamingTheFolder) {
  TempDir dir;
  EXPECT_NE(scan_error(dir / "nowhere").find("not a folder"), std::string::npos);
  write(dir / "flat/a.off", "OFF\n0 0 0\n");
  EXPECT_NE(scan_error(dir / "flat").find("no class folders"), std::string::npos);
  write(dir / "nosplit/chair/chair_0001.off", "OFF\n0 0 0\n");
  const std::string error = scan_error(dir / "nosplit");
  EXPECT_NE(error.find((dir / "nosplit/chair").string()), std::string::npos) << error;
  EXPECT_NE(error.find("neither train/ nor test/"), std::string::npos) << error;
  fs::create_directories(dir / "empty/chair/train");
  EXPECT_NE(scan_error(dir / "empty").find("no .off files"), std::string::npos);
}

}  // namespace
}  // namespace mapsim
