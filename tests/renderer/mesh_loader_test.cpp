// Mesh loading through assimp: every listed format from cubes written here and from Debian's assimp test
// models, label rules, unit scale and up axis, node transforms, materials and textures, and bad inputs.
#include "mapsim/renderer/mesh_loader.hpp"

#include <assimp/material.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <array>
#include <assimp/Exporter.hpp>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "mapsim/common/error.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

const fs::path kTestModels = "/usr/share/assimp/models";

// The unit cube [0, 1]^3: corner i is (i & 1, i >> 1 & 1, i >> 2 & 1); triangles counter-clockwise seen
// from outside, so that its signed volume is +1.
// clang-format off
constexpr std::array<std::array<unsigned, 3>, 12> kCubeTriangles = {{
    {0, 2, 3}, {0, 3, 1},  // z = 0
    {4, 5, 7}, {4, 7, 6},  // z = 1
    {0, 1, 5}, {0, 5, 4},  // y = 0
    {2, 6, 7}, {2, 7, 3},  // y = 1
    {0, 4, 6}, {0, 6, 2},  // x = 0
    {1, 3, 7}, {1, 7, 5},  // x = 1
}};
// clang-format on

Vec3f cube_corner(unsigned i) { return Vec3f(float(i & 1), float(i >> 1 & 1), float(i >> 2 & 1)); }

void write_file(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
  ASSERT_TRUE(out.good()) << path;
}

std::string corner_text(unsigned i, float size) {
  const Vec3f p = cube_corner(i) * size;
  return fmt::format("{} {} {}", p.x(), p.y(), p.z());
}

// Text writers of the cube, one per hand-writable format (OBJ also at other sizes).
void write_cube_obj(const fs::path& path, float size = 1.0f) {
  std::string text = "o cube\n";
  for (unsigned i = 0; i < 8; ++i) text += "v " + corner_text(i, size) + "\n";
  for (const auto& t : kCubeTriangles) text += fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
  write_file(path, text);
}

void write_cube_ply(const fs::path& path) {
  std::string text =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
  for (unsigned i = 0; i < 8; ++i) text += corner_text(i, 1.0f) + "\n";
  for (const auto& t : kCubeTriangles) text += fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
  write_file(path, text);
}

void write_cube_stl(const fs::path& path) {
  std::string text = "solid cube\n";
  for (const auto& t : kCubeTriangles) {
    text += " facet normal 0 0 0\n  outer loop\n";
    for (unsigned k : t) text += "   vertex " + corner_text(k, 1.0f) + "\n";
    text += "  endloop\n endfacet\n";
  }
  write_file(path, text + "endsolid cube\n");
}

// Binary STL: an 80-byte header, a little-endian facet count, then 50 bytes per facet (normal, three
// corners, attribute).
std::string cube_stl_binary() {
  std::string stl(80, ' ');
  const auto append = [&stl](const auto& value) {
    stl.append(reinterpret_cast<const char*>(&value), sizeof(value));
  };
  append(static_cast<uint32_t>(kCubeTriangles.size()));
  for (const auto& t : kCubeTriangles) {
    append(std::array<float, 3>{0, 0, 0});
    for (unsigned k : t)
      append(std::array<float, 3>{cube_corner(k).x(), cube_corner(k).y(), cube_corner(k).z()});
    append(uint16_t{0});
  }
  return stl;
}

void write_cube_off(const fs::path& path) {
  std::string text = "OFF\n8 12 0\n";
  for (unsigned i = 0; i < 8; ++i) text += corner_text(i, 1.0f) + "\n";
  for (const auto& t : kCubeTriangles) text += fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
  write_file(path, text);
}

void write_cube_ac3d(const fs::path& path) {
  std::string text =
      "AC3Db\nMATERIAL \"grey\" rgb 0.5 0.5 0.5  amb 0.2 0.2 0.2  emis 0 0 0  spec 0 0 0  shi 10  trans 0\n"
      "OBJECT world\nkids 1\nOBJECT poly\nname \"cube\"\nnumvert 8\n";
  for (unsigned i = 0; i < 8; ++i) text += corner_text(i, 1.0f) + "\n";
  text += "numsurf 12\n";
  for (const auto& t : kCubeTriangles)
    text += fmt::format("SURF 0x10\nmat 0\nrefs 3\n{} 0 0\n{} 0 0\n{} 0 0\n", t[0], t[1], t[2]);
  write_file(path, text + "kids 0\n");
}

