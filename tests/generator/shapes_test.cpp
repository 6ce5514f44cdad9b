// The 3D-shape case: the MVCNN rig, 9-agent trials of 3 triplets with one degraded view each, the
// ModelNet folder source, and the guarantees of `mapsim generate` (threads, shards, resume).
#include "mapsim/generator/shapes.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include "generator_fixtures.hpp"
#include "mapsim/generator/config.hpp"
#include "mapsim/generator/dataset.hpp"
#include "mapsim/generator/inspect.hpp"
#include "mapsim/renderer/camera.hpp"
#include "mapsim/scenes/cad_library.hpp"

namespace mapsim {
namespace {

using test::TempDir;

const std::vector<std::string> kShapesCi = {"--preset", "ci", "--case", "shapes"};

// The ci preset's shapes case, generated in this process (mapsim's start-up would cost more than the
// dataset); `config_file` is applied over the preset as `--config` would.
GenerateSummary generate_ci(const fs::path& out, int threads = 0, std::optional<Shard> shard = std::nullopt,
                            const fs::path& config_file = {}) {
  GenerateConfig config = preset_config("ci");
  if (!config_file.empty()) apply_config_file(config, config_file);
  config.case_name = "shapes";
  GenerateOptions options;
  options.out = out;
  options.threads = threads;
  options.shard = shard;
  options.quiet = true;
  return generate_dataset(config, options);
}

double degrees(double radians) { return radians * 180 / std::numbers::pi; }

TEST(ShapesRig, TwelveCamerasThirtyDegreesApartAtThirtyDegreesElevationLookAtTheOrigin) {
  const std::vector<Pose> rig = mvcnn_rig(12, 30, 2.5);
  ASSERT_EQ(rig.size(), 12u);
  for (size_t k = 0; k < rig.size(); ++k) {
    const Vec3d eye = rig[k].translation();
    EXPECT_NEAR(eye.norm(), 2.5, 1e-12) << k;
    EXPECT_NEAR(degrees(std::asin(eye.z() / eye.norm())), 30, 1e-9) << k;
    const double azimuth = degrees(std::atan2(eye.y(), eye.x()));
    EXPECT_NEAR(std::remainder(azimuth - 30.0 * static_cast<double>(k), 360), 0, 1e-9) << k;
    // The optical axis (camera z) points from the eye to the origin; image down (camera y) is down.
    const Vec3d axis = rig[k].linear() * Vec3d::UnitZ();
    EXPECT_NEAR((axis + eye.normalized()).norm(), 0, 1e-12) << k;
    EXPECT_LT((rig[k].linear() * Vec3d::UnitY()).z(), 0) << k;
  }
}

TEST(ShapesRig, UnitSphereFillsNinetyPercentOfTheImageWidth) {
  const double distance = rig_distance(50);
  const Camera camera{Intrinsics::from_hfov(200, 200, 50), mvcnn_rig(12, 30, distance)[0]};
  // The sphere's silhouette, seen from the camera, is the circle of tangent points at angle asin(1 / d).
  const double tangent = std::tan(std::asin(1 / distance));
  const auto right = camera.project(camera.world_from_camera * Vec3d(tangent, 0, 1));
  ASSERT_TRUE(right.has_value());
  EXPECT_NEAR((right->x() - 100) / 100, 0.9, 1e-9);
}

// One ci dataset, shared by the tests that only read it.
class ShapesDataset : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    generate_ci(root());
    meta_ = test::read_json(root() / "meta.json");
    trials_ = test::read_frames(root());
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path root() { return *dir_ / "shapes"; }

