// mapsim bench's bad inputs (docs/reliability.md), one CTest case each: one line on stderr naming the
// flag, file or key at fault, a non-zero exit, and nothing written (no file or folder appears or changes).
// Bad checkpoints, found only once a method starts, are BenchCli cases in train_test.cpp.
#include "bad_input.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "bench_fixtures.hpp"
#include "mapsim/common/io.hpp"
#include "test_support.hpp"

namespace mapsim::bench {
namespace {

namespace fs = std::filesystem;
using mapsim::test::BadInput;
using mapsim::test::write;

// A tiny MRMS dataset at dir/data, a 2-step config at dir/bench.yaml, the run going to dir/run.
std::vector<std::string> bench_args(const fs::path& dir, const std::string& methods = "nocom") {
  test::write_fixture(dir / "data", {.frames = 10});
  write(dir / "bench.yaml", "iterations: 2\neval_every: 2\n");
  return {"bench",
          "--data",
          (dir / "data").string(),
          "--split",
          "mrms",
          "--methods",
          methods,
          "--preset",
          "smoke",
          "--config",
          (dir / "bench.yaml").string(),
          "--out",
          (dir / "run").string(),
          "--threads",
          "1",
          "--quiet"};
}
std::vector<std::string> with_config(const fs::path& dir, const std::string& text) {
  auto a = bench_args(dir);
  write(dir / "bench.yaml", text);
  return a;
}
std::vector<std::string> with_flag(const fs::path& dir, const std::string& flag, const std::string& value) {
  auto a = bench_args(dir);
  const auto at = std::find(a.begin(), a.end(), flag);
  if (at == a.end())
    a.insert(a.end(), {flag, value});
  else
    *(at + 1) = value;
  return a;
}
// A dataset of `case_name` whose first frames.jsonl record (or, with `file` = "meta.json", its meta.json)
// is changed by `edit`.
std::vector<std::string> with_record(const fs::path& dir, const std::string& case_name,
                                     const std::string& file,
                                     const std::function<void(nlohmann::json&)>& edit) {
  auto a = bench_args(dir);
  fs::remove_all(dir / "data");
  test::write_fixture(dir / "data", {.case_name = case_name, .frames = 10});
  a[4] = case_name;
  std::istringstream lines(read_text(dir / "data" / file));
  std::string first, rest, line;
  std::getline(lines, first);
  while (std::getline(lines, line)) rest += line + "\n";
  nlohmann::json j = nlohmann::json::parse(first);
  edit(j);
  write(dir / "data" / file, j.dump() + "\n" + rest);
  return a;
}
// A finished run of `methods` at dir/run, then `args` run against it.
std::vector<std::string> after_a_run(const fs::path& dir, std::vector<std::string> args,
                                     const std::string& methods) {
  auto first = bench_args(dir, methods);
  const mapsim::test::RunResult r = mapsim::test::run_mapsim(first);
  if (r.exit_code != 0) ADD_FAILURE() << "the first run failed: " << r.err;
  return args;
}

const BadInput kCases[] = {
    // Flags
    {"BenchUnknownMethod",
     [](const fs::path& d) { return with_flag(d, "--methods", "nocom,when3com"); },
     {"--methods: unknown method 'when3com'"}},
    {"BenchNoMethod", [](const fs::path& d) { return with_flag(d, "--methods", ","); }, {"--methods"}},
    {"BenchShapesMethodOnSegmentation",
     [](const fs::path& d) { return with_flag(d, "--methods", "mvcnn"); },
     {"--methods", "'mvcnn' is for the 3D-shape case only"}},
    {"BenchSplitOfAnotherCase",
     [](const fs::path& d) { return with_flag(d, "--split", "srms"); },
     {"--split srms:", "'mrms'"}},
    {"BenchUnknownPreset",
     [](const fs::path& d) { return with_flag(d, "--preset", "huge"); },
     {"--preset", "huge"}},
    {"BenchNegativeThreads",
     [](const fs::path& d) { return with_flag(d, "--threads", "-2"); },
     {"--threads"}},
    {"BenchWithoutData",
     [](const fs::path& d) {
       auto a = bench_args(d);
       a.erase(a.begin() + 1, a.begin() + 3);
       return a;
     },
     {"--data is required"}},
    // Config files
    {"BenchNoTestFrames",
     [](const fs::path& d) {
       auto a = bench_args(d);
       test::write_fixture(d / "data", {.frames = 3});  // frames 0 to 2 of every five are train frames
       return a;
     },
     {"{dir}/data: no frames in the test split to score", "--test-split val or train"}},
    {"BenchConfigUnknownTestSplit",
     [](const fs::path& d) { return with_config(d, "test_split: dev\n"); },
     {"{dir}/bench.yaml", "test_split", "'dev' is not test, val or train"}},
    {"BenchConfigUnknownKey",
     [](const fs::path& d) { return with_config(d, "iteration: 5\n"); },
     {"{dir}/bench.yaml", "iteration"}},
    {"BenchConfigOutputStride12",
     [](const fs::path& d) { return with_config(d, "output_stride: 12\n"); },
     {"{dir}/bench.yaml", "output_stride", "8, 16, 32 (backbone resnet18)"}},
    {"BenchConfigKeyQueryStride4",
     [](const fs::path& d) { return with_config(d, "key_query_stride: 4\n"); },
     {"{dir}/bench.yaml", "key_query_stride", "0, 8, 16, 32 (backbone resnet18)"}},
    {"BenchConfigUnknownBackbone",
     [](const fs::path& d) { return with_config(d, "backbone: vgg\n"); },
     {"{dir}/bench.yaml", "backbone", "'vgg'", "resnet18 or convnet"}},
    {"BenchConfigShapesInputSizeTooSmall",
     [](const fs::path& d) { return with_config(d, "cases: {shapes: {input_size: 8}}\n"); },
     {"{dir}/bench.yaml", "cases.shapes.input_size", "outside [32, 4096]"}},
    {"BenchConfigMovedCaseKey",
     [](const fs::path& d) { return with_config(d, "shapes_iterations: 10\n"); },
     {"{dir}/bench.yaml", "shapes_iterations", "now cases.shapes.iterations"}},
    {"BenchConfigUnknownCase",
     [](const fs::path& d) { return with_config(d, "cases: {crowd: {iterations: 3}}\n"); },
     {"{dir}/bench.yaml", "cases.crowd", "unknown key", "mrmps, mrms, shapes, srms"}},
    {"BenchConfigZeroLearningRate",
     [](const fs::path& d) { return with_config(d, "learning_rate: 0\n"); },
     {"{dir}/bench.yaml", "learning_rate"}},
    {"BenchConfigShapesOutputStride12",
     [](const fs::path& d) { return with_config(d, "cases: {shapes: {output_stride: 12}}\n"); },
     {"{dir}/bench.yaml", "cases.shapes.output_stride", "is not 8, 16, 32 (backbone resnet18)"}},
    {"BenchConfigOwnDropoutOne",
     [](const fs::path& d) { return with_config(d, "own_dropout: 1\n"); },
     {"{dir}/bench.yaml", "own_dropout"}},
    {"BenchConfigSelfWarmupOne",
     [](const fs::path& d) { return with_config(d, "self_warmup: 1\n"); },
     {"{dir}/bench.yaml", "self_warmup"}},
    {"BenchConfigMissing",
     [](const fs::path& d) {
       auto a = bench_args(d);
       fs::remove(d / "bench.yaml");
       return a;
     },
     {"{dir}/bench.yaml"}},
    // Datasets
    {"BenchDatasetMissing",
     [](const fs::path& d) {
       auto a = bench_args(d);
       fs::remove_all(d / "data");
       return a;
     },
     {"{dir}/data", "no such dataset folder"}},
    {"BenchDatasetWithoutMetaOrRoots",
     [](const fs::path& d) {
       auto a = bench_args(d);
       fs::remove(d / "data/meta.json");
       fs::remove_all(d / "data/airsim-mrms-data");
       return a;
     },
     {"{dir}/data", "neither meta.json nor"}},
    {"BenchCorruptMetaJson",
     [](const fs::path& d) {
       auto a = bench_args(d);
       write(d / "data/meta.json", "{\"case\": ");
       return a;
     },
     {"{dir}/data/meta.json: not valid JSON"}},
    {"BenchCorruptFramesLine",
     [](const fs::path& d) {
       auto a = bench_args(d);
       write(d / "data/frames.jsonl",
             read_text(d / "data/frames.jsonl") + "{\"index\": 10, \"agents\": 3}\n");
       return a;
     },
     {"{dir}/data/frames.jsonl:11"}},
    {"BenchFramesNameAMissingImage",
     [](const fs::path& d) {
       auto a = bench_args(d);
       fs::remove(d / "data/airsim-mrms-data/scene/async_rotate_fog_000_clear/0_0__100_0/agent3/000004.png");
       return a;
     },
     {"{dir}/data/frames.jsonl:5", "agent3/000004.png", "does not exist"}},
    {"BenchFramesAgentsNotAList",
     [](const fs::path& d) {
       return with_record(d, "mrms", "frames.jsonl", [](auto& j) { j["agents"] = 6; });
     },
     {"{dir}/data/frames.jsonl:1", "'agents' is not a list"}},
    {"BenchFramesDegradedNotABoolean",
     [](const fs::path& d) {
       return with_record(d, "mrms", "frames.jsonl", [](auto& j) { j["agents"][2]["degraded"] = "yes"; });
     },
     {"{dir}/data/frames.jsonl:1", "'degraded' has the wrong type"}},
    {"BenchFramesDegradationNameNotAString",
     [](const fs::path& d) {
       return with_record(d, "mrms", "frames.jsonl", [](auto& j) {
         j["agents"][2]["degraded"] = true;
         j["agents"][2]["degradation"] = {{"name", 3}};
       });
     },
     {"{dir}/data/frames.jsonl:1", "'name' has the wrong type"}},
    {"BenchFramesLinkOutsideTheAgents",
     [](const fs::path& d) {
       return with_record(d, "mrms", "frames.jsonl", [](auto& j) { j["agents"][0]["link"] = 2147483647; });
     },
     {"{dir}/data/frames.jsonl:1", "links to 2147483647, outside 0..5"}},
    {"BenchFramesSupporterIsTheAgentItself",
     [](const fs::path& d) {
       return with_record(d, "mrms", "frames.jsonl", [](auto& j) { j["agents"][3]["supporters"] = {1, 3}; });
     },
     {"{dir}/data/frames.jsonl:1", "agent 3 lists supporter 3, not another agent of 0..5"}},
    {"BenchFramesSupportersNotAList",
     [](const fs::path& d) {
       return with_record(d, "mrms", "frames.jsonl", [](auto& j) { j["agents"][3]["supporters"] = "1"; });
     },
     {"{dir}/data/frames.jsonl:1", "'supporters' has the wrong type"}},
    {"BenchSrmsLabelOutsideTheAgents",
     [](const fs::path& d) {
       return with_record(d, "srms", "frames.jsonl", [](auto& j) { j["srms_label"] = 2147483647; });
     },
     {"{dir}/data/frames.jsonl:1", "srms_label 2147483647 outside -1..3"}},
    {"BenchAirSimSrmsLabelOutsideTheAgents",
     [](const fs::path& d) {
       auto a = with_flag(d, "--split", "srms");
       fs::remove_all(d / "data");
       test::write_fixture(d / "data", {.case_name = "srms", .frames = 10});
       fs::remove(d / "data/meta.json");
       const fs::path gt = d / "data/airsim-srms-noise-data/gt_when_to_communicate.txt";
       std::string text = read_text(gt);
       text.replace(text.find(' '), text.find(' ', text.find(' ') + 1) - text.find(' '), " 2147483647");
       write(gt, text);
       return a;
     },
     {"gt_when_to_communicate.txt:1", "label 2147483647 outside -1..3"}},
    {"BenchMetaClassIdHuge",
     [](const fs::path& d) {
       return with_record(d, "mrms", "meta.json", [](auto& j) {
         j["classes"].push_back({{"id", 2147483647}});
       });
     },
     {"{dir}/data/meta.json: classes: id 2147483647 outside 0..65535"}},
    // Run folders and checkpoints
    {"BenchIntoAForeignFolder",
     [](const fs::path& d) {
       auto a = bench_args(d);
       write(d / "run/thesis.tex", "precious");
       return a;
     },
     {"{dir}/run", "not a MAPSim run", "--force"}},
    {"BenchForceNeverOverwritesAFile",
     [](const fs::path& d) {
       auto a = with_flag(d, "--force", "");
       a.pop_back();  // --force takes no value
       write(d / "run/results.md", "my table");
       return a;
     },
     {"{dir}/run/results.md exists", "never over one"}},
    {"BenchIntoAFinishedRun",
     [](const fs::path& d) { return after_a_run(d, bench_args(d), "nocom"); },
     {"{dir}/run holds a run already", "--resume"}},
    {"BenchResumeWithAnotherConfiguration",
     [](const fs::path& d) {
       auto a = after_a_run(d, bench_args(d, "nocom,randcom"), "nocom");
       a.push_back("--resume");
       return a;
     },
     {"--resume: {dir}/run/config.yaml was written by another command or configuration"}},
    {"BenchResumeAFolderThatIsNoRun",
     [](const fs::path& d) {
       auto a = bench_args(d);
       a.push_back("--resume");
       write(d / "run/thesis.tex", "precious");
       return a;
     },
     {"--resume: {dir}/run has no config.yaml"}},
};

class BenchBadInput : public testing::TestWithParam<BadInput> {};

TEST_P(BenchBadInput, OneLineNamingTheCulpritNonZeroExitNothingWritten) {
  mapsim::test::expect_refused_cleanly(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Bench, BenchBadInput, testing::ValuesIn(kCases), mapsim::test::bad_input_name);

}  // namespace
}  // namespace mapsim::bench
