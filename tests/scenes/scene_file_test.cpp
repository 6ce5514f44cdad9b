#include "mapsim/scenes/scene_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "mapsim/common/labels.hpp"
#include "mapsim/scenes/grid_city.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

using test::TempDir;
namespace fs = std::filesystem;

std::string load_error(const fs::path& path) {
  try {
    load_scene(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

fs::path write(const TempDir& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(SceneFile, ShippedGridCityExampleLoads) {
  const Scene scene = load_scene(test::source_dir() / "scenes/examples/grid_city.yaml");
  EXPECT_GT(scene.triangle_count(), 10000u);
  EXPECT_NO_THROW(scene.validate());
}

TEST(SceneFile, GridCityHasEveryObjectClassAndUniqueInstances) {
  Scene scene;
  add_grid_city(scene, GridCityOptions{});
  std::set<uint8_t> classes;
  std::set<uint16_t> instances;
  for (const auto& mesh : scene.meshes) {
    classes.insert(mesh.triangle_classes.begin(), mesh.triangle_classes.end());
    EXPECT_TRUE(instances.insert(mesh.instance_id).second) << mesh.name;
  }
  // Every class but unlabeled (0) and sky (4, what no geometry is).
  for (int id = 0; id < kNumClasses; ++id)
    if (id != 0 && id != 4) {
      EXPECT_TRUE(classes.contains(uint8_t(id))) << kClassNames[id];
    }
}

TEST(SceneFile, SameSeedGivesTheSameCityAndAnotherSeedAnother) {
  const auto positions = [](uint64_t seed) {
    Scene scene;
    GridCityOptions options;
    options.seed = seed;
    add_grid_city(scene, options);
    std::vector<float> all;
    for (const auto& mesh : scene.meshes)
      for (const auto& p : mesh.positions) all.insert(all.end(), {p.x(), p.y(), p.z()});
    return all;
  };
  EXPECT_EQ(positions(3), positions(3));
  EXPECT_NE(positions(3), positions(4));
}

TEST(SceneFile, UnknownTopLevelKeyNamesFileAndKey) {
  TempDir dir;
  const auto message = load_error(write(dir, "s.yaml", "generate: [{type: grid_city}]\nlights: 3\n"));
  EXPECT_NE(message.find("s.yaml: lights: unknown key"), std::string::npos) << message;
}

TEST(SceneFile, UpperCaseYamlExtensionIsASceneFileNotAMesh) {
  TempDir dir;
  // Read as YAML, the unknown key is named; read as a mesh, assimp would refuse the file instead.
  const auto message = load_error(write(dir, "S.YAML", "generate: [{type: grid_city}]\nlights: 3\n"));
  EXPECT_NE(message.find("S.YAML: lights: unknown key"), std::string::npos) << message;
}

TEST(SceneFile, UnknownGeneratorKeyNamesItsPath) {
  TempDir dir;
  const auto message = load_error(write(dir, "s.yaml", "generate:\n  - {type: grid_city, blocks: 3}\n"));
  EXPECT_NE(message.find("s.yaml: generate[0].blocks: unknown key"), std::string::npos) << message;
}

TEST(SceneFile, UnknownGeneratorNameListsTheKnownOnes) {
  TempDir dir;
  const auto message = load_error(write(dir, "s.yaml", "generate:\n  - {type: forest}\n"));
  EXPECT_NE(message.find("generate[0].type: unknown scene generator 'forest' (known: grid_city"),
            std::string::npos)
      << message;
}

TEST(SceneFile, WrongTypeNamesTheKey) {
  TempDir dir;
  const auto message =
      load_error(write(dir, "s.yaml", "sun: {intensity: bright}\ngenerate: [{type: grid_city}]\n"));
  EXPECT_NE(message.find("s.yaml: sun.intensity: expected a number"), std::string::npos) << message;
}

TEST(SceneFile, OutOfRangeValueNamesTheKey) {
  TempDir dir;
  const auto message = load_error(write(dir, "s.yaml", "generate: [{type: grid_city, blocks_x: 0}]\n"));
  EXPECT_NE(message.find("generate[0].blocks_x: 0 is outside"), std::string::npos) << message;
}

TEST(SceneFile, MissingMeshPathNamesTheMesh) {
  TempDir dir;
  const auto message = load_error(write(dir, "s.yaml", "meshes:\n  - {path: gone.obj}\n"));
  EXPECT_NE(message.find("gone.obj"), std::string::npos) << message;
}

TEST(SceneFile, LabelRuleThatDoesNotCompileNamesTheKey) {
  TempDir dir;
  write(dir, "m.obj", "o car\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto message = load_error(
      write(dir, "s.yaml", "meshes:\n  - path: m.obj\n    label_rules: [{match: 'car(', class: car}]\n"));
  EXPECT_NE(message.find("s.yaml: meshes[0].label_rules[0].match"), std::string::npos) << message;
}

TEST(SceneFile, UnknownClassNameListsTheClasses) {
  TempDir dir;
  write(dir, "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto message = load_error(write(dir, "s.yaml", "meshes:\n  - {path: m.obj, class: lamp}\n"));
  EXPECT_NE(message.find("meshes[0].class: unknown class 'lamp'"), std::string::npos) << message;
}

TEST(SceneFile, MeshEntryAppliesClassRulesAndTransform) {
  TempDir dir;
  write(dir, "m.obj",
        "o car_1\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no wall\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n");
  const Scene scene =
      load_scene(write(dir, "s.yaml",
                       "meshes:\n  - path: m.obj\n    class: building\n    translate: [10, 0, 0]\n"
                       "    scale: 2\n    label_rules: [{match: '^car', class: car}]\n"));
  ASSERT_EQ(scene.meshes.size(), 2u);
  std::set<uint8_t> classes;
  float min_x = 1e9f;
  for (const auto& mesh : scene.meshes) {
    classes.insert(mesh.triangle_classes[0]);
    for (const auto& p : mesh.positions) min_x = std::min(min_x, p.x());
  }
  EXPECT_EQ(classes, (std::set<uint8_t>{class_id(SemanticClass::kCar), class_id(SemanticClass::kBuilding)}));
  EXPECT_FLOAT_EQ(min_x, 10.0f);
}

TEST(SceneFile, SceneWithoutGeometryIsAnError) {
  TempDir dir;
  const auto message = load_error(write(dir, "s.yaml", "sun: {intensity: 1}\n"));
  EXPECT_NE(message.find("no geometry"), std::string::npos) << message;
}

}  // namespace
}  // namespace mapsim

namespace mapsim {
namespace {

TEST(SceneFile, ShippedExamplesLoad) {
  for (const char* name : {"reference_city.yaml", "ci_city.yaml", "cad_chair.yaml", "grid_city.yaml"}) {
    const Scene scene = load_scene(test::source_dir() / "scenes/examples" / name);
    EXPECT_NO_THROW(scene.validate()) << name;
    EXPECT_GT(scene.triangle_count(), 10u) << name;
  }
}

TEST(SceneFile, CadModelFillsTheGivenRadius) {
  test::TempDir dir;
  std::ofstream(dir / "s.yaml")
      << "generate: [{type: cad_model, class: bottle, radius_m: 2, centre: [5, 0, 0]}]\n";
  const Scene scene = load_scene(dir / "s.yaml");
  ASSERT_EQ(scene.meshes.size(), 1u);
  float farthest = 0;
  for (const auto& p : scene.meshes[0].positions) farthest = std::max(farthest, (p - Vec3f(5, 0, 0)).norm());
  EXPECT_NEAR(farthest, 2.0f, 1e-4f);
}

TEST(SceneFile, UnknownCadClassNamesTheKey) {
  test::TempDir dir;
  std::ofstream(dir / "s.yaml") << "generate: [{type: cad_model, class: spaceship}]\n";
  try {
    load_scene(dir / "s.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml: generate[0].class"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mapsim
