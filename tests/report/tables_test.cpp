// The report's tables from hand-made results.json files: layout, row order and exact cells.
#include "mapsim/report/tables.hpp"

#include <gtest/gtest.h>

#include "mapsim/report/paper.hpp"
#include "mapsim/report/plots.hpp"
#include "mapsim/report/run.hpp"
#include "report_fixtures.hpp"
#include "test_support.hpp"

namespace mapsim::report {
namespace {

using fixtures::json;
using Row = std::vector<std::string>;

BenchRun load(const test::TempDir& dir, const std::string& name, const json& results) {
  fixtures::write_run(dir / name, results);
  return load_run(dir / name);
}

TEST(ReportTables, MrmsRowsInThePaperOrderWithExactCells) {
  test::TempDir dir;
  const BenchRun run = load(dir, "run", fixtures::mrms_results());
  const Table t = segmentation_table({&run}, "MRMS");
  EXPECT_EQ(t.header, (Row{"Model", "MRMS MBpf / links", "MRMS Noisy", "MRMS Normal", "MRMS Avg",
                           "MRMS WhenToCom", "MRMS Grouping"}));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0], (Row{"AllNorm", "0 / 0.00", "57.85", "57.74", "57.80", "-", "-"}));
  EXPECT_EQ(t.rows[1], (Row{"OccDeg", "0 / 0.00", "30.06", "56.31", "43.19", "-", "-"}));
  EXPECT_EQ(t.rows[2], (Row{"CatAll", "2.5 / 5.00", "29.07", "51.83", "40.45", "-", "-"}));
  EXPECT_EQ(t.rows[3], (Row{"When2com", "0.385 / 0.77", "56.52", "58.04", "57.28", "90.00", "80.00"}));
}

// A method the paper does not have needs no edit of the report: its row is named by results.json's
// label and follows the paper's rows; a label also overrides the paper's name.
TEST(ReportTables, AMethodNamesItsOwnRowAndOneThePaperLacksComesLast) {
  test::TempDir dir;
  json results = fixtures::mrms_results();
  results["methods"]["gossip"] = fixtures::segmentation_method(0.31, 0.52, 0.415, 2, 1.0);
  results["methods"]["gossip"]["label"] = "Gossip";
  results["methods"]["catall"]["label"] = "CatAll (ours)";
  const BenchRun run = load(dir, "run", results);
  const Table t = segmentation_table({&run}, "MRMS");
  ASSERT_EQ(t.rows.size(), 5u);
  EXPECT_EQ(t.rows[2][0], "CatAll (ours)");
  EXPECT_EQ(t.rows[3][0], "When2com");
  EXPECT_EQ(t.rows[4], (Row{"Gossip", "1 / 2.00", "31.00", "52.00", "41.50", "-", "-"}));
}

TEST(ReportTables, MrmsAndMrmpsSideBySideWithDashesWhereAMethodIsAbsent) {
  test::TempDir dir;
  const BenchRun mrms = load(dir, "mrms", fixtures::mrms_results());
  json mrmps_results = fixtures::mrms_results();
  mrmps_results["case"] = "mrmps";
  mrmps_results["methods"] = {{"tarmac", fixtures::segmentation_method(0.2978, 0.5139, 0.4059, 4, 2.0)}};
  const BenchRun mrmps = load(dir, "mrmps", mrmps_results);
  const Table t = segmentation_table({&mrms, &mrmps}, "MRMS and MRMPS");
  EXPECT_EQ(t.header,
            (Row{"Model", "MRMS MBpf / links", "MRMS Noisy", "MRMS Normal", "MRMS Avg", "MRMS WhenToCom",
                 "MRMS Grouping", "MRMPS MBpf / links", "MRMPS Noisy", "MRMPS Normal", "MRMPS Avg"}));
  ASSERT_EQ(t.rows.size(), 5u);
  EXPECT_EQ(t.rows[3], (Row{"TarMac", "-", "-", "-", "-", "-", "-", "2 / 4.00", "29.78", "51.39", "40.59"}));
  EXPECT_EQ(t.rows[4], (Row{"When2com", "0.385 / 0.77", "56.52", "58.04", "57.28", "90.00", "80.00", "-", "-",
                            "-", "-"}));
}

