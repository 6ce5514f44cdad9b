// Which runs make a query-size or key-size sweep.
#include "mapsim/report/sweep.hpp"

#include <gtest/gtest.h>

#include "report_fixtures.hpp"
#include "test_support.hpp"

namespace mapsim::report {
namespace {

using fixtures::json;

// A run of `case_name` at Q, K written to dir/name, with its config.yaml.
BenchRun run_of(const test::TempDir& dir, const std::string& name, int q, int k, int iterations = 4,
                const std::string& case_name = "mrms") {
  json results = fixtures::mrms_results();
  results["case"] = case_name;
  results["query_size"] = q;
  results["key_size"] = k;
  results["iterations"] = iterations;
  fixtures::write_run(dir / name, results, fixtures::config_yaml(q, k, iterations));
  return load_run(dir / name);
}

// The runs of the one sweep found; {} when there is none.
std::vector<size_t> only_sweep(const std::vector<BenchRun>& runs, SweptSetting setting) {
  const std::vector<Sweep> sweeps = find_sweeps(runs, setting);
  EXPECT_LE(sweeps.size(), 1u);
  return sweeps.empty() ? std::vector<size_t>{} : sweeps[0].runs;
}

TEST(ReportSweep, RunsDifferingOnlyInQueryMakeOneSweepByIncreasingQ) {
  test::TempDir dir;
  const std::vector<BenchRun> runs = {run_of(dir, "q32", 32, 32), run_of(dir, "q8", 8, 32),
                                      run_of(dir, "q16", 16, 32)};
  EXPECT_EQ(only_sweep(runs, SweptSetting::kQuerySize), (std::vector<size_t>{1, 2, 0}));
  EXPECT_EQ(find_sweeps(runs, SweptSetting::kQuerySize).at(0).case_name, "mrms");
  EXPECT_TRUE(only_sweep(runs, SweptSetting::kKeySize).empty());
}

TEST(ReportSweep, RunsDifferingOnlyInKeyMakeAKeySweep) {
  test::TempDir dir;
  const std::vector<BenchRun> runs = {run_of(dir, "k32", 8, 32), run_of(dir, "k256", 8, 256)};
  EXPECT_EQ(only_sweep(runs, SweptSetting::kKeySize), (std::vector<size_t>{0, 1}));
}

TEST(ReportSweep, AnotherDifferingSettingIsNoSweep) {
  test::TempDir dir;
  const std::vector<BenchRun> runs = {run_of(dir, "a", 8, 32, 4), run_of(dir, "b", 16, 32, 600)};
  EXPECT_TRUE(find_sweeps(runs, SweptSetting::kQuerySize).empty());
}

TEST(ReportSweep, RunsOfDifferentCasesAreNoSweep) {
  test::TempDir dir;
  const std::vector<BenchRun> runs = {run_of(dir, "a", 8, 32, 4, "mrms"),
                                      run_of(dir, "b", 16, 32, 4, "mrmps")};
  EXPECT_TRUE(find_sweeps(runs, SweptSetting::kQuerySize).empty());
}

TEST(ReportSweep, OneRunIsNoSweep) {
  test::TempDir dir;
  EXPECT_TRUE(find_sweeps({run_of(dir, "a", 8, 32)}, SweptSetting::kQuerySize).empty());
}

TEST(ReportSweep, EqualValuesKeepTheFirstRun) {
  test::TempDir dir;
  const std::vector<BenchRun> runs = {run_of(dir, "a", 8, 32), run_of(dir, "b", 8, 32),
                                      run_of(dir, "c", 16, 32)};
  EXPECT_EQ(only_sweep(runs, SweptSetting::kQuerySize), (std::vector<size_t>{0, 2}));
}

TEST(ReportSweep, OlderResultsTakeQueryAndKeyFromConfigYaml) {
  test::TempDir dir;
  std::vector<BenchRun> runs;
  for (int q : {8, 32}) {
    json results = fixtures::mrms_results();
    results.erase("query_size");
    results.erase("key_size");
    const std::string name = std::string("q").append(std::to_string(q));
    fixtures::write_run(dir / name, results, fixtures::config_yaml(q, 32));
    runs.push_back(load_run(dir / name));
  }
  EXPECT_EQ(runs[1].query_size, 32);
  EXPECT_EQ(only_sweep(runs, SweptSetting::kQuerySize), (std::vector<size_t>{0, 1}));
}

TEST(ReportSweep, UnknownQueryIsInNoSweep) {
  test::TempDir dir;
  std::vector<BenchRun> runs;
  for (const char* name : {"a", "b"}) {
    json results = fixtures::mrms_results();
    results.erase("query_size");
    fixtures::write_run(dir / name, results);
    runs.push_back(load_run(dir / name));
  }
  EXPECT_TRUE(find_sweeps(runs, SweptSetting::kQuerySize).empty());
}

}  // namespace
}  // namespace mapsim::report