aiMatrix4x4 translation(float x, float y, float z) {
  aiMatrix4x4 m;
  aiMatrix4x4::Translation(aiVector3D(x, y, z), m);
  return m;
}

// An assimp scene whose one mesh is the unit cube ("cube"), placed by one child node of the root per
// entry of `placements` (named node0, node1, ...).
std::unique_ptr<aiScene> cube_ai_scene(const std::vector<aiMatrix4x4>& placements = {aiMatrix4x4()},
                                       const aiMatrix4x4& root_transform = aiMatrix4x4()) {
  auto scene = std::make_unique<aiScene>();
  auto* material = new aiMaterial;
  const aiString material_name("grey");
  material->AddProperty(&material_name, AI_MATKEY_NAME);
  const aiColor4D base_colour(0.5f, 0.5f, 0.5f, 1.0f);
  material->AddProperty(&base_colour, 1, AI_MATKEY_BASE_COLOR);
  scene->mMaterials = new aiMaterial* [1] { material };
  scene->mNumMaterials = 1;

  auto* mesh = new aiMesh;
  mesh->mName = "cube";
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = 8;
  mesh->mVertices = new aiVector3D[8];
  for (unsigned i = 0; i < 8; ++i) {
    const Vec3f p = cube_corner(i);
    mesh->mVertices[i] = aiVector3D(p.x(), p.y(), p.z());
  }
  mesh->mNumFaces = 12;
  mesh->mFaces = new aiFace[12];
  for (unsigned f = 0; f < 12; ++f) {
    mesh->mFaces[f].mNumIndices = 3;
    mesh->mFaces[f].mIndices =
        new unsigned[3]{kCubeTriangles[f][0], kCubeTriangles[f][1], kCubeTriangles[f][2]};
  }
  scene->mMeshes = new aiMesh* [1] { mesh };
  scene->mNumMeshes = 1;

  scene->mRootNode = new aiNode("root");
  scene->mRootNode->mTransformation = root_transform;
  scene->mRootNode->mNumChildren = static_cast<unsigned>(placements.size());
  scene->mRootNode->mChildren = new aiNode*[placements.size()];
  for (size_t i = 0; i < placements.size(); ++i) {
    auto* node = new aiNode(fmt::format("node{}", i));
    node->mTransformation = placements[i];
    node->mParent = scene->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{0};
    scene->mRootNode->mChildren[i] = node;
  }
  return scene;
}

void export_scene(const aiScene& scene, const char* format_id, const fs::path& path) {
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(&scene, format_id, path.string()), AI_SUCCESS) << exporter.GetErrorString();
}

Scene load(const fs::path& path, const MeshLoadOptions& options = {}) {
  Scene scene;
  load_mesh_file(path, options, scene);
  return scene;
}

struct Measures {
  size_t triangles = 0;
  size_t vertices = 0;
  Vec3f min = Vec3f::Constant(INFINITY);
  Vec3f max = Vec3f::Constant(-INFINITY);
  double signed_volume = 0.0;  // positive for closed meshes wound counter-clockwise seen from outside
};

Measures measure(const Scene& scene) {
  Measures m;
  for (const TriangleMesh& mesh : scene.meshes) {
    m.triangles += mesh.triangles.size();
    m.vertices += mesh.positions.size();
    for (const Vec3f& p : mesh.positions) {
      m.min = m.min.cwiseMin(p);
      m.max = m.max.cwiseMax(p);
    }
    for (const Vec3u& t : mesh.triangles) {
      const Vec3d a = mesh.positions[t[0]].cast<double>(), b = mesh.positions[t[1]].cast<double>(),
                  c = mesh.positions[t[2]].cast<double>();
      m.signed_volume += a.dot(b.cross(c)) / 6.0;
    }
  }
  return m;
}

void expect_box(const Measures& m, const Vec3f& min, const Vec3f& max) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(m.min[k], min[k], 1e-5f) << "axis " << k;
    EXPECT_NEAR(m.max[k], max[k], 1e-5f) << "axis " << k;
  }
}

bool has_position(const TriangleMesh& mesh, const Vec3f& p) {
  for (const Vec3f& q : mesh.positions)
    if ((q - p).norm() < 1e-6f) return true;
  return false;
}

// Loads `path`, expecting a mapsim::Error whose message names the file and contains `detail`.
void expect_load_error(const fs::path& path, const std::string& detail = "") {
  Scene scene;
  try {
    load_mesh_file(path, {}, scene);
    ADD_FAILURE() << "no error for " << path;
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find(path.filename().string()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(detail), std::string::npos) << error.what();
  }
  EXPECT_TRUE(scene.meshes.empty());
}