// One table per case: the paper's figure in brackets after ours in the paper method's row (not in the
// reference code's), the paper's rows we did not run, and the relations' verdicts in the last column.
TEST(ReportTables, ThePapersFiguresStandBesideOursWithTheVerdicts) {
  test::TempDir dir;
  json results = fixtures::mrms_results();
  results["methods"]["when2com"]["miou_noisy"] = 0.5;
  std::vector<BenchRun> runs = {load(dir, "run", results)};
  MethodFigures reference = *runs[0].method("when2com");
  reference.variant = "reference";
  runs[0].methods.push_back(reference);
  const std::vector<Table> tables = result_tables(runs, {{"mrms", {{"when2com", "R5 no (0 of 1)"}}}});
  ASSERT_EQ(tables.size(), 1u) << "no separate table of the paper";
  EXPECT_EQ(tables[0].title, "MRMS");
  EXPECT_EQ(tables[0].header, (Row{"Model", "MRMS MBpf / links", "MRMS Noisy", "MRMS Normal", "MRMS Avg",
                                   "MRMS WhenToCom", "MRMS Grouping", "MRMS Relations"}));
  EXPECT_NE(tables[0].caption.find("in brackets the paper's figure"), std::string::npos);
  ASSERT_EQ(tables[0].rows.size(), 10u);  // the paper's 9 methods and the reference code's When2com
  EXPECT_EQ(tables[0].rows[0],
            (Row{"AllNorm", "0 / 0.00", "57.85 (57.85)", "57.74 (57.74)", "57.80 (57.80)", "-", "-", "-"}));
  EXPECT_EQ(tables[0].rows[5],
            (Row{"TarMac", "- (2.5 / 5.00)", "- (51.09)", "- (56.74)", "- (53.92)", "-", "-", "-"}));
  EXPECT_EQ(tables[0].rows[8], (Row{"When2com", "0.385 / 0.77 (0.385 / 0.77)", "50.00 (56.52)",
                                    "58.04 (58.04)", "57.28 (57.28)", "90.00", "80.00", "R5 no (0 of 1)"}));
  EXPECT_EQ(tables[0].rows[9], (Row{"When2com (reference code)", "0.385 / 0.77", "50.00", "58.04", "57.28",
                                    "90.00", "80.00", "-"}));
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// The paper's figure of accuracy against bandwidth, drawn with ours: our CatAll and When2com, and the
// paper's six methods with a bandwidth, each at two measures.
TEST(ReportPlots, BandwidthDrawsThePapersFiguresBesideOurs) {
  test::TempDir dir;
  const BenchRun run = load(dir, "run", fixtures::mrms_results());
  std::string note;
  const std::string svg = bandwidth_plot(run, note);
  EXPECT_EQ(count(svg, "class=\"point\""), 2u * 2u + 6u * 2u) << svg;
  EXPECT_NE(svg.find("the paper: mIoU avg"), std::string::npos);
  EXPECT_NE(svg.find("ours and the paper&#39;s"), std::string::npos);
}

TEST(ReportTables, ShapesGivesLinksAsAFractionOfFullConnectivity) {
  test::TempDir dir;
  json results = {{"case", "shapes"}, {"dataset", "/nonexistent"}};
  results["methods"] = {
      {"when2com",
       {{"accuracy", 0.8072},
        {"accuracy_normal", 0.9},
        {"links", 0.88},
        {"mbpf", 1.32},
        {"when2com_acc", 0.75},
        {"grouping_acc", nullptr}}},
      {"catall", {{"accuracy", 0.7382}, {"accuracy_normal", nullptr}, {"links", 5}, {"mbpf", 8}}},
      {"nocom", {{"accuracy", 0.5502}, {"accuracy_normal", 0.91}, {"links", 0}, {"mbpf", 0}}}};
  const BenchRun run = load(dir, "run", results);
  EXPECT_EQ(run.num_agents, 6);  // from CatAll's N - 1 links: no dataset, no selections
  const Table t = shapes_table(run, "3D shapes");
  EXPECT_EQ(t.header,
            (Row{"Model", "Bandwidth (links / MBpf)", "Degraded", "Normal", "WhenToCom", "Grouping"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0], (Row{"OccDeg", "0.000 / 0", "55.02", "91.00", "-", "-"}));
  EXPECT_EQ(t.rows[1], (Row{"CatAll", "1.000 / 8", "73.82", "-", "-", "-"}));
  EXPECT_EQ(t.rows[2], (Row{"When2com", "0.176 / 1.32", "80.72", "90.00", "75.00", "-"}));
  const BenchRun paper = paper_run("shapes");
  const Table beside = shapes_table(run, "3D shapes", {{&paper}, {}});
  EXPECT_EQ(beside.rows.back(),
            (Row{"When2com", "0.176 / 1.32 (0.176 / 1.32)", "80.72 (80.72)", "90.00", "75.00", "-"}));
}

TEST(ReportTables, SrmsHasWhenToComAndGroupingColumns) {
  test::TempDir dir;
  json results = fixtures::mrms_results();
  results["case"] = "srms";
  const BenchRun run = load(dir, "run", results);
  const Table t = srms_table(run, "SRMS");
  EXPECT_EQ(t.header, (Row{"Model", "MBpf", "Noisy", "Normal", "Avg", "WhenToCom", "Grouping"}));
  EXPECT_EQ(t.rows.back(), (Row{"When2com", "0.385", "56.52", "58.04", "57.28", "90.00", "80.00"}));
  const BenchRun paper = paper_run("srms");
  const Table beside = srms_table(run, "SRMS", {{&paper}, {}});
  EXPECT_EQ(beside.rows.back(),
            (Row{"When2com", "0.385 (0.98)", "56.52", "58.04", "57.28", "90.00", "80.00"}));
}

TEST(ReportTables, OlderResultsWithoutQueryAndKeySizeReadAsUnknown) {
  test::TempDir dir;
  json results = fixtures::mrms_results();
  for (const char* key : {"query_size", "key_size", "width", "output_stride"}) results.erase(key);
  const std::vector<BenchRun> runs = {load(dir, "run", results)};
  EXPECT_EQ(runs[0].query_size, 0);
  const Table t = runs_table(runs);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0], (Row{"1", (dir / "run").string(), "MRMS", "32x32", "4", "-", "-", "-", "-", "4", "-",
                            "/nonexistent/dataset"}));
}

