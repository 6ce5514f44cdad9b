// The generate config: presets, the example file, strict keys, resolution of the case's formation.
#include "mapsim/generator/config.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <map>
#include <set>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/generator/cases.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

using test::error_of;
using test::TempDir;

fs::path write_yaml(const TempDir& dir, const std::string& text) {
  const fs::path path = dir / "config.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(GenerateConfig, ExampleConfigLoadsAndResolves) {
  GenerateConfig config = preset_config("paper");
  apply_config_file(config, test::source_dir() / "generator/examples/generate.yaml");
  resolve_config(config);
  EXPECT_EQ(config.width, 128);
  EXPECT_EQ(config.graph, "grid");
  ASSERT_EQ(config.agents.size(), 5u);
  EXPECT_DOUBLE_EQ(config.agents[1].across_m, 10);
  EXPECT_DOUBLE_EQ(config.agents[1].yaw_rate_dps, -6);
}

// The leaves of a config's JSON by dotted path; an array is one leaf.
void flatten(const nlohmann::json& j, const std::string& prefix, std::map<std::string, nlohmann::json>& out) {
  if (!j.is_object()) {
    out[prefix] = j;
    return;
  }
  for (const auto& [key, value] : j.items()) flatten(value, prefix.empty() ? key : prefix + "." + key, out);
}

// generate.yaml shows every key, and marks "(paper: X)" exactly the values that are not the paper preset's.
TEST(GenerateConfig, ExampleConfigHasEveryKeyAndMarksWhatIsNotThePapers) {
  const fs::path example = test::source_dir() / "generator/examples/generate.yaml";
  GenerateConfig paper = preset_config("paper"), file = preset_config("paper");
  apply_config_file(file, example);
  resolve_config(paper);
  resolve_config(file);
  std::map<std::string, nlohmann::json> papers, files;
  flatten(config_to_json(paper), "", papers);
  flatten(config_to_json(file), "", files);
  std::set<std::string> differing, marked, shown;
  for (const auto& [path, value] : files) {
    const std::string leaf = path.substr(path.rfind('.') + 1);
    if (value != papers.at(path)) differing.insert(leaf);
  }
  std::ifstream in(example);
  for (std::string line; std::getline(in, line);) {
    const size_t colon = line.find(':'), start = line.find_first_not_of(' ');
    if (line.starts_with('#') || colon == std::string::npos || line[start] == '-') continue;
    const std::string key = line.substr(start, colon - start);
    shown.insert(key);
    if (line.find("(paper: ") != std::string::npos) marked.insert(key);
  }
  EXPECT_EQ(marked, differing);
  for (const auto& [path, value] : files) {
    const std::string leaf = path.substr(path.rfind('.') + 1);
    EXPECT_TRUE(shown.contains(leaf)) << path << " is not in generate.yaml";
  }
}

TEST(GenerateConfig, PresetsGiveTheirSizes) {
  EXPECT_LE(preset_config("ci").width, 128);
  EXPECT_EQ(preset_config("cpu").width, 128);
  EXPECT_EQ(preset_config("cpu").max_edges, 0);
  const GenerateConfig paper = preset_config("paper");
  EXPECT_EQ(paper.width, 512);
  EXPECT_EQ(paper.graph, "reference");
  EXPECT_EQ(paper.max_edges, 0);
  EXPECT_NE(error_of([] { preset_config("huge"); }).find("ci, cpu, paper"), std::string::npos);
}

TEST(GenerateConfig, EveryCaseResolvesToItsCameraCount) {
  for (const std::string& name : swarm_case_names()) {
    GenerateConfig config;
    config.case_name = name;
    resolve_config(config);
    EXPECT_EQ(config.agents.size(), swarm_case(name).info().cameras.size()) << name;
  }
  EXPECT_EQ(swarm_case("mrms").info().cameras.size(), 6u);
  EXPECT_EQ(swarm_case("srms").info().cameras.front(), "target");
}

TEST(GenerateConfig, UnknownKeyIsAnErrorNamingFileAndKey) {
  TempDir dir;
  const fs::path path = write_yaml(dir, "camera:\n  widht: 64\n");
  GenerateConfig config;
  const std::string message = error_of([&] { apply_config_file(config, path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("camera.widht"), std::string::npos) << message;
}

TEST(GenerateConfig, MisspelledTopLevelKeyListsEverySectionDegradationToo) {
  TempDir dir;
  const fs::path path = write_yaml(dir, "degredation:\n  fraction: 0.5\n");
  GenerateConfig config;
  const std::string message = error_of([&] { apply_config_file(config, path); });
  EXPECT_NE(message.find("degredation: unknown key"), std::string::npos) << message;
  EXPECT_NE(message.find(", degradation,"), std::string::npos) << message;
}

TEST(GenerateConfig, OutOfRangeValueNamesTheKey) {
  TempDir dir;
  GenerateConfig config;
  EXPECT_NE(error_of([&] {
              apply_config_file(config, write_yaml(dir, "sim:\n  capture_every: 0\n"));
            }).find("sim.capture_every"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              apply_config_file(config, write_yaml(dir, "camera:\n  width: -3\n"));
            }).find("camera.width"),
            std::string::npos);
}

// Found by tests/fuzz/config_fuzz: a huge grid count was cast to int (UB under UBSan).
TEST(GenerateConfig, HugeGridCountIsAnErrorNamingTheKey) {
  TempDir dir;
  GenerateConfig config;
  for (const char* grid : {"[1e300, 2, 80]", "[3, .inf, 80]", "[1, 2, 80]"})
    EXPECT_NE(error_of([&] {
                apply_config_file(config, write_yaml(dir, fmt::format("world:\n  grid: {}\n", grid)));
              }).find("world.grid"),
              std::string::npos)
        << grid;
}

// Found by tests/fuzz/config_fuzz: a scene name longer than the system allows threw filesystem_error.
TEST(GenerateConfig, OverlongSceneNameIsKeptForTheReaderToName) {
  TempDir dir;
  GenerateConfig config;
  const std::string name(5000, 's');
  apply_config_file(config, write_yaml(dir, "world:\n  scene: " + name + "\n"));
  EXPECT_NE(config.scene.find(name), std::string::npos);
}

TEST(GenerateConfig, FormationOfTheWrongSizeIsAnError) {
  TempDir dir;
  GenerateConfig config;
  apply_config_file(config, write_yaml(dir, "case: mrms\nswarm:\n  agents:\n    - {offset_m: [0, 0]}\n"));
  const std::string message = error_of([&] { resolve_config(config); });
  EXPECT_NE(message.find("swarm.agents"), std::string::npos) << message;
  EXPECT_NE(message.find("6"), std::string::npos) << message;
}

TEST(GenerateConfig, ResolvedConfigIsWrittenWithTheFileKeys) {
  GenerateConfig config = preset_config("ci");
  resolve_config(config);
  const nlohmann::json json = config_to_json(config);
  EXPECT_EQ(json["camera"]["width"], config.width);
  EXPECT_EQ(json["swarm"]["agents"].size(), 5u);
  EXPECT_EQ(json["seed"], config.seed);
}

}  // namespace
}  // namespace mapsim