// ---- Every format, from a cube written here ----

struct WrittenFormat {
  std::string name;
  std::string extension;
  std::function<void(const fs::path&)> write;
  UpAxis up = UpAxis::kZ;  // what gives back the coordinates written
};

class MeshLoaderWrittenFormat : public testing::TestWithParam<WrittenFormat> {};

TEST_P(MeshLoaderWrittenFormat, LoadsTheUnitCubeAsWritten) {
  TempDir dir;
  const fs::path file = dir / ("cube." + GetParam().extension);
  GetParam().write(file);
  MeshLoadOptions options;
  options.up = GetParam().up;
  const Scene scene = load(file, options);
  EXPECT_NO_THROW(scene.validate());
  const Measures m = measure(scene);
  EXPECT_EQ(m.triangles, 12u);
  EXPECT_EQ(m.vertices, 8u);
  expect_box(m, Vec3f::Zero(), Vec3f::Ones());
  EXPECT_NEAR(m.signed_volume, 1.0, 1e-5) << "winding or orientation changed";
}

INSTANTIATE_TEST_SUITE_P(
    MeshLoader, MeshLoaderWrittenFormat,
    testing::Values(
        WrittenFormat{"obj", "obj", [](const fs::path& p) { write_cube_obj(p); }},
        WrittenFormat{"ply", "ply", write_cube_ply}, WrittenFormat{"stl", "stl", write_cube_stl},
        WrittenFormat{"stl_binary", "stl", [](const fs::path& p) { write_file(p, cube_stl_binary()); }},
        WrittenFormat{"off", "off", write_cube_off}, WrittenFormat{"ac3d", "ac", write_cube_ac3d},
        WrittenFormat{"gltf", "gltf", [](const fs::path& p) { export_scene(*cube_ai_scene(), "gltf2", p); }},
        WrittenFormat{"glb", "glb", [](const fs::path& p) { export_scene(*cube_ai_scene(), "glb2", p); }},
        // ASCII: assimp 5.2 cannot read back the binary FBX it writes ("block offset is out of range").
        WrittenFormat{"fbx", "fbx", [](const fs::path& p) { export_scene(*cube_ai_scene(), "fbxa", p); }},
        // assimp's 3DS exporter writes the coordinates as given, its importer turns them to y-up.
        WrittenFormat{"3ds", "3ds", [](const fs::path& p) { export_scene(*cube_ai_scene(), "3ds", p); },
                      UpAxis::kY}),
    [](const testing::TestParamInfo<WrittenFormat>& p) { return p.param.name; });

// ---- Every format, from Debian's assimp-testmodels ----

struct TestModel {
  std::string name;
  std::string path;  // under kTestModels
};

class MeshLoaderTestModel : public testing::TestWithParam<TestModel> {};

TEST_P(MeshLoaderTestModel, LoadsWithTriangles) {
  if (!fs::is_directory(kTestModels))
    GTEST_SKIP() << kTestModels << " is absent (apt-get install assimp-testmodels)";
  const Scene scene = load(kTestModels / GetParam().path);
  EXPECT_GT(scene.triangle_count(), 0u);
  EXPECT_NO_THROW(scene.validate());
}

INSTANTIATE_TEST_SUITE_P(MeshLoader, MeshLoaderTestModel,
                         testing::Values(TestModel{"obj", "OBJ/box.obj"}, TestModel{"ply", "PLY/cube.ply"},
                                         TestModel{"stl", "STL/Spider_binary.stl"},
                                         TestModel{"off", "OFF/Cube.off"},
                                         TestModel{"gltf", "glTF2/BoxTextured-glTF/BoxTextured.gltf"},
                                         TestModel{"glb", "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"},
                                         TestModel{"fbx", "FBX/box.fbx"},
                                         TestModel{"3ds", "3DS/cube_with_diffuse_texture.3DS"},
                                         TestModel{"ac3d", "AC/SphereWithLight.ac"}),
                         [](const testing::TestParamInfo<TestModel>& p) { return p.param.name; });

TEST(MeshLoader, TexturedGltfTestModelGetsItsTextureAndUvs) {
  if (!fs::is_directory(kTestModels))
    GTEST_SKIP() << kTestModels << " is absent (apt-get install assimp-testmodels)";
  const Scene scene = load(kTestModels / "glTF2/BoxTextured-glTF/BoxTextured.gltf");
  ASSERT_FALSE(scene.meshes.empty());
  const TriangleMesh& mesh = scene.meshes[0];
  ASSERT_NE(scene.materials[mesh.material].texture, nullptr);
  EXPECT_GT(scene.materials[mesh.material].texture->width(), 0);
  EXPECT_EQ(mesh.uvs.size(), mesh.positions.size());
}

