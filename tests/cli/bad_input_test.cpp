// Every bad input of docs/reliability.md, one CTest case each: the user sees one line on stderr that
// names the flag, file or key at fault, the exit status is non-zero (not a signal), and the output
// folder holds nothing new.
#include "bad_input.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mapsim {
namespace {

namespace fs = std::filesystem;

using test::BadInput;
using test::write;

std::string example(const std::string& name) { return (test::source_dir() / name).string(); }
const std::string kCity = "scenes/examples/ci_city.yaml";

std::vector<std::string> render_args(const fs::path& dir, const std::string& scene) {
  return {"render",  "--scene", scene,      "--eye", "0,-60,40", "--look-at",           "0,0,0",
          "--width", "32",      "--height", "24",    "--out",    (dir / "out").string()};
}
std::vector<std::string> cameras_args(const fs::path& dir, const std::string& cameras_text) {
  write(dir / "cams.txt", cameras_text);
  return {"render", "--scene",  example(kCity), "--cameras", (dir / "cams.txt").string(), "--width",
          "32",     "--height", "24",           "--out",     (dir / "out").string()};
}
std::vector<std::string> generate_args(const fs::path& dir, const std::string& config_text) {
  write(dir / "bad.yaml", config_text);
  return {"generate",
          "--preset",
          "ci",
          "--config",
          (dir / "bad.yaml").string(),
          "--quiet",
          "--out",
          (dir / "out").string()};
}
std::vector<std::string> scene_args(const fs::path& dir, const std::string& file, const std::string& text) {
  write(dir / file, text);
  return render_args(dir, (dir / file).string());
}

const BadInput kCases[] = {
    // Flags
    {"NoSubcommand", [](const fs::path&) { return std::vector<std::string>{}; }, {"subcommand"}},
    {"UnknownFlag",
     [](const fs::path& d) {
       auto a = render_args(d, example(kCity));
       a.push_back("--bogus");
       return a;
     },
     {"--bogus"}},
    {"ZeroImageWidth",
     [](const fs::path& d) {
       auto a = render_args(d, example(kCity));
       a[8] = "0";
       return a;
     },
     {"--width"}},
    {"EyeWithTwoNumbers",
     [](const fs::path& d) {
       auto a = render_args(d, example(kCity));
       a[4] = "1,2";
       return a;
     },
     {"--eye", "three"}},
    {"EyeEqualsLookAt",
     [](const fs::path& d) {
       auto a = render_args(d, example(kCity));
       a[4] = "0,0,0";
       return a;
     },
     {"camera"}},
    {"UnknownBackend",
     [](const fs::path& d) {
       auto a = render_args(d, example(kCity));
       a.insert(a.end(), {"--backend", "vulkan"});
       return a;
     },
     {"vulkan"}},
    {"NegativeFov",
     [](const fs::path& d) {
       auto a = render_args(d, example(kCity));
       a.insert(a.end(), {"--fov", "-5"});
       return a;
     },
     {"--fov"}},
    {"GenerateWithoutConfigOrPreset",
     [](const fs::path& d) {
       return std::vector<std::string>{"generate", "--out", (d / "out").string()};
     },
     {"--config", "--preset"}},
    {"UnknownGeneratePreset",
     [](const fs::path& d) {
       return std::vector<std::string>{"generate", "--preset", "huge", "--out", (d / "out").string()};
     },
     {"--preset huge", "ci"}},
    {"UnknownCase",
     [](const fs::path& d) {
       return std::vector<std::string>{"generate", "--preset",          "ci", "--case", "nope",
                                       "--out",    (d / "out").string()};
     },
     {"--case nope", "mrms", "shapes"}},
    {"ShardBeyondCount",
     [](const fs::path& d) {
       return std::vector<std::string>{"generate", "--preset",          "ci", "--shard", "3/2",
                                       "--out",    (d / "out").string()};
     },
     {"--shard 3/2"}},
    {"ShardNotANumber",
     [](const fs::path& d) {
       return std::vector<std::string>{"generate", "--preset",          "ci", "--shard", "a/b",
                                       "--out",    (d / "out").string()};
     },
     {"--shard a/b"}},
    {"CompareMissingFolder",
     [](const fs::path& d) {
       return std::vector<std::string>{"compare", (d / "a").string(), (d / "b").string()};
     },
     {"{dir}/a"}},
    {"CompareCameraWidthNotAnInteger",
     [](const fs::path& d) {
       const std::string identity = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";
       for (const char* name : {"a", "b"})
         write(d / name / "camera.json",
               R"({"width": 1e300, "height": 24, "K": [[20,0,16],[0,20,12],[0,0,1]],)"
               R"( "world_from_camera": )" +
                   identity + "}");
       return std::vector<std::string>{"compare", (d / "a").string(), (d / "b").string()};
     },
     {"{dir}/a/camera.json", "'width'"}},
    {"StatsOfAFolderThatIsNoDataset",
     [](const fs::path& d) {
       write(d / "x" / "notes.txt", "hello");
       return std::vector<std::string>{"stats", (d / "x").string()};
     },
     {"{dir}/x", "frames.jsonl"}},
    // Generation config files
    {"ConfigUnknownKey",
     [](const fs::path& d) { return generate_args(d, "camera:\n  widht: 64\n"); },
     {"{dir}/bad.yaml", "camera.widht"}},
    {"ConfigValueOutOfRange",
     [](const fs::path& d) { return generate_args(d, "camera:\n  width: 0\n"); },
     {"{dir}/bad.yaml", "camera.width"}},
    {"ConfigWrongType",
     [](const fs::path& d) { return generate_args(d, "camera:\n  width: abc\n"); },
     {"{dir}/bad.yaml", "camera.width", "integer"}},
    {"ConfigNotYaml",
     [](const fs::path& d) { return generate_args(d, "camera: [1, 2\n"); },
     {"{dir}/bad.yaml", "line 2"}},
    {"ConfigTopLevelIsAList",
     [](const fs::path& d) { return generate_args(d, "- 1\n- 2\n"); },
     {"{dir}/bad.yaml"}},
    {"ConfigUnknownDegradation",
     [](const fs::path& d) { return generate_args(d, "degradation:\n  options:\n    - {name: rain}\n"); },
     {"{dir}/bad.yaml", "name", "rain", "gaussian_noise"}},
    {"ConfigDegradationSeverityAboveOne",
     [](const fs::path& d) {
       return generate_args(d, "degradation:\n  options:\n    - {name: blur, severity: 2}\n");
     },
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
    {"ConfigMissingGraphFile",
     [](const fs::path& d) { return generate_args(d, "world:\n  graph: roads.json\n"); },
     {"{dir}/roads.json"}},
    {"ConfigMissingSceneFile",
     [](const fs::path& d) { return generate_args(d, "world:\n  scene: city.glb\n"); },
     {"{dir}/city.glb"}},
    // Scene files and meshes
    {"SceneFileMissing",
     [](const fs::path& d) { return render_args(d, (d / "nope.yaml").string()); },
     {"{dir}/nope.yaml"}},
    {"SceneFileEmpty",
     [](const fs::path& d) { return scene_args(d, "empty.yaml", ""); },
     {"{dir}/empty.yaml"}},
    {"SceneUnknownKey",
     [](const fs::path& d) { return scene_args(d, "s.yaml", "sun:\n  intensty: 3\n"); },
     {"{dir}/s.yaml", "sun.intensty"}},
    {"SceneMeshMissing",
     [](const fs::path& d) { return scene_args(d, "s.yaml", "meshes:\n  - path: gone.obj\n"); },
     {"{dir}/gone.obj"}},
    {"MeshCorrupt",
     [](const fs::path& d) { return scene_args(d, "bad.obj", "garbage \x01\x02 not a mesh\n"); },
     {"{dir}/bad.obj"}},
    {"MeshEmpty", [](const fs::path& d) { return scene_args(d, "empty.obj", ""); }, {"{dir}/empty.obj"}},
    {"MeshNanVertex",
     [](const fs::path& d) { return scene_args(d, "nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); },
     {"{dir}/nan.obj"}},
    {"MeshInfiniteVertex",
     [](const fs::path& d) { return scene_args(d, "inf.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); },
     {"{dir}/inf.obj"}},
    {"MeshIsAnImage",
     [](const fs::path& d) {
       return scene_args(d, "picture.glb", std::string("\x89PNG\r\n\x1a\n", 8) + "IHDR");
     },
     {"{dir}/picture.glb"}},
    {"OffWithTruncatedFaces",
     [](const fs::path& d) {
       return scene_args(d, "cut.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n");
     },
     {"{dir}/cut.off"}},
    {"OffFaceNamesAVertexThatDoesNotExist",
     [](const fs::path& d) { return scene_args(d, "bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"); },
     {"{dir}/bad.off", "out of range"}},
    {"MeshGivenAsTheSceneMissing",
     [](const fs::path& d) { return render_args(d, (d / "nothing.obj").string()); },
     {"{dir}/nothing.obj"}},
    {"GlbWithAGarbledHeader",
     [](const fs::path& d) {
       using namespace std::string_literals;
       return scene_args(d, "bad.glb", "glTF\x02\x00\x00\x00\xff\xff\x00\x00garbage"s);
     },
     {"{dir}/bad.glb"}},
    {"TextFileNamedPly",
     [](const fs::path& d) { return scene_args(d, "bad.ply", "this is not a mesh\n"); },
     {"{dir}/bad.ply"}},
    {"JsonThatIsNoMesh",
     [](const fs::path& d) { return scene_args(d, "bad.json", "{\"a\": 1}\n"); },
     {"{dir}/bad.json"}},
    // Output paths
    {"ZeroImageHeight",
     [](const fs::path& d) {
       auto a = render_args(d, example(kCity));
       a[10] = "0";
       return a;
     },
     {"--height"}},
    {"OutputUnderAFile",
     [](const fs::path& d) {
       write(d / "notes.txt", "x");
       auto a = render_args(d, example(kCity));
       a.back() = (d / "notes.txt" / "out").string();
       return a;
     },
     {"{dir}/notes.txt"}},
    {"RenderIntoANonEmptyFolder",
     [](const fs::path& d) {
       write(d / "out" / "thesis.tex", "precious");
       return render_args(d, example(kCity));
     },
     {"{dir}/out", "not empty", "--force"}},
    {"RenderForcedOverAPreviousRender",
     [](const fs::path& d) {
       write(d / "out" / "camera.json", "{}");
       auto a = render_args(d, example(kCity));
       a.push_back("--force");
       return a;
     },
     {"{dir}/out/camera.json exists", "never over one"}},
    {"OutputInProc",
     [](const fs::path& d) {
       auto a = render_args(d, example(kCity));
       a.back() = "/proc/mapsim/out";
       return a;
     },
     {"/proc/mapsim/out"}},
    {"CamerasLineOfFiveNumbers",
     [](const fs::path& d) { return cameras_args(d, "# eye, look-at\n0 -60 40 0 0 0\n0 -60 40 0 0\n"); },
     {"{dir}/cams.txt:3", "six numbers"}},
    {"CamerasWordNotANumber",
     [](const fs::path& d) { return cameras_args(d, "0 -60 forty 0 0 0\n"); },
     {"{dir}/cams.txt:1", "'forty'"}},
    {"CamerasEyeOnItsLookAt",
     [](const fs::path& d) { return cameras_args(d, "0 -60 40 0 0 0\n5 5 5 5 5 5\n"); },
     {"{dir}/cams.txt:2", "look-at"}},
    {"CamerasFileWithoutCameras",
     [](const fs::path& d) { return cameras_args(d, "# none yet\n\n"); },
     {"{dir}/cams.txt", "no cameras"}},
    {"CamerasForcedOverAPreviousRender",
     [](const fs::path& d) {
       write(d / "out" / "0001" / "rgb.png", "x");
       auto a = cameras_args(d, "0 -60 40 0 0 0\n0 60 40 0 0 0\n");
       a.push_back("--force");
       return a;
     },
     {"{dir}/out/0001/rgb.png exists"}},
    // Road graphs and the city
    {"GraphNotJson",
     [](const fs::path& d) {
       write(d / "g.json", "{\"edges\": [");
       return std::vector<std::string>{"city", "--graph", (d / "g.json").string(), "--out",
                                       (d / "out" / "c.glb").string()};
     },
     {"{dir}/g.json", "JSON"}},
    {"GraphEdgeWithoutEnd",
     [](const fs::path& d) {
       write(d / "g.json", R"({"edges": [{"from": [0, 0]}]})");
       return std::vector<std::string>{"city", "--graph", (d / "g.json").string(), "--out",
                                       (d / "out" / "c.glb").string()};
     },
     {"{dir}/g.json"}},
    {"CityUnsupportedFormat",
     [](const fs::path& d) {
       return std::vector<std::string>{"city", "--out", (d / "out" / "c.ply").string()};
     },
     {"c.ply"}},
    // Datasets
    {"GenerateIntoAForeignFolder",
     [](const fs::path& d) {
       write(d / "out" / "thesis.tex", "precious");
       return std::vector<std::string>{"generate", "--preset", "ci",
                                       "--quiet",  "--out",    (d / "out").string()};
     },
     {"{dir}/out", "not a MAPSim dataset", "--force"}},
    {"ForceDoesNotOverwriteAForeignMetaJson",
     [](const fs::path& d) {
       write(d / "out" / "meta.json", "{\"mine\": true}");
       return std::vector<std::string>{"generate", "--preset",          "ci", "--quiet", "--force",
                                       "--out",    (d / "out").string()};
     },
     {"{dir}/out", "meta.json", "not a MAPSim dataset's"}},
    {"CompareAPngLargerThanTheLimit",
     [](const fs::path& d) {
       for (const char* folder : {"a", "b"}) {
         auto args = render_args(d, example(kCity));
         args.back() = (d / folder).string();
         if (test::run_mapsim(args).exit_code != 0) throw std::runtime_error("render failed");
       }
       // A PNG header of 40000 x 40000 RGBA16 (12.8 GB): refused before its pixels are allocated.
       fs::copy_file(test::source_dir() / "tests/fuzz/corpus/image/huge_header.png", d / "a" / "rgb.png",
                     fs::copy_options::overwrite_existing);
       return std::vector<std::string>{"compare", (d / "a").string(), (d / "b").string()};
     },
     {"{dir}/a/rgb.png", "not a readable PNG image"}},
    {"PreviewOfACorruptFramesJsonl",
     [](const fs::path& d) {
       write(d / "ds" / "meta.json", "{}");
       write(d / "ds" / "frames.jsonl", "not json\n");
       return std::vector<std::string>{"preview", (d / "ds").string(),           "--frame", "0",
                                       "--out",   (d / "out" / "p.png").string()};
     },
     {"{dir}/ds/frames.jsonl:1"}},
};

class BadInputTest : public testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, OneLineNamingTheCulpritNonZeroExitNothingWritten) {
  test::expect_refused_cleanly(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, testing::ValuesIn(kCases), test::bad_input_name);

}  // namespace
}  // namespace mapsim
