// scripts/read_dataset.py, run with Debian's /usr/bin/python3, numpy and Pillow, reads what generate wrote.
#include <gtest/gtest.h>

#include <cmath>

#include "generator_fixtures.hpp"

namespace mapsim {
namespace {

using test::TempDir;

constexpr const char* kPython = "/usr/bin/python3";

TEST(PythonReader, LoadsEveryAgentOfAFrameWithItsImagesPoseAndK) {
  if (test::run_program({kPython, "-c", "import numpy, PIL"}).exit_code != 0)
    GTEST_SKIP() << kPython << " lacks numpy or Pillow";
  TempDir dir;
  test::generate(dir / "ds");
  const auto result = test::run_program({kPython, (test::source_dir() / "scripts/read_dataset.py").string(),
                                         (dir / "ds").string(), "--frame", "3"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto summary = nlohmann::json::parse(result.out);
  const auto frame = test::read_frames(dir / "ds")[3];
  const auto meta = test::read_json(dir / "ds" / "meta.json");
  ASSERT_EQ(summary["agents"].size(), frame["agents"].size());
  for (size_t a = 0; a < frame["agents"].size(); ++a) {
    const auto& got = summary["agents"][a];
    const auto& agent = frame["agents"][a];
    EXPECT_EQ(got["name"], agent["name"]);
    EXPECT_EQ(got["rgb_shape"], nlohmann::json({96, 96, 3}));
    EXPECT_EQ(got["depth_shape"], nlohmann::json({96, 96}));
    EXPECT_EQ(got["world_from_camera"], agent["world_from_camera"]);
    EXPECT_EQ(got["K"], meta["K"]);
    // Pillow's PNG decoder agrees with MAPSim's, pixel sums and label histogram.
    const Image<Rgb8> rgb = read_png_rgb(dir / "ds" / agent["rgb"].get<std::string>());
    int64_t rgb_sum = 0;
    for (const Rgb8& p : rgb.pixels()) rgb_sum += p[0] + p[1] + p[2];
    EXPECT_EQ(got["rgb_sum"].get<int64_t>(), rgb_sum);
    const Image<uint16_t> instances = read_png_u16(dir / "ds" / agent["instances"].get<std::string>());
    int64_t instance_sum = 0;
    for (uint16_t id : instances.pixels()) instance_sum += id;
    EXPECT_EQ(got["instances_sum"].get<int64_t>(), instance_sum);
    std::vector<int64_t> histogram(11, 0);
    const Image<uint8_t> labels = read_png_u8(dir / "ds" / agent["labels"].get<std::string>());
    for (uint8_t id : labels.pixels()) ++histogram[id];
    EXPECT_EQ(got["label_histogram"].get<std::vector<int64_t>>(), histogram);
    double depth_sum = 0;
    const Image<float> depth = read_npy_f32(dir / "ds" / agent["depth"].get<std::string>());
    for (float d : depth.pixels())
      if (std::isfinite(d)) depth_sum += d;
    EXPECT_NEAR(got["depth_finite_sum"].get<double>(), depth_sum, 1e-6 * depth_sum);
  }
}

}  // namespace
}  // namespace mapsim
