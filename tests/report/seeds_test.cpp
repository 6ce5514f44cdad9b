// Runs that differ only in their seed are one table of means ± sample standard deviations; each seed's
// figures stay in report.json; a reference-variant run is its own row beside the paper's.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "mapsim/common/io.hpp"
#include "mapsim/report/plots.hpp"
#include "mapsim/report/report.hpp"
#include "mapsim/report/run.hpp"
#include "mapsim/report/sweep.hpp"
#include "report_fixtures.hpp"
#include "test_support.hpp"

namespace mapsim::report {
namespace {

using fixtures::json;

// dir/runs/name: the fixture's MRMS run with When2com's noisy mIoU set, at `seed`, Q = `query_size`.
fs::path seed_run(const test::TempDir& dir, const std::string& name, int seed, double when2com_noisy,
                  int query_size = 8) {
  json results = fixtures::mrms_results();
  results["methods"]["when2com"]["miou_noisy"] = when2com_noisy;
  results["query_size"] = query_size;
  fixtures::write_run(dir / "runs" / name, results, fixtures::config_yaml(query_size, 32, 4, seed));
  return dir / "runs" / name;
}

TEST(ReportSeeds, RunsThatDifferOnlyInTheSeedAreOneRunOfMeans) {
  test::TempDir dir;
  const fs::path a = seed_run(dir, "s1337", 1337, 0.5652), b = seed_run(dir, "s1", 1, 0.5452);
  const std::vector<BenchRun> runs = average_seeds(merge_parts({load_run(a), load_run(b)}));
  ASSERT_EQ(runs.size(), 1u);
  ASSERT_EQ(runs[0].seed_runs.size(), 2u);
  EXPECT_EQ(runs[0].seed_runs[1].seed, "1");
  const MethodFigures& w = *runs[0].method("when2com");
  EXPECT_NEAR(w.miou_noisy, 0.5552, 1e-12);
  EXPECT_NEAR(seed_spread(w, [](const MethodFigures& m) { return m.miou_noisy; }), 0.02 / std::sqrt(2.0),
              1e-12);
}

TEST(ReportSeeds, RunsOfOneSeedOrOtherSettingsStayApart) {
  test::TempDir dir;
  const fs::path a = seed_run(dir, "a", 1, 0.5), again = seed_run(dir, "again", 1, 0.6),
                 other_q = seed_run(dir, "q16", 2, 0.6, 16);
  const std::vector<BenchRun> runs =
      average_seeds(merge_parts({load_run(a), load_run(again), load_run(other_q)}));
  ASSERT_EQ(runs.size(), 3u);
  for (const BenchRun& r : runs) EXPECT_EQ(r.seed_runs.size(), 1u);
  EXPECT_TRUE(std::isnan(seed_spread(*runs[0].method("when2com"), [](const MethodFigures& m) {
    return m.miou_noisy;
  }))) << "no spread of one seed";
}

TEST(ReportSeeds, TablesShowMeanAndSpreadAndReportJsonEachSeed) {
  test::TempDir dir;
  const fs::path a = seed_run(dir, "s1337", 1337, 0.5652), b = seed_run(dir, "s1", 1, 0.5452);
  write_report({{a, b}, dir / "out"});
  const std::string tables = read_text(dir / "out/tables.md");
  EXPECT_NE(
      tables.find("| When2com | 0.385 ± 0 / 0.77 ± 0.00 (0.385 / 0.77) | 55.52 ± 1.41 (56.52) | 58.04 ± "
                  "0.00 (58.04) | 57.28 ± 0.00 (57.28) | 90.00 ± 0.00 |"),
      std::string::npos)
      << tables;
  EXPECT_NE(tables.find("mean ± sample standard deviation over K = 2 seeds (1337, 1)"), std::string::npos);
  EXPECT_NE(tables.find("| 1337, 1 |"), std::string::npos) << "the runs table's seeds";
  const json seeds = json::parse(read_text(dir / "out/report.json"))["inputs"][0]["seeds"];
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_EQ(seeds[1]["seed"], "1");
  EXPECT_EQ(seeds[1]["parts"], json::array({b.lexically_relative(dir / "out").string()}));
  EXPECT_DOUBLE_EQ(seeds[1]["methods"]["when2com"]["miou_noisy"].get<double>(), 0.5452);
  EXPECT_TRUE(seeds[1]["methods"]["when2com"]["row_spread"].is_null());
}

TEST(ReportSeeds, SweepPointsOverSeedsCarryErrorBars) {
  test::TempDir dir;
  std::vector<BenchRun> runs;
  for (int q : {8, 16})
    for (int seed : {1337, 1})
      runs.push_back(
          load_run(seed_run(dir, fmt::format("q{}-s{}", q, seed), seed, 0.5 + 0.01 * seed / 1337, q)));
  runs = average_seeds(merge_parts(std::move(runs)));
  const std::vector<Sweep> sweeps = find_sweeps(runs, SweptSetting::kQuerySize);
  ASSERT_EQ(sweeps.size(), 1u);
  std::string note;
  const std::string svg = sweep_plot(runs, sweeps[0], note);
  // Noisy mIoU differs between the seeds at both points; the other figures do not.
  size_t bars = 0;
  for (size_t at = svg.find("class=\"error-bar\""); at != std::string::npos;
       at = svg.find("class=\"error-bar\"", at + 1))
    ++bars;
  EXPECT_EQ(bars, 2u) << svg;
}

TEST(ReportSeeds, AReferenceRunIsItsOwnRowAfterThePaperRow) {
  test::TempDir dir;
  const fs::path paper = seed_run(dir, "paper", 1337, 0.5652);
  json reference = fixtures::mrms_results();
  reference["variant"] = "reference";
  reference["methods"] = {{"when2com", reference["methods"]["when2com"]}};
  reference["methods"]["when2com"]["miou_noisy"] = 0.4;
  fixtures::write_run(dir / "runs/ref", reference, fixtures::config_yaml(8, 32) + "variant: reference\n");
  // Both with selections (of three agents): the paper's graph and the reference code's are two pictures.
  fixtures::write_selections(paper, "when2com");
  fixtures::write_selections(dir / "runs/ref", "when2com");
  const ReportSummary summary = write_report({{paper, dir / "runs/ref"}, dir / "out"});
  const std::string tables = read_text(dir / "out/tables.md");
  const size_t row = tables.find("| When2com | 0.385 / 0.77 (0.385 / 0.77) | 56.52 (56.52) |");
  ASSERT_NE(row, std::string::npos) << tables;
  EXPECT_EQ(tables.find("| When2com (reference code) | 0.385 / 0.77 | 40.00 |"), tables.find('\n', row) + 1)
      << tables;
  for (const char* graph : {"graphs/mrms-when2com-1.png", "graphs/mrms-when2com_reference-1.png"})
    EXPECT_NE(std::find(summary.files.begin(), summary.files.end(), graph), summary.files.end()) << graph;
}

}  // namespace
}  // namespace mapsim::report
