// Training learns and is reproducible; `mapsim bench` resumes a killed run to the same result and
// refuses bad input with one line naming the culprit, overwriting nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench_fixtures.hpp"
#include "mapsim/benchmark/bench.hpp"
#include "mapsim/benchmark/method.hpp"
#include "mapsim/common/io.hpp"
#include "test_support.hpp"

namespace mapsim::bench {
namespace {

using mapsim::test::run_mapsim;
using mapsim::test::TempDir;

BenchConfig tiny_config() {
  BenchConfig c = preset_config("smoke");
  c.iterations = 30;
  c.learning_rate = 3e-3;
  c.eval_every = 10;
  c.checkpoint_every = 10;
  c.val_frames = 0;
  c.test_frames = 0;
  return c;
}

TEST(Training, FixedSeedRunLearnsAndBeatsChance) {
  TempDir dir;
  test::write_fixture(dir / "data");
  const DatasetIndex index = read_dataset(dir / "data");
  const MethodResult r = train_method(index, "nocom", tiny_config(), dir / "run", {.quiet = true, .log = {}});
  EXPECT_LT(r.last_loss, 0.5 * r.first_loss);
  // Four equally likely flat classes: a constant guess has mIoU of at most 1/4 on clean agents.
  EXPECT_GT(r.miou_normal, 0.6);
  EXPECT_TRUE(std::isnan(r.accuracy));
  EXPECT_DOUBLE_EQ(r.links, 0.0);
  EXPECT_TRUE(fs::exists(dir / "run/best.pt") && fs::exists(dir / "run/last.pt") &&
              fs::exists(dir / "run/result.json"));
}

// Every validation is kept with its step; the convergence figure spans those of the last quarter.
TEST(Training, RecordsEveryValidationAndTheLastQuartersRange) {
  TempDir dir;
  test::write_fixture(dir / "data");
  BenchConfig c = tiny_config();
  c.eval_every = 5;
  const MethodResult r =
      train_method(read_dataset(dir / "data"), "nocom", c, dir / "run", {.quiet = true, .log = {}});
  ASSERT_EQ(r.val_scores.size(), 6u);
  for (size_t k = 0; k < 6; ++k) EXPECT_EQ(r.val_scores[k].first, static_cast<int64_t>(5 * (k + 1)));
  // From step 22.5 of 30 on: the validations of steps 25 and 30.
  EXPECT_DOUBLE_EQ(r.val_last_quarter_range, std::abs(r.val_scores[4].second - r.val_scores[5].second));
  const nlohmann::json written = nlohmann::json::parse(read_text(dir / "run/result.json"));
  EXPECT_EQ(written["val_scores"].size(), 6u);
  c.eval_every = 10;  // steps 10, 20, 30: one in the last quarter, no range
  EXPECT_TRUE(std::isnan(
      train_method(read_dataset(dir / "data"), "nocom", c, dir / "run10", {.quiet = true, .log = {}})
          .val_last_quarter_range));
}

TEST(Training, NoisyFigureIsSplitByDegradationKind) {
  TempDir dir;
  test::write_fixture(dir / "two", {.degradations = {"gaussian_noise", "occlusion"}});
  test::write_fixture(dir / "one", {.degradations = {"occlusion"}});
  const MethodResult two = train_method(read_dataset(dir / "two"), "nocom", tiny_config(), dir / "run-two",
                                        {.quiet = true, .log = {}});
  const MethodResult one = train_method(read_dataset(dir / "one"), "nocom", tiny_config(), dir / "run-one",
                                        {.quiet = true, .log = {}});
  ASSERT_EQ(two.noisy_by_degradation.size(), 2u);
  EXPECT_TRUE(two.noisy_by_degradation.count("gaussian_noise") &&
              two.noisy_by_degradation.count("occlusion"));
  // One kind: its agents are all the degraded agents, so its figure is the noisy figure.
  ASSERT_EQ(one.noisy_by_degradation.size(), 1u);
  EXPECT_EQ(one.noisy_by_degradation.at("occlusion"), one.miou_noisy);
  // result.json keeps them, so a resumed run reports them too.
  const nlohmann::json written = nlohmann::json::parse(read_text(dir / "run-two/result.json"));
  EXPECT_EQ(written["noisy_by_degradation"]["occlusion"].get<double>(),
            two.noisy_by_degradation.at("occlusion"));
}

// A learned selection is tested again with soft and with the ground truth's links; the oracle's are one
// per degraded agent with a supporter, none for the others.
TEST(Training, LearnedSelectionGetsSoftAndOracleDiagnostics) {
  TempDir dir;
  test::write_fixture(dir / "data");
  const DatasetIndex index = read_dataset(dir / "data");
  const MethodResult r =
      train_method(index, "when2com", tiny_config(), dir / "run", {.quiet = true, .log = {}});
  const std::vector<bool> scored = index.scored_agents();
  int64_t agents = 0, asking = 0;
  for (size_t f : index.split_frames("test"))
    for (size_t a = 0; a < scored.size(); ++a) {
      if (!scored[a]) continue;
      const AgentFiles& agent = index.frames[f].agents[a];
      ++agents;
      asking += agent.degraded && !agent.supporters.empty();
    }
  ASSERT_GT(asking, 0);
  EXPECT_DOUBLE_EQ(r.oracle.links, static_cast<double>(asking) / static_cast<double>(agents));
  EXPECT_GE(r.soft.links, r.links);  // soft keeps every nonzero weight
  EXPECT_GT(r.oracle.noisy, 0.0);
  const nlohmann::json written = nlohmann::json::parse(read_text(dir / "run/result.json"));
  EXPECT_EQ(written["oracle_links"].get<double>(), r.oracle.links);
  EXPECT_EQ(written["soft_noisy"].get<double>(), r.soft.noisy);
  const MethodResult catall =
      train_method(index, "catall", tiny_config(), dir / "catall", {.quiet = true, .log = {}});
  EXPECT_TRUE(std::isnan(catall.soft.noisy) && std::isnan(catall.oracle.links));
  EXPECT_DOUBLE_EQ(catall.links_noisy, 5.0);
}

TEST(Training, SameSeedGivesTheSameResult) {
  TempDir dir;
  test::write_fixture(dir / "data");
  const DatasetIndex index = read_dataset(dir / "data");
  const MethodResult a = train_method(index, "randcom", tiny_config(), dir / "a", {.quiet = true, .log = {}});
  const MethodResult b = train_method(index, "randcom", tiny_config(), dir / "b", {.quiet = true, .log = {}});
  EXPECT_EQ(a.last_loss, b.last_loss);
  EXPECT_EQ(a.miou_noisy, b.miou_noisy);
  EXPECT_EQ(a.miou_normal, b.miou_normal);
  EXPECT_EQ(a.links, 1.0);
}

TEST(Training, ShapesClassifierLearns) {
  TempDir dir;
  test::write_fixture(dir / "data", {.case_name = "shapes"});
  const DatasetIndex index = read_dataset(dir / "data");
  const MethodResult r =
      train_method(index, "allnorm", tiny_config(), dir / "run", {.quiet = true, .log = {}});
  EXPECT_GT(r.accuracy_normal, 0.5);  // chance is 1/4
  EXPECT_TRUE(std::isnan(r.miou_avg));
}

// The CLI runs below share one fixture and config.
class BenchCli : public ::testing::Test {
 protected:
  void SetUp() override {
    test::write_fixture(dir_ / "data");
    write_text_atomic(dir_ / "bench.yaml", "iterations: 6\neval_every: 3\ncheckpoint_every: 2\n");
  }
  std::vector<std::string> args(const std::string& out, const std::string& methods = "when2com") const {
    return {"bench",
            "--data",
            (dir_ / "data").string(),
            "--split",
            "mrms",
            "--methods",
            methods,
            "--preset",
            "smoke",
            "--config",
            (dir_ / "bench.yaml").string(),
            "--out",
            (dir_ / out).string(),
            "--threads",
            "1",
            "--quiet"};
  }
  static nlohmann::json metrics(const fs::path& results) {
    nlohmann::json j = nlohmann::json::parse(read_text(results));
    for (auto& [name, m] : j["methods"].items())
      for (const char* timing : {"train_images_per_s", "train_seconds"}) m.erase(timing);
    return j["methods"];
  }
  TempDir dir_;
};

TEST_F(BenchCli, ResumedAfterAKillGivesTheSameMetrics) {
  const auto whole = run_mapsim(args("whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  for (const char* file :
       {"config.yaml", "log.txt", "results.json", "results.csv", "results.md", "when2com/best.pt"})
    EXPECT_TRUE(fs::exists(dir_ / "whole" / file)) << file;

  setenv("MAPSIM_TEST_KILL_AT", "5", 1);  // after step 5: the last checkpoint is step 4's
  const auto killed = run_mapsim(args("resumed"));
  unsetenv("MAPSIM_TEST_KILL_AT");
  ASSERT_EQ(killed.signal, SIGKILL) << killed.err;
  EXPECT_FALSE(fs::exists(dir_ / "resumed/results.json"));
  std::vector<std::string> resume = args("resumed");
  resume.push_back("--resume");
  const auto resumed = run_mapsim(resume);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(metrics(dir_ / "resumed/results.json"), metrics(dir_ / "whole/results.json"));
}

// The released code's AuxAttend is its Who2com tested with soft attention: in a run of both it tests
// Who2com's checkpoint, with the figures it gets when trained alone, listed after its trainer.
TEST_F(BenchCli, ReferenceAuxAttendTestsWho2comsCheckpointAsIfTrainedAlone) {
  std::vector<std::string> both = args("both", "auxattend,who2com"), alone = args("alone", "auxattend");
  for (auto* a : {&both, &alone}) a->insert(a->end(), {"--variant", "reference"});
  const auto ran_both = run_mapsim(both), ran_alone = run_mapsim(alone);
  ASSERT_EQ(ran_both.exit_code, 0) << ran_both.err;
  ASSERT_EQ(ran_alone.exit_code, 0) << ran_alone.err;
  nlohmann::json shared = metrics(dir_ / "both/results.json")["auxattend"];
  EXPECT_EQ(shared["trained_as"], "who2com");
  EXPECT_FALSE(fs::exists(dir_ / "both/auxattend/best.pt"));
  shared.erase("trained_as");
  nlohmann::json own = metrics(dir_ / "alone/results.json")["auxattend"];
  own.erase("trained_as");
  EXPECT_EQ(shared, own);
  const std::string log = read_text(dir_ / "both/log.txt");
  EXPECT_LT(log.find("who2com: "), log.find("auxattend: ")) << log;
  EXPECT_NE(log.find("trained as who2com"), std::string::npos) << log;
}

TEST_F(BenchCli, CtrlCStopsAfterTheStepAndResumesToTheSameMetrics) {
  const auto whole = run_mapsim(args("whole", "when2com,randcom"));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;

  setenv("MAPSIM_TEST_SIGINT_AFTER", "3", 1);  // a real SIGINT after step 3, between checkpoints
  const auto stopped = run_mapsim(args("resumed", "when2com,randcom"));
  unsetenv("MAPSIM_TEST_SIGINT_AFTER");
  EXPECT_EQ(stopped.exit_code, 130) << stopped.err;
  EXPECT_NE(stopped.err.find("when2com stopped after step 3 of 6"), std::string::npos) << stopped.err;
  EXPECT_NE(stopped.err.find("--resume"), std::string::npos) << stopped.err;
  EXPECT_TRUE(fs::exists(dir_ / "resumed/when2com/last.pt"));
  EXPECT_FALSE(fs::exists(dir_ / "resumed/randcom"));
  EXPECT_FALSE(fs::exists(dir_ / "resumed/results.json"));
  for (const auto& entry : fs::recursive_directory_iterator(dir_ / "resumed"))
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();

  std::vector<std::string> resume = args("resumed", "when2com,randcom");
  resume.push_back("--resume");
  const auto resumed = run_mapsim(resume);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(metrics(dir_ / "resumed/results.json"), metrics(dir_ / "whole/results.json"));
}

TEST_F(BenchCli, ForceWritesTheRunBesideForeignFilesAndResumesIt) {
  fs::create_directories(dir_ / "run");
  write_text_atomic(dir_ / "run/notes.txt", "mine");
  std::vector<std::string> forced = args("run", "nocom");
  forced.push_back("--force");
  const auto r = run_mapsim(forced);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir_ / "run/notes.txt"), "mine");
  const nlohmann::json first = metrics(dir_ / "run/results.json");
  std::vector<std::string> resume = args("run", "nocom");
  resume.push_back("--resume");
  const auto resumed = run_mapsim(resume);  // now a run folder: it continues (nothing is left to train)
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(metrics(dir_ / "run/results.json"), first);
  EXPECT_EQ(read_text(dir_ / "run/notes.txt"), "mine");
}

TEST_F(BenchCli, CheckpointOfAnotherMethodIsRefused) {
  ASSERT_EQ(run_mapsim(args("run", "nocom")).exit_code, 0);
  // A killed when2com run whose checkpoint is nocom's.
  fs::remove(dir_ / "run/nocom/result.json");
  fs::create_directories(dir_ / "run/when2com");
  fs::copy_file(dir_ / "run/nocom/last.pt", dir_ / "run/when2com/last.pt");
  std::string config = read_text(dir_ / "run/config.yaml");
  config.replace(config.find("--methods nocom"), 15, "--methods when2com");
  write_text_atomic(dir_ / "run/config.yaml", config);
  std::vector<std::string> resume = args("run");
  resume.push_back("--resume");
  const auto r = run_mapsim(resume);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("when2com/last.pt: a checkpoint of method 'nocom', not 'when2com'"), std::string::npos)
      << r.err;
}

