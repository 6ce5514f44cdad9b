// The segmentation cases' degraded roots and communication ground truth (SPEC section 6): who is
// degraded, who holds whose clean view, the label files, and the geometric overlap of MRMPS.
#include "mapsim/generator/cases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>

#include "generator_fixtures.hpp"
#include "mapsim/generator/overlap.hpp"

namespace mapsim {
namespace {

using test::TempDir;

std::vector<std::string> read_lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool same_pixels(const fs::path& a, const fs::path& b) {
  const Image<Rgb8> x = read_png_rgb(a), y = read_png_rgb(b);
  return x.width() == y.width() && x.height() == y.height() &&
         std::equal(x.pixels().begin(), x.pixels().end(), y.pixels().begin());
}

// Checks the plan's own invariants: links and holders agree, a supporter is clean and supports one agent.
void expect_consistent(const CommunicationPlan& plan) {
  const size_t n = plan.degraded.size();
  for (size_t a = 0; a < n; ++a) {
    const auto link = static_cast<size_t>(plan.link[a]);
    if (!plan.degraded[a]) {
      EXPECT_EQ(link, a);
      continue;
    }
    if (link == a) continue;  // no copy (MRMPS)
    EXPECT_FALSE(plan.degraded[link]) << a;
    EXPECT_EQ(plan.holds[link], static_cast<int>(a));
  }
  for (size_t b = 0; b < n; ++b)
    if (plan.holds[b] != static_cast<int>(b)) {
      EXPECT_EQ(plan.link[static_cast<size_t>(plan.holds[b])], static_cast<int>(b));
    }
}

TEST(CommunicationPlan, SrmsDegradesTheTargetAtTheConfiguredRateAndMovesItsCleanViewToOneNormalAgent) {
  const SwarmCase& srms = swarm_case("srms");
  std::mt19937_64 rng(7);
  int degraded = 0;
  std::map<int, int> supporters;
  for (int trial = 0; trial < 4000; ++trial) {
    const CommunicationPlan plan = srms.plan(5, 0.5, rng);
    expect_consistent(plan);
    for (size_t a = 1; a < 5; ++a) EXPECT_FALSE(plan.degraded[a]);
    if (plan.degraded[0]) {
      ++degraded;
      ++supporters[plan.link[0]];
      EXPECT_EQ(srms.frame_label(plan)["srms_label"], plan.link[0] - 1);
    } else {
      EXPECT_EQ(srms.frame_label(plan)["srms_label"], -1);
    }
  }
  EXPECT_NEAR(degraded / 4000.0, 0.5, 0.03);
  ASSERT_EQ(supporters.size(), 4u);  // every normal agent, about equally often
  for (const auto& [agent, count] : supporters) EXPECT_NEAR(count / double(degraded), 0.25, 0.04) << agent;
}

// A camera that never turns looks along the road in every frame, so whichever normal holds its image
// is told apart by that image alone (the SRMS target did, until it swept too).
TEST(SwarmCase, EverySrmsCameraSweepsAtARateOfItsOwn) {
  std::set<double> rates;
  for (const AgentConfig& agent : swarm_case("srms").formation) {
    EXPECT_NE(agent.yaw_rate_dps, 0.0);
    rates.insert(agent.yaw_rate_dps);
  }
  EXPECT_EQ(rates.size(), swarm_case("srms").formation.size());
}

TEST(CommunicationPlan, FractionZeroDegradesNobodyAndFractionOneDegradesHalfTheSwarm) {
  for (const std::string name : {"srms", "mrms", "mrmps"}) {
    const SwarmCase& c = swarm_case(name);
    std::mt19937_64 rng(3);
    const size_t n = c.info().cameras.size();
    const CommunicationPlan none = c.plan(n, 0.0, rng);
    EXPECT_EQ(std::count(none.degraded.begin(), none.degraded.end(), true), 0) << name;
    const CommunicationPlan all = c.plan(n, 1.0, rng);
    EXPECT_EQ(std::count(all.degraded.begin(), all.degraded.end(), true), name == "srms" ? 1 : long(n / 2))
        << name;
  }
}

TEST(CommunicationPlan, MrmsGivesEveryDegradedAgentADistinctCleanSupporter) {
  const SwarmCase& mrms = swarm_case("mrms");
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    const CommunicationPlan plan = mrms.plan(6, 0.4, rng);
    expect_consistent(plan);
    const auto degraded = std::count(plan.degraded.begin(), plan.degraded.end(), true);
    EXPECT_LE(degraded, 3);
    for (size_t a = 0; a < 6; ++a)
      if (plan.degraded[a]) {
        EXPECT_NE(plan.link[a], static_cast<int>(a));
      }
  }
}

TEST(CommunicationPlan, MrmpsKeepsNoCleanCopy) {
  const SwarmCase& mrmps = swarm_case("mrmps");
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 500; ++trial) {
    const CommunicationPlan plan = mrmps.plan(5, 0.5, rng);
    for (size_t a = 0; a < 5; ++a) {
      EXPECT_EQ(plan.link[a], static_cast<int>(a));
      EXPECT_EQ(plan.holds[a], static_cast<int>(a));
    }
  }
}

