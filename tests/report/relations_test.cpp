// The paper's relations, computed: per seed and on the means, not measured where a method or figure is
// missing, per variant, and the convergence line; printed and written by the report.
#include "mapsim/report/relations.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "mapsim/common/io.hpp"
#include "mapsim/report/report.hpp"
#include "mapsim/report/run.hpp"
#include "report_fixtures.hpp"
#include "test_support.hpp"

namespace mapsim::report {
namespace {

using fixtures::json;

// dir/runs/name: the fixture's MRMS run at `seed`, with When2com's figures changed by `when2com`.
fs::path mrms_run(const test::TempDir& dir, const std::string& name, int seed, const json& when2com,
                  const std::string& variant = "paper") {
  json results = fixtures::mrms_results();
  results["methods"]["when2com"].update(when2com);
  std::string config = fixtures::config_yaml(8, 32, 4, seed);
  if (variant == "reference") {
    results["variant"] = variant;
    results["methods"] = {{"when2com", results["methods"]["when2com"]}};
    config += "variant: reference\n";
  }
  fixtures::write_run(dir / "runs" / name, results, config);
  return dir / "runs" / name;
}

std::vector<CaseVerdicts> verdicts_of(const std::vector<fs::path>& dirs) {
  std::vector<BenchRun> runs;
  for (const fs::path& d : dirs) runs.push_back(load_run(d));
  return evaluate_relations(average_seeds(merge_parts(std::move(runs))));
}

const RelationVerdict& find(const std::vector<CaseVerdicts>& verdicts, const std::string& variant,
                            const std::string& text) {
  for (const CaseVerdicts& c : verdicts)
    for (const RelationVerdict& v : c.relations)
      if (c.variant == variant && v.relation->text == text) return v;
  throw std::runtime_error("no relation '" + text + "' of the " + variant + " variant");
}

const Relation& relation(const std::string& text) {
  const auto& all = paper_relations();
  const auto it = std::find_if(all.begin(), all.end(), [&](const Relation& r) { return r.text == text; });
  if (it == all.end()) throw std::runtime_error("no relation '" + text + "'");
  return *it;
}

TEST(ReportRelations, ARelationWhoseMethodsAreMissingIsNotMeasured) {
  test::TempDir dir;
  const auto verdicts = verdicts_of({mrms_run(dir, "a", 1337, json::object())});
  // The fixture has no CommNet and no RandCom.
  const RelationVerdict& v =
      find(verdicts, "paper", "CatAll, CommNet and RandCom below OccDeg on noisy frames");
  EXPECT_EQ(v.mean, Verdict::kNotMeasured);
  EXPECT_EQ(v.measured, 0);
  EXPECT_EQ(find(verdicts, "paper", "When2com uses fewer than 1 link per agent").mean, Verdict::kHolds);
}

TEST(ReportRelations, VerdictsCountTheSeedsAndTheMean) {
  test::TempDir dir;
  // AllNorm's noisy mIoU is 57.85: 56.52 is within 5 points, 50.00 is not, their mean 53.26 is.
  const auto verdicts = verdicts_of({mrms_run(dir, "s1337", 1337, {{"miou_noisy", 0.5652}}),
                                     mrms_run(dir, "s1", 1, {{"miou_noisy", 0.50}})});
  const RelationVerdict& v = find(verdicts, "paper", "When2com within 5 points of AllNorm on noisy frames");
  EXPECT_EQ(v.holds, 1);
  EXPECT_EQ(v.measured, 2);
  EXPECT_EQ(v.mean, Verdict::kHolds);
}

TEST(ReportRelations, ReferenceRowsReplaceThePaperRowsInTheirOwnVerdict) {
  test::TempDir dir;
  const auto verdicts = verdicts_of({mrms_run(dir, "paper", 1337, json::object()),
                                     mrms_run(dir, "ref", 1337, {{"links", 1.4}}, "reference")});
  const std::string text = "When2com uses fewer than 1 link per agent";
  EXPECT_EQ(find(verdicts, "paper", text).mean, Verdict::kHolds);
  EXPECT_EQ(find(verdicts, "reference", text).mean, Verdict::kFails);
  // The reference rows stand in only for their own methods: AllNorm is still the paper's.
  EXPECT_EQ(find(verdicts, "reference", "When2com within 5 points of AllNorm on noisy frames").mean,
            Verdict::kHolds);
}

const std::string kConvergedText =
    "converged: every method's (and sweep point's) validation score moved < 1 point over the last quarter";

TEST(ReportRelations, ConvergenceNamesTheMethodsThatMovedAndIsNotMeasuredWithoutTheFigure) {
  const std::string& text = kConvergedText;
  test::TempDir dir;
  json results = fixtures::mrms_results();
  for (auto& [name, m] : results["methods"].items())
    m["val_last_quarter_range"] = name == "when2com" ? 0.02 : 0.004;
  fixtures::write_run(dir / "runs/a", results, fixtures::config_yaml(8, 32));
  const std::vector<CaseVerdicts> verdicts = verdicts_of({dir / "runs/a"});
  const RelationVerdict& moved = find(verdicts, "paper", text);
  EXPECT_EQ(moved.mean, Verdict::kFails);
  EXPECT_EQ(moved.failing, (std::vector<std::string>{"When2com (seed 1337: 2.00)"}));
  const std::vector<CaseVerdicts> without = verdicts_of({mrms_run(dir, "b", 1337, json::object())});
  EXPECT_EQ(find(without, "paper", text).mean, Verdict::kNotMeasured);
}

// The sweep points are trained runs too: one that moved fails the case's convergence and is named.
TEST(ReportRelations, ConvergenceCoversTheSweepPoints) {
  test::TempDir dir;
  json table = fixtures::mrms_results();
  for (auto& [name, m] : table["methods"].items()) m["val_last_quarter_range"] = 0.004;
  fixtures::write_run(dir / "runs/table", table, fixtures::config_yaml(8, 32));
  std::vector<fs::path> runs = {dir / "runs/table"};
  for (const auto& [q, range] : {std::pair<int, double>{2, 0.03}, {4, 0.004}}) {
    json point = table;
    point["query_size"] = q;
    point["methods"] = {{"when2com", table["methods"]["when2com"]}};
    point["methods"]["when2com"]["val_last_quarter_range"] = range;
    runs.push_back(dir / "runs" / ("q" + std::to_string(q)));
    fixtures::write_run(runs.back(), point, fixtures::config_yaml(q, 32));
  }
  const std::vector<CaseVerdicts> verdicts = verdicts_of(runs);
  const RelationVerdict& v = find(verdicts, "paper", kConvergedText);
  EXPECT_EQ(v.mean, Verdict::kFails);
  EXPECT_EQ(v.failing, (std::vector<std::string>{"When2com Q = 2 (seed 1337: 3.00)"}));
  runs.erase(runs.begin() + 1);  // without the point that moved
  const std::vector<CaseVerdicts> without = verdicts_of(runs);
  EXPECT_EQ(find(without, "paper", kConvergedText).mean, Verdict::kHolds);
}

TEST(ReportRelations, GroupingAgainstChanceNeedsTheChanceFromTheData) {
  MethodFigures when2com;
  when2com.name = "when2com";
  when2com.grouping_acc = 0.55;
  CaseFigures f;
  f.methods["when2com"] = &when2com;
  const Relation& twice = relation("When2com's grouping at least twice chance");
  EXPECT_EQ(twice.holds(f), Verdict::kNotMeasured);
  when2com.grouping_chance = 0.25;
  EXPECT_EQ(twice.holds(f), Verdict::kHolds);
  when2com.grouping_chance = 0.3;
  EXPECT_EQ(twice.holds(f), Verdict::kFails);
}

TEST(ReportRelations, GroupingRisingWithQueryToleratesAPointAndNeedsQ16) {
  std::vector<MethodFigures> points(3);
  CaseFigures f;
  const Relation& rising =
      relation("When2com's grouping rises with Q up to 16 (K = 16 sweep; no step down by more than a point)");
  const auto sweep = [&](std::vector<double> grouping, std::vector<long long> q) {
    f.query_sweep.clear();
    for (size_t i = 0; i < q.size(); ++i) {
      points[i].grouping_acc = grouping[i];
      f.query_sweep[q[i]] = &points[i];
    }
    return rising.holds(f);
  };
  EXPECT_EQ(sweep({0.20, 0.30, 0.295}, {1, 4, 16}), Verdict::kHolds);
  EXPECT_EQ(sweep({0.20, 0.40, 0.30}, {1, 4, 16}), Verdict::kFails);
  EXPECT_EQ(sweep({0.20, 0.40}, {1, 4}), Verdict::kNotMeasured);
}

TEST(ReportRelations, TheReportPrintsAndWritesEveryVerdict) {
  test::TempDir dir;
  const ReportSummary summary = write_report({{mrms_run(dir, "a", 1337, json::object())}, dir / "out"});
  const std::string line =
      "MRMS: When2com within 5 points of AllNorm on noisy frames: holds in 1 of 1 seeds; in the mean: yes";
  EXPECT_NE(std::find(summary.relations.begin(), summary.relations.end(), line), summary.relations.end());
  const std::string tables = read_text(dir / "out/tables.md");
  EXPECT_NE(
      tables.find("| When2com within 5 points of AllNorm on noisy frames | When2com noisy 56.52, AllNorm "
                  "noisy 57.85 | When2com noisy 56.52, AllNorm noisy 57.85 | yes | 1 of 1 |"),
      std::string::npos)
      << tables;
  EXPECT_NE(read_text(dir / "out/index.html").find("MRMS: the paper&#39;s relations"), std::string::npos);
  const json relations = json::parse(read_text(dir / "out/report.json"))["relations"];
  EXPECT_EQ(relations.size(), summary.relations.size());
}

}  // namespace
}  // namespace mapsim::report