TEST_F(BenchCli, TruncatedCheckpointIsRefused) {
  ASSERT_EQ(run_mapsim(args("run", "nocom")).exit_code, 0);
  fs::remove(dir_ / "run/nocom/result.json");
  const std::vector<uint8_t> bytes = read_file(dir_ / "run/nocom/last.pt");
  write_file_atomic(dir_ / "run/nocom/last.pt", std::span(bytes).first(bytes.size() / 2));
  std::vector<std::string> resume = args("run", "nocom");
  resume.push_back("--resume");
  const auto r = run_mapsim(resume);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nocom/last.pt: not a readable checkpoint (truncated or corrupt)"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "run/nocom/best.pt"));
}

}  // namespace
}  // namespace mapsim::bench

namespace mapsim::bench {
namespace {

TEST(BenchCommand, PrintConfigGivesThePresetWithTheFileAppliedAndTouchesNothing) {
  mapsim::test::TempDir dir;
  write_text_atomic(dir / "c.yaml", "key_size: 64\n");
  const auto printed = mapsim::test::run_mapsim(
      {"bench", "--preset", "cpu", "--config", (dir / "c.yaml").string(), "--print-config"});
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  BenchConfig expected = preset_config("cpu");
  expected.key_size = 64;
  EXPECT_EQ(printed.out, to_yaml(expected));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);  // c.yaml alone
}

TEST(BenchCommand, PrintMethodsGivesWhatAllRunsOnTheCase) {
  for (const char* split : {"srms", "mrms", "mrmps", "shapes"}) {
    const auto printed = mapsim::test::run_mapsim({"bench", "--split", split, "--print-methods"});
    ASSERT_EQ(printed.exit_code, 0) << printed.err;
    const Task task = std::string(split) == "shapes" ? Task::kClassification : Task::kSegmentation;
    std::string expected;
    for (const std::string& name : all_methods(task)) expected += name + "\n";
    EXPECT_EQ(printed.out, expected) << split;
    // Every method once, MVCNN on 3D shapes only.
    EXPECT_EQ(all_methods(task).size(), method_registry().size() - (task == Task::kSegmentation)) << split;
  }
  // With --variant reference only the methods the released code has and changes, for reproduce.sh, one
  // run per line: AuxAttend tests Who2com's checkpoint.
  const auto reference =
      mapsim::test::run_mapsim({"bench", "--split", "mrms", "--print-methods", "--variant", "reference"});
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  EXPECT_EQ(reference.out, "commnet\nrandcom\nwho2com,auxattend\nwhen2com\n");
  const auto config =
      mapsim::test::run_mapsim({"bench", "--preset", "cpu", "--print-config", "--variant", "reference"});
  ASSERT_EQ(config.exit_code, 0) << config.err;
  EXPECT_NE(config.out.find("variant: reference\n"), std::string::npos) << config.out;
  const auto bad = mapsim::test::run_mapsim({"bench", "--split", "mrm", "--print-methods"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--split srms, mrms, mrmps or shapes (got 'mrm')"), std::string::npos) << bad.err;
}

TEST(BenchEndToEnd, GeneratedCiDatasetRunsEveryMethodAtTheSmokePreset) {
  mapsim::test::TempDir dir;
  const auto generated = mapsim::test::run_mapsim({"generate", "--preset", "ci", "--case", "mrms", "--out",
                                                   (dir / "data").string(), "--quiet", "--threads", "2"});
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  // The ci dataset flies train edges only: without --test-split there is nothing to score.
  std::vector<std::string> args = {
      "bench", "--data", (dir / "data").string(), "--split",   "mrms", "--methods", "all", "--preset",
      "smoke", "--out",  (dir / "run").string(),  "--threads", "2",    "--quiet"};
  const auto refused = mapsim::test::run_mapsim(args);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("no frames in the test split to score; --test-split val or train"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(dir / "run"));
  args.insert(args.end(), {"--test-split", "train"});
  const auto bench = mapsim::test::run_mapsim(args);
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const nlohmann::json results = nlohmann::json::parse(read_text(dir / "run/results.json"));
  EXPECT_EQ(results["test_split"], "train");
  EXPECT_NE(read_text(dir / "run/results.md").find("on the train split"), std::string::npos);
  EXPECT_EQ(results["case"], "mrms");
  EXPECT_EQ(results["key_query_stride"], 32);  // smoke's 0 resolved to its output_stride
  EXPECT_EQ(results["variant"], "paper");
  EXPECT_EQ(results["backbone"], "resnet18");
  EXPECT_EQ(results["seed"], 1337);
  EXPECT_EQ(results["methods"].size(), 11u);  // every method but the shapes-only MVCNN
  for (const auto& [name, m] : results["methods"].items()) {
    EXPECT_TRUE(m["miou_avg"].is_number()) << name;
    EXPECT_TRUE(m["mbpf"].is_number()) << name;
    // The ci dataset flies train edges only: nothing to validate on, so no convergence figure.
    EXPECT_TRUE(m["val_scores"].empty()) << name;
    EXPECT_TRUE(m["val_last_quarter_range"].is_null()) << name;
    EXPECT_EQ(m["label"], find_method(name).label) << name;  // the report's row name
  }
  EXPECT_TRUE(results["methods"]["when2com"]["when2com_acc"].is_number());
  EXPECT_NE(bench.out.find("| when2com |"), std::string::npos) << bench.out;
}

}  // namespace
}  // namespace mapsim::bench