TEST(MeshLoader, EmbeddedGlbTextureIsDecoded) {
  if (!fs::is_directory(kTestModels))
    GTEST_SKIP() << kTestModels << " is absent (apt-get install assimp-testmodels)";
  const Scene scene = load(kTestModels / "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb");
  ASSERT_FALSE(scene.meshes.empty());
  const auto& texture = scene.materials[scene.meshes[0].material].texture;
  ASSERT_NE(texture, nullptr);
  EXPECT_GT(texture->width(), 0);
  EXPECT_EQ(scene.meshes[0].uvs.size(), scene.meshes[0].positions.size());
}

TEST(MeshLoader, MirroredFbxTestModelKeepsOutwardWinding) {
  if (!fs::is_directory(kTestModels))
    GTEST_SKIP() << kTestModels << " is absent (apt-get install assimp-testmodels)";
  const Scene scene = load(kTestModels / "FBX/cubes_with_mirroring_and_pivot.fbx");
  ASSERT_GT(scene.meshes.size(), 1u);
  for (const TriangleMesh& mesh : scene.meshes) {
    Scene one;
    one.meshes.push_back(mesh);
    EXPECT_GT(measure(one).signed_volume, 0.0) << mesh.name;
  }
}

// ---- Objects, names and label rules ----

const char* const kCarAndTreeObj =
    "o car_body\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    "o tree_crown\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n";

const TriangleMesh* find_mesh(const Scene& scene, const std::string& part) {
  for (const TriangleMesh& mesh : scene.meshes)
    if (mesh.name.find(part) != std::string::npos) return &mesh;
  return nullptr;
}

TEST(MeshLoader, RulesMatchingObjectNamesGiveEachObjectItsClass) {
  TempDir dir;
  write_file(dir / "two.obj", kCarAndTreeObj);
  MeshLoadOptions options;
  options.label_rules = {LabelRule::make("car", 7), LabelRule::make("tree", 10)};
  const Scene scene = load(dir / "two.obj", options);
  ASSERT_EQ(scene.meshes.size(), 2u);
  const TriangleMesh* car = find_mesh(scene, "car_body");
  const TriangleMesh* tree = find_mesh(scene, "tree_crown");
  ASSERT_NE(car, nullptr);
  ASSERT_NE(tree, nullptr);
  EXPECT_EQ(car->triangle_classes, std::vector<uint8_t>{7});
  EXPECT_EQ(tree->triangle_classes, std::vector<uint8_t>{10});
  EXPECT_NE(car->instance_id, tree->instance_id);
  EXPECT_NO_THROW(scene.validate());
}

TEST(MeshLoader, FirstMatchingRuleWins) {
  TempDir dir;
  write_file(dir / "two.obj", kCarAndTreeObj);
  MeshLoadOptions options;
  options.label_rules = {LabelRule::make("crown$", 5), LabelRule::make("tree", 10)};
  const Scene scene = load(dir / "two.obj", options);
  ASSERT_NE(find_mesh(scene, "tree_crown"), nullptr);
  EXPECT_EQ(find_mesh(scene, "tree_crown")->triangle_classes, std::vector<uint8_t>{5});
}

TEST(MeshLoader, UnmatchedObjectGetsTheDefaultClass) {
  TempDir dir;
  write_file(dir / "two.obj", kCarAndTreeObj);
  MeshLoadOptions options;
  options.label_rules = {LabelRule::make("car", 7)};
  options.default_class = 6;
  const Scene scene = load(dir / "two.obj", options);
  ASSERT_NE(find_mesh(scene, "tree_crown"), nullptr);
  EXPECT_EQ(find_mesh(scene, "tree_crown")->triangle_classes, std::vector<uint8_t>{6});
}

TEST(MeshLoader, RuleMatchingTheMaterialNameGivesTheClass) {
  TempDir dir;
  write_file(dir / "m.mtl", "newmtl foliage_green\nKd 0.2 0.6 0.1\n");
  write_file(dir / "thing.obj",
             "mtllib m.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl foliage_green\nf 1 2 3\n");
  MeshLoadOptions options;
  options.label_rules = {LabelRule::make("car", 7), LabelRule::make("^foliage", 10)};
  const Scene scene = load(dir / "thing.obj", options);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].triangle_classes, std::vector<uint8_t>{10});
}