  static TempDir* dir_;
  static nlohmann::json meta_;
  static std::vector<nlohmann::json> trials_;
};
TempDir* ShapesDataset::dir_ = nullptr;
nlohmann::json ShapesDataset::meta_;
std::vector<nlohmann::json> ShapesDataset::trials_;

TEST_F(ShapesDataset, MetaDescribesTheRigTheAgentsAndTheModels) {
  EXPECT_EQ(meta_["format"], "mapsim-dataset");
  EXPECT_EQ(meta_["case"], "shapes");
  EXPECT_EQ(meta_["agents"].size(), 9u);
  EXPECT_EQ(meta_["agents"][8]["name"], "agent9");
  EXPECT_EQ(meta_["classes"].size(), 6u);
  EXPECT_EQ(meta_["classes"][0]["name"], "airplane");
  EXPECT_EQ(meta_["image_size"]["width"], 64);
  EXPECT_EQ(meta_["rig"]["views"], 12);
  EXPECT_EQ(meta_["rig"]["world_from_camera"].size(), 12u);
  EXPECT_EQ(meta_["models"].size(), 18u);
  EXPECT_EQ(meta_["splits"]["test"]["models"], 6);
  EXPECT_EQ(trials_.size(), 12u);
}

TEST_F(ShapesDataset, EveryModelHasItsTwelveViewsInRgbAndDepth) {
  for (const auto& model : meta_["models"])
    for (int v = 0; v < 12; ++v) {
      const fs::path folder =
          root() / "views" / model["class"].get<std::string>() / model["name"].get<std::string>();
      const Image<Rgb8> rgb = read_png_rgb(folder / fmt::format("{:02}_rgb.png", v));
      EXPECT_EQ(rgb.width(), 64);
      EXPECT_EQ(read_npy_f32(folder / fmt::format("{:02}_depth.npy", v)).width(), 64);
    }
}

TEST_F(ShapesDataset, ModelIsCentredAndShadedInItsViews) {
  const auto& model = meta_["models"][0];
  const fs::path folder =
      root() / "views" / model["class"].get<std::string>() / model["name"].get<std::string>();
  const Image<float> depth = read_npy_f32(folder / "00_depth.npy");
  // The unit sphere spans 90% of the width: the corners are always background.
  for (const auto& [x, y] : {std::pair{0, 0}, {63, 0}, {0, 63}, {63, 63}})
    EXPECT_FALSE(std::isfinite(depth(x, y)));
  const Image<Rgb8> rgb = read_png_rgb(folder / "00_rgb.png");
  std::set<int> greys;
  size_t hits = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (std::isfinite(depth(x, y))) {
        ++hits;
        greys.insert(rgb(x, y)[0]);
        EXPECT_LT(std::abs(depth(x, y) - rig_distance(50)), 1.0f) << "the model is within the unit sphere";
      }
  EXPECT_GT(hits, 64u * 64u / 20) << "the model is too small or off-centre";
  EXPECT_GT(greys.size(), 5u) << "flat, unshaded object";
}

TEST_F(ShapesDataset, EachTripletIsThreeDistinctViewsOfOneModel) {
  for (const auto& trial : trials_) {
    ASSERT_EQ(trial["agents"].size(), 9u);
    std::map<int, std::set<int>> views;
    std::map<int, std::set<int>> models;
    for (const auto& agent : trial["agents"]) {
      views[agent["group"].get<int>()].insert(agent["view"].get<int>());
      models[agent["group"].get<int>()].insert(agent["model"].get<int>());
    }
    ASSERT_EQ(views.size(), 3u) << trial.dump();
    for (const auto& [group, group_views] : views) {
      EXPECT_EQ(group_views.size(), 3u) << trial.dump();
      EXPECT_EQ(models[group].size(), 1u) << trial.dump();
    }
  }
}

TEST_F(ShapesDataset, ExactlyOneViewPerTripletIsDegradedAndOnlyItsNoiseImageDiffers) {
  for (const auto& trial : trials_) {
    std::map<int, int> degraded;
    for (const auto& agent : trial["agents"]) {
      const std::string clean = agent["rgb"], noise = agent["noise"]["rgb"];
      if (agent["degraded"].get<bool>()) {
        ++degraded[agent["group"].get<int>()];
        EXPECT_TRUE(agent.contains("degradation"));
        EXPECT_EQ(noise, fmt::format("trials/{}/{:06}/{}_degraded.png", trial["split"].get<std::string>(),
                                     trial["index"].get<int>(), agent["name"].get<std::string>()));
        EXPECT_NE(read_png_rgb(root() / noise), read_png_rgb(root() / clean)) << noise;
      } else {
        EXPECT_EQ(noise, clean);
        EXPECT_FALSE(agent.contains("degradation"));
      }
    }
    EXPECT_EQ(degraded, (std::map<int, int>{{0, 1}, {1, 1}, {2, 1}})) << trial.dump();
  }
}

TEST_F(ShapesDataset, DegradedAgentsSupportersAreBothCleanMatesAndItsLinkTheLower) {
  for (const auto& trial : trials_) {
    const auto& agents = trial["agents"];
    for (size_t a = 0; a < 9; ++a) {
      if (!agents[a]["degraded"].get<bool>()) {
        EXPECT_EQ(agents[a]["link"], a);
        EXPECT_TRUE(agents[a]["supporters"].empty());
        continue;
      }
      std::vector<int> mates;
      for (size_t b = 0; b < 9; ++b)
        if (b != a && agents[b]["group"] == agents[a]["group"]) mates.push_back(static_cast<int>(b));
      ASSERT_EQ(mates.size(), 2u) << trial.dump();
      EXPECT_EQ(agents[a]["supporters"].get<std::vector<int>>(), mates) << trial.dump();
      EXPECT_EQ(agents[a]["link"], mates.front()) << trial.dump();
    }
  }
}

TEST_F(ShapesDataset, LabelsAreTheModelsClassAndSplitsKeepTheirModels) {
  std::set<std::string> splits;
  for (const auto& trial : trials_) {
    const std::string split = trial["split"];
    splits.insert(split);
    for (const auto& agent : trial["agents"]) {
      const auto& model = meta_["models"][agent["model"].get<size_t>()];
      EXPECT_EQ(agent["class"], model["class"]);
      EXPECT_EQ(agent["class_id"], model["class_id"]);
      EXPECT_EQ(agent["class_id"], modelnet40_class_id(agent["class"].get<std::string>()));
      EXPECT_EQ(model["split"], split == "test" ? "test" : "train");  // val trials draw from train models
      EXPECT_EQ(agent["rgb"], fmt::format("views/{}/{}/{:02}_rgb.png", model["class"].get<std::string>(),
                                          model["name"].get<std::string>(), agent["view"].get<int>()));
    }
  }
  EXPECT_EQ(splits, (std::set<std::string>{"train", "val", "test"}));
}

TEST_F(ShapesDataset, StatsAndPreviewReadIt) {
  const DatasetStats stats = dataset_stats(root());
  EXPECT_EQ(stats.case_name, "shapes");
  EXPECT_EQ(stats.frames, 12u);
  EXPECT_EQ(stats.agents, 9u);
  EXPECT_EQ(stats.edges, 0u);
  EXPECT_EQ(stats.degraded, 12u * 3);
  size_t agents = 0;
  for (const auto& [name, count] : stats.agents_per_class) agents += count;
  EXPECT_EQ(agents, 12u * 9);
  EXPECT_NE(format_stats(stats).find("agent-frames per class"), std::string::npos);
  // One row per agent: its clean view, the image it holds, its depth.
  write_preview(root(), 0, *dir_ / "sheet.png");
  const Image<Rgb8> sheet = read_png_rgb(*dir_ / "sheet.png");
  EXPECT_EQ(sheet.width(), 3 * 64);
  EXPECT_EQ(sheet.height(), 18 + 9 * 64);  // the strip naming the columns, then a row per agent
}

TEST(ShapesDeterminism, OneAndTwoThreadsWriteIdenticalDatasets) {
  TempDir dir;
  generate_ci(dir / "one", 1);
  generate_ci(dir / "two", 2);
  test::expect_same_tree(dir / "one", dir / "two");
}

TEST(ShapesDeterminism, TwoShardsTogetherWriteTheSameDatasetAsOneRun) {
  TempDir dir;
  generate_ci(dir / "whole");
  EXPECT_FALSE(generate_ci(dir / "sharded", 0, Shard{1, 2}).complete);
  EXPECT_FALSE(fs::exists(dir / "sharded" / "frames.jsonl")) << "complete after one shard of two";
  EXPECT_TRUE(generate_ci(dir / "sharded", 0, Shard{0, 2}).complete);
  test::expect_same_tree(dir / "whole", dir / "sharded");
}

TEST(ShapesResume, KilledRunCompletesIdentically) {
  TempDir dir;
  generate_ci(dir / "whole");
  std::vector<std::string> command = {MAPSIM_BINARY, "generate", "--quiet", "--out",
                                      (dir / "killed").string()};
  command.insert(command.end(), kShapesCi.begin(), kShapesCi.end());
  // Killed in the first model's files, then (a fresh count of writes, the 18 models' 25 each redone
  // first) inside the trials.
  for (int kill_at : {5, 460}) {
    const auto killed = test::run_program(command, {"MAPSIM_TEST_KILL_AT=" + std::to_string(kill_at)});
    ASSERT_EQ(killed.signal, SIGKILL) << killed.err;
  }
  EXPECT_FALSE(fs::exists(dir / "killed" / "frames.jsonl"));
  const auto resumed = test::run_program(command);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  test::expect_same_tree(dir / "whole", dir / "killed");
}

TEST(ShapesSource, ModelNetFolderOfTheCadLibraryGivesTheSameViewsAndTrials) {
  TempDir dir;
  CadDatasetOptions cad;
  cad.per_class = 3;
  cad.seed = 2019;  // the ci preset's seed, which the cad source makes its models with
  cad.classes = {"airplane", "bed", "car", "chair", "guitar", "lamp"};
  cad.test_fraction = 1.0 / 3;
  write_cad_dataset(dir / "modelnet", cad);
  std::ofstream(dir / "folder.yaml") << "shapes:\n  source: modelnet\n";
  generate_ci(dir / "folder", 0, std::nullopt, dir / "folder.yaml");
  generate_ci(dir / "cad");

  const nlohmann::json meta = test::read_json(dir / "folder" / "meta.json");
  EXPECT_EQ(meta["models"][0]["file"], "airplane/train/airplane_0001.off");
  EXPECT_EQ(meta["models"][2]["split"], "test");
  test::expect_same_tree(dir / "cad" / "views", dir / "folder" / "views");
  EXPECT_EQ(read_text(dir / "cad" / "frames.jsonl"), read_text(dir / "folder" / "frames.jsonl"));
}

TEST(ShapesSplits, ValFractionHoldsTrainModelsOutForTheValTrialsAlone) {
  TempDir dir;
  std::ofstream(dir / "val.yaml") << "shapes:\n  val_fraction: 0.5\n";  // of 2 train models a class, 1
  generate_ci(dir / "out", 0, std::nullopt, dir / "val.yaml");
  const nlohmann::json meta = test::read_json(dir / "out" / "meta.json");
  std::map<std::string, int> models_per_split;
  for (const auto& model : meta["models"]) ++models_per_split[model["split"].get<std::string>()];
  EXPECT_EQ(models_per_split, (std::map<std::string, int>{{"test", 6}, {"train", 6}, {"val", 6}}));
  EXPECT_EQ(meta["splits"]["val"]["models_from"], "val");
  EXPECT_EQ(meta["splits"]["val"]["models"], 6);
  for (const auto& trial : test::read_frames(dir / "out"))
    for (const auto& agent : trial["agents"])
      EXPECT_EQ(meta["models"][agent["model"].get<size_t>()]["split"], trial["split"]) << trial.dump();
}

TEST(ShapesConfig, ExampleConfigWritesItsSmallDataset) {
  TempDir dir;
  test::generate(dir / "example",
                 {"--config", (test::source_dir() / "generator/examples/shapes.yaml").string()});
  const nlohmann::json meta = test::read_json(dir / "example" / "meta.json");
  EXPECT_EQ(meta["classes"].size(), 4u);
  EXPECT_EQ(meta["image_size"]["width"], 48);
  EXPECT_EQ(test::read_frames(dir / "example").size(), 8u);
}

TEST(ShapesConfig, UnknownClassAndTooFewClassesForATrialNameTheirKey) {
  TempDir dir;
  std::ofstream(dir / "unknown.yaml") << "shapes:\n  classes: [chair, spaceship]\n";
  std::vector<std::string> args = {
      "generate", "--quiet", "--out", (dir / "out").string(), "--config", (dir / "unknown.yaml").string()};
  args.insert(args.end(), kShapesCi.begin(), kShapesCi.end());
  auto result = test::run_mapsim(args);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("shapes.classes"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("spaceship"), std::string::npos) << result.err;

  std::ofstream(dir / "two.yaml") << "shapes:\n  classes: [chair, lamp]\n";
  args[5] = (dir / "two.yaml").string();
  result = test::run_mapsim(args);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("shapes.train_trials"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace mapsim