// Two cameras looking straight down at the ground from height h, the second shifted by d along x:
// pixel column u of camera 0 sees ground x = (u + 0.5 - cx) h / fx, which camera 1 sees when it falls
// inside camera 1's footprint [d - cx h / fx, d + (W - cx) h / fx).
TEST(ViewOverlap, CamerasOverAPlaneOverlapByTheSharedFootprint) {
  const int width = 64, height = 48;
  const double h = 20, d = 13;
  const Intrinsics k = Intrinsics::from_hfov(width, height, 90);
  const Camera camera0{k, look_at({0, 0, h}, {0, 0, 0}, Vec3d::UnitY())};
  const Camera camera1{k, look_at({d, 0, h}, {d, 0, 0}, Vec3d::UnitY())};
  const Image<float> depth(width, height, static_cast<float>(h));
  const Eigen::MatrixXd overlap = view_overlap({camera0, camera1}, {&depth, &depth});

  int columns = 0;
  for (int u = 0; u < width; ++u) {
    const double x = (u + 0.5 - k.cx) * h / k.fx;
    if (x >= d - k.cx * h / k.fx && x < d + (width - k.cx) * h / k.fx) ++columns;
  }
  ASSERT_GT(columns, 0);
  ASSERT_LT(columns, width);
  EXPECT_DOUBLE_EQ(overlap(0, 1), columns / double(width));
  EXPECT_DOUBLE_EQ(overlap(1, 0), columns / double(width));  // symmetric rigs overlap symmetrically
  EXPECT_EQ(overlap(0, 0), 1);
  EXPECT_EQ(best_supporters(overlap), (std::vector<int>{1, 0}));
}

TEST(ViewOverlap, OccludedPointsAndSkyDoNotCount) {
  const int width = 32, height = 32;
  const double h = 10;
  const Intrinsics k = Intrinsics::from_hfov(width, height, 60);
  const Camera camera{k, look_at({0, 0, h}, {0, 0, 0}, Vec3d::UnitY())};
  Image<float> ground(width, height, static_cast<float>(h));
  // The upper half of camera 0 sees sky: its ratio is over the lower half only.
  for (int y = 0; y < height / 2; ++y)
    for (int x = 0; x < width; ++x) ground(x, y) = std::numeric_limits<float>::infinity();
  // Camera 2, at the same place, sees a roof at half the height above its left half: what camera 0
  // sees of the ground there is hidden from it.
  Image<float> roof(width, height, static_cast<float>(h));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width / 2; ++x) roof(x, y) = static_cast<float>(h / 2);
  const Image<float> full(width, height, static_cast<float>(h));
  const Eigen::MatrixXd overlap = view_overlap({camera, camera, camera}, {&ground, &full, &roof});
  EXPECT_DOUBLE_EQ(overlap(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(overlap(0, 2), 0.5);
  EXPECT_DOUBLE_EQ(overlap(1, 0), 0.5);  // camera 0 has no depth where it sees sky

  const Image<float> sky(width, height, std::numeric_limits<float>::infinity());
  const Eigen::MatrixXd blind = view_overlap({camera, camera}, {&sky, &full});
  EXPECT_EQ(blind(0, 0), 0);
  EXPECT_EQ(blind(0, 1), 0);
}

// Where agent j holds agent i's clean view in the noise root, j's image, labels, depth and pose there are
// i's clean ones; a degraded agent's noise image differs from its clean one; everybody else's is clean.
void expect_noise_root_follows_the_labels(const std::string& case_name) {
  TempDir dir;
  test::generate(dir / "ds", {"--preset", "ci", "--case", case_name});
  const fs::path ds = dir / "ds";
  int degraded = 0, copies = 0;
  for (const nlohmann::json& frame : test::read_frames(ds)) {
    const auto& agents = frame["agents"];
    for (const auto& agent : agents) {
      const size_t held = agent["holds"];
      const auto& source = agents[held];
      if (agent["degraded"]) {
        ++degraded;
        EXPECT_FALSE(same_pixels(ds / agent["noise"]["rgb"], ds / agent["rgb"])) << agent["noise"]["rgb"];
        EXPECT_TRUE(same_pixels(ds / agent["noise"]["rgb"], ds / agent["rgb_degraded"]));
        EXPECT_EQ(held, agent["index"]);
      } else {
        if (held != agent["index"]) ++copies;
        EXPECT_TRUE(same_pixels(ds / agent["noise"]["rgb"], ds / source["rgb"])) << agent["noise"]["rgb"];
      }
      for (const char* modality : {"segmentation", "depth_encoded", "pose"})
        EXPECT_EQ(read_file(ds / agent["noise"][modality]), read_file(ds / source[modality])) << modality;
      const size_t link = agent["link"];
      if (link != agent["index"]) {
        EXPECT_EQ(agents[link]["holds"], agent["index"]);
      }
    }
  }
  EXPECT_GT(degraded, 0);
  EXPECT_EQ(copies, degraded);  // each degraded agent's clean view is held by exactly one other
}

TEST(NoiseRoot, SrmsSupporterHoldsTheTargetsCleanImage) { expect_noise_root_follows_the_labels("srms"); }
TEST(NoiseRoot, MrmsSupportersHoldTheDegradedAgentsCleanImages) {
  expect_noise_root_follows_the_labels("mrms");
}

TEST(NoiseRoot, MrmpsDegradesWithoutCopiesAndLinksToTheBestOverlap) {
  TempDir dir;
  test::generate(dir / "ds", {"--preset", "ci", "--case", "mrmps"});
  const fs::path ds = dir / "ds";
  const auto frames = test::read_frames(ds);
  const auto lines = read_lines(ds / "airsim-mrmps-noise-data" / "gt_mimo_communicate.txt");
  ASSERT_EQ(lines.size(), frames.size());
  int degraded = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    const auto& overlap = frames[f]["overlap"];
    std::string flags, links;
    for (const auto& agent : frames[f]["agents"]) {
      const size_t a = agent["index"];
      EXPECT_EQ(overlap[a][a], 1.0);
      const int best = agent["best_supporter"];
      for (size_t j = 0; j < overlap.size(); ++j)
        if (j != a) {
          EXPECT_LE(overlap[a][j].get<double>(), overlap[a][static_cast<size_t>(best)].get<double>());
        }
      EXPECT_EQ(agent["holds"], a);
      const bool is_degraded = agent["degraded"];
      degraded += is_degraded;
      if (!is_degraded) {
        EXPECT_TRUE(same_pixels(ds / agent["noise"]["rgb"], ds / agent["rgb"]));
      }
      flags += (flags.empty() ? "" : ", ") + std::to_string(is_degraded);
      links += (links.empty() ? "" : ", ") + std::to_string(is_degraded ? best : static_cast<int>(a));
    }
    EXPECT_EQ(lines[f].substr(0, lines[f].find(" airsim-")), "(" + flags + ") (" + links + ")");
  }
  EXPECT_GT(degraded, 0);
}