TEST(ReportTables, PerClassIouNamesTheClassesAndPairsNoisyWithNormal) {
  test::TempDir dir;
  json results = fixtures::mrms_results();
  results["classes"] = {"road", "car"};
  results["methods"]["when2com"]["class_iou_noisy"] = {0.5, nullptr};
  results["methods"]["when2com"]["class_iou_normal"] = {0.625, 0.25};
  const Table t = class_iou_table(load(dir, "run", results), "IoU per class");
  EXPECT_EQ(t.header, (Row{"Model", "road", "car"}));
  EXPECT_EQ(t.rows, (std::vector<Row>{{"When2com", "50.00 / 62.50", "- / 25.00"}}));
}

TEST(ReportTables, ByDegradationHasOneColumnPerKindAndDashesWhereAMethodLacksOne) {
  test::TempDir dir;
  json results = fixtures::mrms_results();
  results["methods"]["when2com"]["noisy_by_degradation"] = {{"occlusion", 0.5}, {"gaussian_noise", 0.625}};
  results["methods"]["catall"]["noisy_by_degradation"] = {{"occlusion", 0.25}};
  const Table t = degradation_table(load(dir, "run", results), "by degradation");
  EXPECT_EQ(t.header, (Row{"Model", "gaussian_noise", "occlusion", "All degraded"}));
  EXPECT_EQ(t.rows,
            (std::vector<Row>{{"CatAll", "-", "25.00", "29.07"}, {"When2com", "62.50", "50.00", "56.52"}}));
}

TEST(ReportTables, ByDegradationOfAnOlderRunHasNoRows) {
  test::TempDir dir;
  EXPECT_TRUE(degradation_table(load(dir, "run", fixtures::mrms_results()), "by degradation").rows.empty());
}

// Only a learned selection has the soft and oracle figures; its row reads them beside its own.
TEST(ReportTables, SelectionDiagnosticsOfTheMethodsThatLearnOne) {
  test::TempDir dir;
  json results = fixtures::mrms_results();
  json& w = results["methods"]["when2com"];
  w.update({{"links_noisy", 1.5},
            {"links_normal", 0.25},
            {"soft_noisy", 0.5},
            {"soft_normal", 0.5625},
            {"soft_links", 5},
            {"oracle_noisy", 0.625},
            {"oracle_normal", 0.59375},
            {"oracle_links", 0.4}});
  results["methods"]["catall"].update({{"links_noisy", 5}, {"links_normal", 5}});
  const Table t = selection_diagnostics_table(load(dir, "run", results), "links");
  EXPECT_EQ(t.header, (Row{"Model", "Links noisy / normal", "Own links", "Soft", "Oracle", "Oracle links"}));
  EXPECT_EQ(t.rows, (std::vector<Row>{{"When2com", "1.50 / 0.25", "56.52 / 58.04", "50.00 / 56.25",
                                       "62.50 / 59.38", "0.40"}}));
  EXPECT_TRUE(selection_diagnostics_table(load(dir, "old", fixtures::mrms_results()), "links").rows.empty());
}

TEST(ReportTables, CasesAreNamedAsThePaperNamesThem) {
  EXPECT_EQ(case_label("mrms"), "MRMS");
  EXPECT_EQ(case_label("srms"), "SRMS");
  EXPECT_EQ(case_label("shapes"), "3D shapes");
}

TEST(ReportTables, MarkdownAndHtmlOfOneTable) {
  const Table t{"T", "caption", {"Model", "A|B"}, {{"When2com", "1 < 2"}}};
  EXPECT_EQ(to_markdown(t), "### T\n\ncaption\n\n| Model | A\\|B |\n|---|---|\n| When2com | 1 < 2 |\n\n");
  EXPECT_EQ(to_html(t),
            "<h3>T</h3>\n<p "
            "class=\"caption\">caption</p>\n<table>\n<thead><tr><th>Model</th><th>A|B</th></tr></thead>\n"
            "<tbody>\n<tr><td>When2com</td><td>1 &lt; 2</td></tr>\n</tbody>\n</table>\n");
}

}  // namespace
}  // namespace mapsim::report