TEST(MeshLoader, InstanceIdsContinueFromTheScene) {
  TempDir dir;
  write_file(dir / "two.obj", kCarAndTreeObj);
  Scene scene;
  TriangleMesh existing;
  existing.instance_id = 4;
  scene.meshes.push_back(existing);
  load_mesh_file(dir / "two.obj", {}, scene);
  ASSERT_EQ(scene.meshes.size(), 3u);
  EXPECT_EQ(scene.meshes[1].instance_id, 5);
  EXPECT_EQ(scene.meshes[2].instance_id, 6);
}

TEST(MeshLoader, BadRegexThrowsNamingThePattern) {
  try {
    LabelRule::make("car(", 7);
    ADD_FAILURE() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("car("), std::string::npos) << error.what();
  }
}

// ---- Units, axes and transforms ----

TEST(MeshLoader, UnitScaleAndYUpPutFileYOnWorldZ) {
  TempDir dir;
  write_file(dir / "tri.obj", "v 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
  MeshLoadOptions options;
  options.unit_scale = 0.01;
  options.up = UpAxis::kY;
  const Scene scene = load(dir / "tri.obj", options);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_TRUE(has_position(scene.meshes[0], Vec3f(0.01f, 0, 0)));
  EXPECT_TRUE(has_position(scene.meshes[0], Vec3f(0, 0, 0.01f)));   // file +y is up
  EXPECT_TRUE(has_position(scene.meshes[0], Vec3f(0, -0.01f, 0)));  // file +z is south
}

TEST(MeshLoader, CentimetreCubeScalesToTheUnitCube) {
  TempDir dir;
  write_cube_obj(dir / "cube.obj", 100.0f);
  MeshLoadOptions options;
  options.unit_scale = 0.01;
  const Measures m = measure(load(dir / "cube.obj", options));
  expect_box(m, Vec3f::Zero(), Vec3f::Ones());
  EXPECT_NEAR(m.signed_volume, 1.0, 1e-5);
}

TEST(MeshLoader, WorldFromFileIsAppliedAfterScaleAndUpAxis) {
  TempDir dir;
  write_file(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  MeshLoadOptions options;
  options.unit_scale = 2.0;
  options.up = UpAxis::kY;
  options.world_from_file = Pose(Eigen::Translation3d(10, 20, 30));
  const Scene scene = load(dir / "tri.obj", options);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_TRUE(has_position(scene.meshes[0], Vec3f(10, 20, 30)));
  EXPECT_TRUE(has_position(scene.meshes[0], Vec3f(12, 20, 30)));
  EXPECT_TRUE(has_position(scene.meshes[0], Vec3f(10, 20, 32)));
}

TEST(MeshLoader, NodeTransformsAccumulateDownTheHierarchy) {
  TempDir dir;
  export_scene(*cube_ai_scene({translation(0, 2, 0)}, translation(1, 0, 0)), "glb2", dir / "moved.glb");
  const Scene scene = load(dir / "moved.glb");
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].name, "node0/cube");
  expect_box(measure(scene), Vec3f(1, 2, 0), Vec3f(2, 3, 1));
}

TEST(MeshLoader, MeshUsedByTwoNodesBecomesTwoObjects) {
  TempDir dir;
  export_scene(*cube_ai_scene({aiMatrix4x4(), translation(0, 0, 5)}), "glb2", dir / "two.glb");
  const Scene scene = load(dir / "two.glb");
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_NE(scene.meshes[0].instance_id, scene.meshes[1].instance_id);
  EXPECT_EQ(scene.meshes[0].material, scene.meshes[1].material);
  expect_box(measure(scene), Vec3f(0, 0, 0), Vec3f(1, 1, 6));
}

TEST(MeshLoader, MirroringNodeTransformKeepsOutwardWinding) {
  TempDir dir;
  aiMatrix4x4 mirror;
  aiMatrix4x4::Scaling(aiVector3D(-1, 1, 1), mirror);
  export_scene(*cube_ai_scene({mirror}), "glb2", dir / "mirrored.glb");
  const Measures m = measure(load(dir / "mirrored.glb"));
  expect_box(m, Vec3f(-1, 0, 0), Vec3f(0, 1, 1));
  EXPECT_NEAR(m.signed_volume, 1.0, 1e-5);
}

// ---- Materials and textures ----