TEST(NoiseRoot, LabelFilesOfBothRootsMatchFramesJsonl) {
  TempDir dir;
  test::generate(dir / "ds", {"--preset", "ci", "--case", "srms"});
  const fs::path ds = dir / "ds";
  const auto frames = test::read_frames(ds);
  const auto clean = read_lines(ds / "airsim-srms-data" / "gt_when_to_communicate.txt");
  const auto noise = read_lines(ds / "airsim-srms-noise-data" / "gt_when_to_communicate.txt");
  ASSERT_EQ(clean.size(), frames.size());
  ASSERT_EQ(noise.size(), frames.size());
  const std::regex line(
      R"((\d+) (-?\d) (airsim-srms(-noise)?-data/scene/async_rotate_fog_000_clear/\S+/target/\d{6}))");
  for (size_t f = 0; f < frames.size(); ++f) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(clean[f], m, line)) << clean[f];
    EXPECT_EQ(m[2], "-1");
    ASSERT_TRUE(std::regex_match(noise[f], m, line)) << noise[f];
    EXPECT_EQ(std::stoi(m[1]), static_cast<int>(f));
    EXPECT_EQ(std::stoi(m[2]), frames[f]["srms_label"].get<int>());
    EXPECT_TRUE(m[4].matched);
    const std::string path = m[3];
    EXPECT_TRUE(fs::exists(ds / (path + ".png"))) << path;
  }
}

TEST(NoiseRoot, DegradationsAreTheConfiguredMixAndDependOnTheSeedOnly) {
  TempDir dir;
  const fs::path config = dir / "blur.yaml";
  std::ofstream(config) << "degradation:\n  fraction: 1\n  options:\n    - {name: blur, severity: 0.5}\n";
  test::generate(dir / "a",
                 {"--preset", "ci", "--case", "mrms", "--config", config.string(), "--threads", "1"});
  test::generate(dir / "b",
                 {"--preset", "ci", "--case", "mrms", "--config", config.string(), "--threads", "2"});
  test::expect_same_tree(dir / "a", dir / "b");
  for (const nlohmann::json& frame : test::read_frames(dir / "a")) {
    int degraded = 0;
    for (const auto& agent : frame["agents"])
      if (agent["degraded"]) {
        ++degraded;
        EXPECT_EQ(agent["degradation"]["name"], "blur");
        EXPECT_EQ(agent["degradation"]["severity"], 0.5);
      }
    EXPECT_EQ(degraded, 3);  // fraction 1: half the swarm
  }
}

}  // namespace
}  // namespace mapsim
