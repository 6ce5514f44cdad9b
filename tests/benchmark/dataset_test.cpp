// Reading datasets (native and AirSim-MAP roots), loading batches, the training plan, bad inputs.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <fstream>
#include <functional>
#include <numeric>

#include "bench_fixtures.hpp"
#include "mapsim/benchmark/loader.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/generator/dataset_index.hpp"
#include "test_support.hpp"

namespace mapsim::bench {
namespace {

using mapsim::test::error_of;
using mapsim::test::TempDir;

TEST(Dataset, NativeIndexHoldsSplitsAgentsAndLinks) {
  TempDir dir;
  test::write_fixture(dir.path());
  const DatasetIndex index = read_dataset(dir.path());
  EXPECT_EQ(index.case_name, "mrms");
  EXPECT_EQ(index.num_agents(), 6);
  EXPECT_EQ(index.num_classes, 11);
  EXPECT_EQ(index.frames.size(), 20u);
  EXPECT_EQ(index.split_frames("train").size(), 12u);
  EXPECT_EQ(index.split_frames("val").size(), 4u);
  EXPECT_EQ(index.split_frames("test").size(), 4u);
  EXPECT_TRUE(index.frames[1].agents[0].degraded);
  EXPECT_EQ(index.frames[1].agents[0].link, 1);
  EXPECT_EQ(index.frames[1].agents[1].link, 1);
  EXPECT_FALSE(index.frames[2].agents[0].degraded);
  EXPECT_EQ(index.frames[1].agents[0].degradation, "gaussian_noise");
  EXPECT_EQ(index.frames[3].agents[0].degradation, "occlusion");
  EXPECT_EQ(index.frames[1].agents[1].degradation, "");  // not degraded
}

TEST(Dataset, SrmsScoresOnlyTheTargetAndLinksItsCopy) {
  TempDir dir;
  test::write_fixture(dir.path(), {.case_name = "srms"});
  const DatasetIndex index = read_dataset(dir.path());
  EXPECT_EQ(index.scored_agents(), (std::vector<bool>{true, false, false, false, false}));
  EXPECT_EQ(index.frames[1].agents[0].link, 1);  // srms_label 0: normal1 holds the copy
  EXPECT_EQ(index.frames[2].agents[0].link, 0);
}

TEST(Dataset, AirSimRootsAloneGiveTheSameLabels) {
  TempDir dir;
  test::write_fixture(dir.path());
  const DatasetIndex native = read_dataset(dir.path());
  fs::remove(dir / "meta.json");
  fs::remove(dir / "frames.jsonl");
  const DatasetIndex airsim = read_dataset(dir.path());
  EXPECT_EQ(airsim.case_name, "mrms");
  EXPECT_EQ(airsim.width, 32);
  ASSERT_EQ(airsim.frames.size(), native.frames.size());
  for (size_t f = 0; f < native.frames.size(); ++f)
    for (size_t a = 0; a < 6; ++a) {
      EXPECT_EQ(airsim.frames[f].agents[a].degraded, native.frames[f].agents[a].degraded);
      EXPECT_EQ(airsim.frames[f].agents[a].link, native.frames[f].agents[a].link);
      EXPECT_EQ(airsim.frames[f].agents[a].supporters, native.frames[f].agents[a].supporters);
      EXPECT_EQ(airsim.frames[f].agents[a].noisy_rgb, native.frames[f].agents[a].noisy_rgb);
      EXPECT_EQ(airsim.frames[f].agents[a].degradation, "");  // the AirSim-MAP roots do not say how
    }
}

TEST(Dataset, MissingFileIsNamed) {
  TempDir dir;
  test::write_fixture(dir.path());
  const fs::path gone =
      dir / "airsim-mrms-noise-data/scene/async_rotate_fog_000_clear/0_0__100_0/agent3/000004.png";
  fs::remove(gone);
  const std::string message = error_of([&] { read_dataset(dir.path()); });
  EXPECT_NE(message.find("frames.jsonl:5"), std::string::npos) << message;
  EXPECT_NE(message.find("agent3/000004.png"), std::string::npos) << message;
}

// Found by frames_fuzz: a name longer than the system allows threw std::filesystem_error from fs::exists.
TEST(Dataset, OverlongImageNameIsAMissingFileNamingTheLine) {
  TempDir dir;
  test::write_fixture(dir.path());
  std::string lines = read_text(dir / "frames.jsonl");
  const std::string overlong(5000, 'x');
  const size_t at = lines.find("\"rgb\":\"") + 7;
  lines.replace(at, lines.find('"', at) - at, overlong);
  write_text_atomic(dir / "frames.jsonl", lines);
  const std::string message = error_of([&] { read_dataset(dir.path()); });
  EXPECT_NE(message.find("frames.jsonl:1: names "), std::string::npos) << message.substr(0, 200);
  EXPECT_NE(message.find(overlong + ", which does not exist"), std::string::npos) << message.substr(0, 200);
}

// Found by frames_fuzz: get<int> of 1.5e105 was undefined behaviour.
TEST(Dataset, FloatOrHugeIntegerIsNotAnIntegerKey) {
  for (const std::string value : {"1.5e105", "2.5", "4294967296", "18446744073709551615"}) {
    TempDir dir;
    test::write_fixture(dir.path());
    std::string meta = read_text(dir / "meta.json");
    const size_t at = meta.find("\"width\":") + 8;
    meta.replace(at, meta.find_first_of(",}", at) - at, value);
    write_text_atomic(dir / "meta.json", meta);
    const std::string message = error_of([&] { read_dataset(dir.path()); });
    EXPECT_NE(message.find("meta.json:1: key 'width' is not a 32-bit integer"), std::string::npos)
        << value << ": " << message;
  }
}

TEST(Dataset, CorruptFramesLineIsNamed) {
  TempDir dir;
  test::write_fixture(dir.path());
  std::ofstream(dir / "frames.jsonl", std::ios::app) << "{\"index\": 3, \"split\n";
  const std::string message = error_of([&] { read_dataset(dir.path()); });
  EXPECT_NE(message.find("frames.jsonl:21: not valid JSON"), std::string::npos) << message;
}

TEST(Dataset, MissingMetaAndRootsIsNamed) {
  TempDir dir;
  const std::string message = error_of([&] { read_dataset(dir.path()); });
  EXPECT_NE(message.find("neither meta.json nor"), std::string::npos) << message;
}

TEST(Loader, BatchShapesNormalisationAndResize) {
  TempDir dir;
  test::write_fixture(dir.path());
  const DatasetIndex index = read_dataset(dir.path());
  const Batch b = load_batch(index, {1, 2}, {.width = 16, .height = 24, .noisy = true});
  EXPECT_EQ(b.images.sizes(), (std::vector<int64_t>{2, 6, 3, 24, 16}));
  EXPECT_EQ(b.labels.sizes(), (std::vector<int64_t>{2, 6, 24, 16}));
  EXPECT_EQ(b.degraded.sizes(), (std::vector<int64_t>{2, 6}));
  EXPECT_TRUE(b.degraded[0][0].item<bool>());
  EXPECT_EQ(b.supporters.sizes(), (std::vector<int64_t>{2, 6, 6}));
  EXPECT_TRUE(b.supporters[0][0][1].item<bool>());  // agent 1 holds agent 0's copy, and nobody else
  EXPECT_EQ(b.supporters[0][0].sum().item<int64_t>(), 1);
  // (BGR - mean) / 255 stays within [-0.49, 0.61].
  EXPECT_GE(b.images.min().item<float>(), -124.0f / 255);
  EXPECT_LE(b.images.max().item<float>(), (255 - 103.9f) / 255 + 1e-6f);
  // The fixture's label images are flat, so nearest resizing keeps one class per agent.
  const torch::Tensor first = b.labels[1][3];
  EXPECT_TRUE(torch::equal(first, torch::full_like(first, first[0][0].item<int64_t>())));
  // Agent 1 holds agent 0's clean view with its labels in the noisy data.
  const Batch clean = load_batch(index, {1}, {.width = 16, .height = 24, .noisy = false});
  EXPECT_TRUE(torch::equal(b.labels[0][1], clean.labels[0][0]));
  EXPECT_TRUE(torch::allclose(b.images[0][1], clean.images[0][0]));
}

TEST(Loader, CachedBatchesEqualFreshOnesAndNeedNoFiles) {
  TempDir dir;
  test::write_fixture(dir.path());
  const DatasetIndex index = read_dataset(dir.path());
  const LoadOptions o{.width = 16, .height = 24, .noisy = true};
  ImageCache cache;
  const Batch first = load_batch(index, {1, 2}, o, &cache);
  // 2 frames x 6 agents, a 16 x 24 BGR image and a label image each.
  EXPECT_EQ(cache.bytes(), 12u * (16 * 24 * 3 + 16 * 24));
  for (const size_t f : {1, 2})
    for (const AgentFiles& a : index.frames[f].agents) {
      fs::remove(a.noisy_rgb);
      fs::remove(a.noisy_labels);
    }
  const Batch again = load_batch(index, {2, 1}, o, &cache);
  EXPECT_TRUE(torch::equal(again.images[0], first.images[1]));
  EXPECT_TRUE(torch::equal(again.labels[1], first.labels[0]));
  EXPECT_THROW(load_batch(index, {1}, o), Error);  // without the cache the files are gone

  // Past its size the cache keeps nothing more, and loads still work.
  ImageCache small(16 * 24 * 3);
  const Batch fresh = load_batch(index, {0}, o, &small);
  EXPECT_EQ(small.bytes(), 16u * 24 * 3);
  EXPECT_TRUE(torch::equal(fresh.images, load_batch(index, {0}, o).images));
}

TEST(Loader, CorruptImageIsNamedWhenLoaded) {
  TempDir dir;
  test::write_fixture(dir.path());
  const DatasetIndex index = read_dataset(dir.path());
  write_text_atomic(index.frames[0].agents[2].noisy_rgb, "not a png");
  const std::string message = error_of([&] { load_batch(index, {0}, {}); });
  EXPECT_NE(message.find("agent3/000000.png: not a readable image"), std::string::npos) << message;
}

TEST(Loader, PrefetcherDeliversThePlanInOrderAndRethrows) {
  TempDir dir;
  test::write_fixture(dir.path());
  const DatasetIndex index = read_dataset(dir.path());
  const std::vector<std::vector<size_t>> plan = training_plan(index.split_frames("train"), 2, 0, 7, 5);
  Prefetcher prefetcher(index, plan, {.width = 32, .height = 32, .noisy = true}, nullptr, 2);
  for (const auto& frames : plan) {
    const std::optional<Batch> b = prefetcher.next();
    ASSERT_TRUE(b);
    EXPECT_EQ(b->frames, frames);
  }
  EXPECT_FALSE(prefetcher.next());

  write_text_atomic(index.frames[plan[1][0]].agents[0].noisy_rgb, "broken");
  Prefetcher failing(index, plan, {}, nullptr, 2);
  EXPECT_TRUE(failing.next());
  EXPECT_THROW(failing.next(), Error);
}

TEST(Loader, TrainingPlanFromAStepRepeatsTheWholePlan) {
  std::vector<size_t> frames(10);
  std::iota(frames.begin(), frames.end(), 0);
  const auto whole = training_plan(frames, 3, 0, 20, 9);
  const auto tail = training_plan(frames, 3, 7, 20, 9);
  ASSERT_EQ(tail.size(), 13u);
  for (size_t k = 0; k < tail.size(); ++k) EXPECT_EQ(tail[k], whole[k + 7]);
  EXPECT_NE(whole[0], training_plan(frames, 3, 0, 1, 10)[0]);
}

}  // namespace
}  // namespace mapsim::bench