// A 2 x 1 binary PPM: red on the left, green on the right (OpenCV reads it; assimp only names it).
void write_red_green_ppm(const fs::path& path) {
  write_file(path, std::string("P6\n2 1\n255\n") + std::string("\xff\x00\x00\x00\xff\x00", 6));
}

TEST(MeshLoader, DiffuseColourIsConvertedFromSrgbToLinear) {
  TempDir dir;
  write_file(dir / "m.mtl", "newmtl half\nKd 0.5 0.5 0.5\n");
  write_file(dir / "t.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl half\nf 1 2 3\n");
  const Scene scene = load(dir / "t.obj");
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Material& material = scene.materials[scene.meshes[0].material];
  EXPECT_EQ(material.name, "half");
  EXPECT_NEAR(material.albedo.x(), 0.21404f, 1e-4f);
  EXPECT_EQ(material.texture, nullptr);
  EXPECT_TRUE(scene.meshes[0].uvs.empty());
}

TEST(MeshLoader, GltfBaseColourIsTakenAsLinear) {
  TempDir dir;
  export_scene(*cube_ai_scene(), "gltf2", dir / "cube.gltf");
  const Scene scene = load(dir / "cube.gltf");
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_NEAR(scene.materials[scene.meshes[0].material].albedo.x(), 0.5f, 1e-5f);
}

TEST(MeshLoader, DiffuseTextureIsReadInRgbOrderWithUvsAsGiven) {
  TempDir dir;
  write_red_green_ppm(dir / "rg.ppm");
  write_file(dir / "m.mtl", "newmtl tex\nKd 1 1 1\nmap_Kd rg.ppm\n");
  // Each vertex's UV is its (x, y), so that a flipped v would show.
  write_file(dir / "t.obj",
             "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl tex\nf 1/1 2/2 3/3\n");
  const Scene scene = load(dir / "t.obj");
  ASSERT_EQ(scene.meshes.size(), 1u);
  const TriangleMesh& mesh = scene.meshes[0];
  const auto& texture = scene.materials[mesh.material].texture;
  ASSERT_NE(texture, nullptr);
  ASSERT_EQ(texture->width(), 2);
  ASSERT_EQ(texture->height(), 1);
  EXPECT_EQ((*texture)(0, 0), (Rgb8{255, 0, 0}));
  EXPECT_EQ((*texture)(1, 0), (Rgb8{0, 255, 0}));
  ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    EXPECT_FLOAT_EQ(mesh.uvs[v].x(), mesh.positions[v].x()) << "vertex " << v;
    EXPECT_FLOAT_EQ(mesh.uvs[v].y(), mesh.positions[v].y()) << "vertex " << v;
  }
}

// OpenCV reads no TGA; Collada and OBJ models often name one (assimp-testmodels' duck.dae: duckCM.tga).
TEST(MeshLoader, TgaTextureIsRead) {
  TempDir dir;
  // Uncompressed true-colour, 2 x 1, top-left origin, BGR: red then green.
  std::string tga(18, '\0');
  tga[2] = 2;
  tga[12] = 2;
  tga[14] = 1;
  tga[16] = 24;
  tga[17] = 0x20;
  write_file(dir / "rg.tga", tga + std::string("\x00\x00\xff\x00\xff\x00", 6));
  write_file(dir / "m.mtl", "newmtl tex\nmap_Kd rg.tga\n");
  write_file(dir / "t.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nusemtl tex\nf 1/1 2/1 3/1\n");
  const Scene scene = load(dir / "t.obj");
  const auto& texture = scene.materials[scene.meshes.at(0).material].texture;
  ASSERT_NE(texture, nullptr);
  ASSERT_EQ(texture->width(), 2);
  EXPECT_EQ((*texture)(0, 0), (Rgb8{255, 0, 0}));
  EXPECT_EQ((*texture)(1, 0), (Rgb8{0, 255, 0}));
}

