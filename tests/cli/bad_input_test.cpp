// Every bad input of docs/reliability.md, one CTest case each: the user sees one line on stderr that
// names the flag, file or key at fault, the exit status is non-zero (not a signal), and the output
// folder holds nothing new.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "test_support.hpp"

namespace mapsim {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

struct BadInput {
  const char* name;     // the test's name, and its row in docs/reliability.md
  // Writes the case's input files under `dir` and returns mapsim's arguments; output goes to dir/out.
  std::function<std::vector<std::string>(const fs::path& dir)> setup;
  std::vector<const char*> message;  // substrings of the one-line message ("{dir}" = the test folder)
};

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string example(const std::string& name) { return (test::source_dir() / name).string(); }
const std::string kCity = "scenes/examples/ci_city.yaml";

std::vector<std::string> render_args(const fs::path& dir, const std::string& scene) {
  return {"render", "--scene", scene, "--eye", "0,-60,40", "--look-at", "0,0,0", "--width", "32", "--height", "24",
          "--out", (dir / "out").string()};
}
std::vector<std::string> generate_args(const fs::path& dir, const std::string& config_text) {
  write(dir / "bad.yaml", config_text);
  return {"generate", "--preset", "ci", "--config", (dir / "bad.yaml").string(), "--quiet", "--out",
          (dir / "out").string()};
}
std::vector<std::string> scene_args(const fs::path& dir, const std::string& file, const std::string& text) {
  write(dir / file, text);
  return render_args(dir, (dir / file).string());
}

const BadInput kCases[] = {
    // Flags
    {"NoSubcommand", [](const fs::path&) { return std::vector<std::string>{}; }, {"subcommand"}},
    {"UnknownFlag", [](const fs::path& d) { auto a = render_args(d, example(kCity)); a.push_back("--bogus"); return a; },
     {"--bogus"}},
    {"ZeroImageWidth",
     [](const fs::path& d) { auto a = render_args(d, example(kCity)); a[8] = "0"; return a; }, {"--width"}},
    {"EyeWithTwoNumbers",
     [](const fs::path& d) { auto a = render_args(d, example(kCity)); a[4] = "1,2"; return a; }, {"--eye", "three"}},
    {"EyeEqualsLookAt",
     [](const fs::path& d) { auto a = render_args(d, example(kCity)); a[4] = "0,0,0"; return a; }, {"camera"}},
    {"UnknownBackend",
     [](const fs::path& d) { auto a = render_args(d, example(kCity)); a.insert(a.end(), {"--backend", "vulkan"}); return a; },
     {"vulkan"}},
    {"NegativeFov",
     [](const fs::path& d) { auto a = render_args(d, example(kCity)); a.insert(a.end(), {"--fov", "-5"}); return a; },
     {"--fov"}},
    {"GenerateWithoutConfigOrPreset",
     [](const fs::path& d) { return std::vector<std::string>{"generate", "--out", (d / "out").string()}; },
     {"--config", "--preset"}},
    {"UnknownGeneratePreset",
     [](const fs::path& d) { return std::vector<std::string>{"generate", "--preset", "huge", "--out", (d / "out").string()}; },
     {"--preset huge", "ci"}},
    {"UnknownCase",
     [](const fs::path& d) {
       return std::vector<std::string>{"generate", "--preset", "ci", "--case", "nope", "--out", (d / "out").string()};
     },
     {"--case nope", "mrms", "shapes"}},
    {"ShardBeyondCount",
     [](const fs::path& d) {
       return std::vector<std::string>{"generate", "--preset", "ci", "--shard", "3/2", "--out", (d / "out").string()};
     },
     {"--shard 3/2"}},
    {"ShardNotANumber",
     [](const fs::path& d) {
       return std::vector<std::string>{"generate", "--preset", "ci", "--shard", "a/b", "--out", (d / "out").string()};
     },
     {"--shard a/b"}},
    {"CompareMissingFolder",
     [](const fs::path& d) { return std::vector<std::string>{"compare", (d / "a").string(), (d / "b").string()}; },
     {"{dir}/a"}},
    {"StatsOfAFolderThatIsNoDataset",
     [](const fs::path& d) {
       write(d / "x" / "notes.txt", "hello");
       return std::vector<std::string>{"stats", (d / "x").string()};
     },
     {"{dir}/x", "frames.jsonl"}},
    // Generation config files
    {"ConfigUnknownKey", [](const fs::path& d) { return generate_args(d, "camera:\n  widht: 64\n"); },
     {"{dir}/bad.yaml", "camera.widht"}},
    {"ConfigValueOutOfRange", [](const fs::path& d) { return generate_args(d, "camera:\n  width: 0\n"); },
     {"{dir}/bad.yaml", "camera.width"}},
    {"ConfigWrongType", [](const fs::path& d) { return generate_args(d, "camera:\n  width: abc\n"); },
     {"{dir}/bad.yaml", "camera.width", "integer"}},
    {"ConfigNotYaml", [](const fs::path& d) { return generate_args(d, "camera: [1, 2\n"); },
     {"{dir}/bad.yaml", "line 2"}},
    {"ConfigTopLevelIsAList", [](const fs::path& d) { return generate_args(d, "- 1\n- 2\n"); }, {"{dir}/bad.yaml"}},
    {"ConfigUnknownDegradation",
     [](const fs::path& d) { return generate_args(d, "degradation:\n  options:\n    - {name: rain}\n"); },
     {"{dir}/bad.yaml", "name", "rain", "gaussian_noise"}},
    {"ConfigDegradationSeverityAboveOne",
     [](const fs::path& d) { return generate_args(d, "degradation:\n  options:\n    - {name: blur, severity: 2}\n"); },
     {"{dir}/bad.yaml", "severity"}},
    {"ConfigDegradedFractionNegative",
     [](const fs::path& d) { return generate_args(d, "degradation:\n  fraction: -0.5\n"); },
     {"{dir}/bad.yaml", "degradation.fraction"}},
    {"ConfigUnknownShapeClass",
     [](const fs::path& d) {
       auto a = generate_args(d, "shapes:\n  classes: [airplane, dragon, car]\n");
       a.insert(a.end(), {"--case", "shapes"});
       return a;
     },
     {"dragon"}},
    {"ConfigMissingGraphFile", [](const fs::path& d) { return generate_args(d, "world:\n  graph: roads.json\n"); },
     {"{dir}/roads.json"}},
    {"ConfigMissingSceneFile", [](const fs::path& d) { return generate_args(d, "world:\n  scene: city.glb\n"); },
     {"{dir}/city.glb"}},
    // Scene files and meshes
    {"SceneFileMissing", [](const fs::path& d) { return render_args(d, (d / "nope.yaml").string()); }, {"{dir}/nope.yaml"}},
    {"SceneFileEmpty", [](const fs::path& d) { return scene_args(d, "empty.yaml", ""); }, {"{dir}/empty.yaml"}},
    {"SceneUnknownKey", [](const fs::path& d) { return scene_args(d, "s.yaml", "sun:\n  intensty: 3\n"); },
     {"{dir}/s.yaml", "sun.intensty"}},
    {"SceneMeshMissing",
     [](const fs::path& d) { return scene_args(d, "s.yaml", "meshes:\n  - path: gone.obj\n"); },
     {"{dir}/gone.obj"}},
    {"MeshCorrupt", [](const fs::path& d) { return scene_args(d, "bad.obj", "garbage \x01\x02 not a mesh\n"); },
     {"{dir}/bad.obj"}},
    {"MeshEmpty", [](const fs::path& d) { return scene_args(d, "empty.obj", ""); }, {"{dir}/empty.obj"}},
    {"MeshNanVertex",
     [](const fs::path& d) { return scene_args(d, "nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); },
     {"{dir}/nan.obj"}},
    {"MeshInfiniteVertex",
     [](const fs::path& d) { return scene_args(d, "inf.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); },
     {"{dir}/inf.obj"}},
    {"MeshIsAnImage",
     [](const fs::path& d) { return scene_args(d, "picture.glb", std::string("\x89PNG\r\n\x1a\n", 8) + "IHDR"); },
     {"{dir}/picture.glb"}},
    {"OffWithTruncatedFaces",
     [](const fs::path& d) { return scene_args(d, "cut.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n"); },
     {"{dir}/cut.off"}},
    // Road graphs and the city
    {"GraphNotJson",
     [](const fs::path& d) {
       write(d / "g.json", "{\"edges\": [");
       return std::vector<std::string>{"city", "--graph", (d / "g.json").string(), "--out", (d / "out" / "c.glb").string()};
     },
     {"{dir}/g.json", "JSON"}},
    {"GraphEdgeWithoutEnd",
     [](const fs::path& d) {
       write(d / "g.json", R"({"edges": [{"from": [0, 0]}]})");
       return std::vector<std::string>{"city", "--graph", (d / "g.json").string(), "--out", (d / "out" / "c.glb").string()};
     },
     {"{dir}/g.json"}},
    {"CityUnsupportedFormat",
     [](const fs::path& d) { return std::vector<std::string>{"city", "--out", (d / "out" / "c.ply").string()}; },
     {"c.ply"}},
    // Datasets
    {"GenerateIntoAForeignFolder",
     [](const fs::path& d) {
       write(d / "out" / "thesis.tex", "precious");
       return std::vector<std::string>{"generate", "--preset", "ci", "--quiet", "--out", (d / "out").string()};
     },
     {"{dir}/out", "not a MAPSim dataset", "--force"}},
    {"ForceDoesNotOverwriteAForeignMetaJson",
     [](const fs::path& d) {
       write(d / "out" / "meta.json", "{\"mine\": true}");
       return std::vector<std::string>{"generate", "--preset", "ci", "--quiet", "--force", "--out", (d / "out").string()};
     },
     {"{dir}/out", "meta.json", "not a MAPSim dataset's"}},
    {"PreviewOfACorruptFramesJsonl",
     [](const fs::path& d) {
       write(d / "ds" / "meta.json", "{}");
       write(d / "ds" / "frames.jsonl", "not json\n");
       return std::vector<std::string>{"preview", (d / "ds").string(), "--frame", "0", "--out",
                                       (d / "out" / "p.png").string()};
     },
     {"{dir}/ds/frames.jsonl:1"}},
};

// gtest prints a parameter in test listings (and so in CTest's names): the case's name, not its bytes.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class BadInputTest : public testing::TestWithParam<BadInput> {};

std::string replace_dir(std::string text, const fs::path& dir) {
  const std::string key = "{dir}";
  if (const size_t at = text.find(key); at != std::string::npos) text.replace(at, key.size(), dir.string());
  return text;
}

TEST_P(BadInputTest, OneLineNamingTheCulpritNonZeroExitNothingWritten) {
  const BadInput& c = GetParam();
  TempDir dir;
  const std::vector<std::string> args = c.setup(dir.path());
  const std::vector<std::string> before = test::list_files(dir.path());
  const test::RunResult result = test::run_mapsim(args);
  RecordProperty("message", result.err);  // docs/reliability.md's table is made from these
  EXPECT_EQ(result.signal, 0) << result.err;
  EXPECT_GT(result.exit_code, 0) << result.out;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  for (const char* part : c.message) EXPECT_NE(result.err.find(replace_dir(part, dir.path())), std::string::npos)
      << "expected '" << replace_dir(part, dir.path()) << "' in: " << result.err;
  EXPECT_EQ(test::list_files(dir.path()), before) << "files were written";
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<BadInput>& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace mapsim