// A texture that cannot be used is named with what is wrong, and the mesh renders in its material colour.
TEST(MeshLoader, UnusableTexturesAreNamedWithTheirProblem) {
  TempDir dir;
  // tests/fuzz/corpus/image/small.jpg (8 x 8) with its frame header saying 40000 x 40000 (6.4 GB of RGB).
  std::ifstream small(mapsim::test::source_dir() / "tests/fuzz/corpus/image/small.jpg", std::ios::binary);
  std::string jpeg((std::istreambuf_iterator<char>(small)), std::istreambuf_iterator<char>());
  const size_t sof = jpeg.find("\xFF\xC0");
  ASSERT_NE(sof, std::string::npos);
  jpeg.replace(sof + 5, 4, "\x9C\x40\x9C\x40");
  write_file(dir / "huge.jpg", jpeg);
  write_file(dir / "notes.txt", "not an image");
  write_file(dir / "m.mtl",
             "newmtl a\nmap_Kd huge.jpg\nnewmtl b\nmap_Kd notes.txt\nnewmtl c\nmap_Kd gone.png\n");
  write_file(dir / "t.obj",
             "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nusemtl a\nf 1/1 2/1 3/1\n"
             "usemtl b\nf 1/1 2/1 3/1\nusemtl c\nf 1/1 2/1 3/1\n");
  testing::internal::CaptureStderr();
  const Scene scene = load(dir / "t.obj");
  const std::string err = testing::internal::GetCapturedStderr();
  for (const TriangleMesh& mesh : scene.meshes) EXPECT_EQ(scene.materials[mesh.material].texture, nullptr);
  EXPECT_NE(err.find("texture 'huge.jpg' not used (" + (dir / "huge.jpg").string() +
                     ": a 40000x40000 JPEG is larger than 32768 pixels a side)"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("texture 'notes.txt' not used (" + (dir / "notes.txt").string() + ": not an image"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("texture 'gone.png' not used (" + (dir / "gone.png").string() + ": no such file)"),
            std::string::npos)
      << err;
}

TEST(MeshLoader, ColladaDuckFindsItsTgaTexture) {
  if (!fs::is_directory(kTestModels))
    GTEST_SKIP() << kTestModels << " is absent (apt-get install assimp-testmodels)";
  testing::internal::CaptureStderr();
  const Scene scene = load(kTestModels / "Collada" / "duck.dae");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.find("not used"), std::string::npos) << err;
  ASSERT_FALSE(scene.meshes.empty());
  const auto& texture = scene.materials[scene.meshes[0].material].texture;
  ASSERT_NE(texture, nullptr);
  EXPECT_GT(texture->width(), 1);
}

TEST(MeshLoader, MaterialsNamingOneTextureShareTheImage) {
  TempDir dir;
  write_red_green_ppm(dir / "rg.ppm");
  write_file(dir / "m.mtl", "newmtl a\nmap_Kd rg.ppm\nnewmtl b\nmap_Kd rg.ppm\n");
  write_file(dir / "t.obj",
             "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n"
             "o first\nusemtl a\nf 1/1 2/1 3/1\no second\nusemtl b\nf 1/1 3/1 2/1\n");
  const Scene scene = load(dir / "t.obj");
  ASSERT_EQ(scene.meshes.size(), 2u);
  const Material& a = scene.materials[scene.meshes[0].material];
  const Material& b = scene.materials[scene.meshes[1].material];
  EXPECT_NE(a.name, b.name);
  ASSERT_NE(a.texture, nullptr);
  EXPECT_EQ(a.texture.get(), b.texture.get());
}

TEST(MeshLoader, MissingTextureWarnsOnceAndFallsBackToTheColour) {
  TempDir dir;
  write_file(dir / "m.mtl", "newmtl a\nKd 1 0 0\nmap_Kd gone.png\nnewmtl b\nKd 0 1 0\nmap_Kd gone.png\n");
  write_file(dir / "t.obj",
             "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n"
             "o first\nusemtl a\nf 1/1 2/1 3/1\no second\nusemtl b\nf 1/1 3/1 2/1\n");
  testing::internal::CaptureStderr();
  const Scene scene = load(dir / "t.obj");
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_EQ(scene.meshes.size(), 2u);
  for (const TriangleMesh& mesh : scene.meshes) {
    EXPECT_EQ(scene.materials[mesh.material].texture, nullptr);
    EXPECT_TRUE(mesh.uvs.empty());
  }
  EXPECT_NEAR(scene.materials[scene.meshes[0].material].albedo.x(), 1.0f, 1e-6f);
  const size_t first = err.find("texture 'gone.png'");
  ASSERT_NE(first, std::string::npos) << err;
  EXPECT_EQ(err.find("texture 'gone.png'", first + 1), std::string::npos) << err;
}

TEST(MeshLoader, TextureNameInTheWrongCaseIsFound) {
  TempDir dir;
  write_red_green_ppm(dir / "rg.ppm");
  write_file(dir / "m.mtl", "newmtl tex\nmap_Kd RG.PPM\n");
  write_file(dir / "t.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nusemtl tex\nf 1/1 2/1 3/1\n");
  const Scene scene = load(dir / "t.obj");
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_NE(scene.materials[scene.meshes[0].material].texture, nullptr);
}

// ---- Bad inputs: each an Error naming the file, never a crash ----

TEST(MeshLoader, MissingFileThrowsNamingIt) {
  TempDir dir;
  expect_load_error(dir / "absent.obj", "does not exist");
}

TEST(MeshLoader, EmptyFileThrowsNamingIt) {
  TempDir dir;
  write_file(dir / "empty.obj", "");
  expect_load_error(dir / "empty.obj", "empty");
}

TEST(MeshLoader, TruncatedBinaryStlThrowsNamingIt) {
  TempDir dir;
  // The header promises 12 facets; only 2.5 follow.
  std::string stl = cube_stl_binary();
  stl.resize(84 + 50 * 2 + 25);
  write_file(dir / "cut.stl", stl);
  expect_load_error(dir / "cut.stl");
}

// Without the loader's own check, assimp 5.2 would spin forever on this one.
TEST(MeshLoader, PlyCutInsideItsHeaderThrowsNamingIt) {
  TempDir dir;
  write_file(dir / "cut.ply", "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\n");
  expect_load_error(dir / "cut.ply", "end_header");
}

// Without the loader's own check, assimp 5.2 would abort in Triangulate on the empty faces it makes.
TEST(MeshLoader, PlyCutInsideItsBodyThrowsNamingIt) {
  TempDir dir;
  write_cube_ply(dir / "whole.ply");
  std::ifstream in(dir / "whole.ply", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Keep the header and three of the eight vertex lines.
  size_t end = text.find("end_header\n") + std::string("end_header\n").size();
  for (int line = 0; line < 3; ++line) end = text.find('\n', end) + 1;
  text.resize(end);
  write_file(dir / "cut.ply", text);
  expect_load_error(dir / "cut.ply", "truncated");
}

TEST(MeshLoader, TextFileNamedPlyThrowsNamingIt) {
  TempDir dir;
  write_file(dir / "notes.ply", "these are notes, not a mesh\n");
  expect_load_error(dir / "notes.ply", "cannot read");
}

TEST(MeshLoader, RandomBytesNamedGlbThrowNamingTheFile) {
  TempDir dir;
  std::mt19937 random(7);
  std::string bytes(4096, '\0');
  for (char& c : bytes) c = static_cast<char>(random() & 0xff);
  write_file(dir / "noise.glb", bytes);
  expect_load_error(dir / "noise.glb", "cannot read");
}

TEST(MeshLoader, PointsOnlyObjThrowsNoTriangleMeshes) {
  TempDir dir;
  write_file(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\nl 1 2\n");
  expect_load_error(dir / "points.obj", "no triangle meshes");
}

TEST(MeshLoader, CameraOnlyGltfThrowsNoTriangleMeshes) {
  TempDir dir;
  write_file(dir / "camera.gltf",
             R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
                 "nodes": [{"name": "cam", "camera": 0}],
                 "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}]})");
  expect_load_error(dir / "camera.gltf", "no triangle meshes");
}

TEST(MeshLoader, FaceIndexOutOfRangeThrowsNamingTheFile) {
  TempDir dir;
  // PLY, as assimp's OFF importer clamps such an index and its OBJ importer rejects it itself.
  write_file(
      dir / "far.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n");
  expect_load_error(dir / "far.ply", "out of range");
}

TEST(MeshLoader, InfiniteVerticesTestModelIsRejected) {
  if (!fs::is_directory(kTestModels))
    GTEST_SKIP() << kTestModels << " is absent (apt-get install assimp-testmodels)";
  expect_load_error(kTestModels / "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "not finite");
}

class MeshLoaderNonFiniteVertex : public testing::TestWithParam<std::string> {};

TEST_P(MeshLoaderNonFiniteVertex, ThrowsNamingFileAndMesh) {
  TempDir dir;
  // A lone triangle: there JoinIdenticalVertices merges a NaN vertex into another one, unseen.
  write_file(dir / "bad.obj", "o spiky\nv 0 0 0\nv 1 0 0\nv " + GetParam() + " 1 0\nf 1 2 3\n");
  expect_load_error(dir / "bad.obj", "not finite");
  expect_load_error(dir / "bad.obj", "spiky");
}

INSTANTIATE_TEST_SUITE_P(MeshLoader, MeshLoaderNonFiniteVertex, testing::Values("nan", "inf", "-inf"),
                         [](const testing::TestParamInfo<std::string>& p) {
                           return p.param[0] == '-' ? "minus_" + p.param.substr(1) : p.param;
                         });

}  // namespace
}  // namespace mapsim
