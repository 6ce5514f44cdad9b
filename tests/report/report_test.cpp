// write_report on hand-made run folders: the files it writes, the notes it gives, replacing a previous
// report, and the graph pictures with and without the dataset's images.
#include "mapsim/report/report.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "mapsim/common/io.hpp"
#include "mapsim/report/graph_figure.hpp"
#include "mapsim/report/run.hpp"
#include "report_fixtures.hpp"
#include "test_support.hpp"

namespace mapsim::report {
namespace {

using fixtures::json;

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

// An MRMS run at dir/run whose When2com wrote selections.json over a dataset at dir/data.
fs::path run_with_selections(const test::TempDir& dir, bool images = true) {
  json results = fixtures::mrms_results();
  results["dataset"] = (dir / "data").string();
  fixtures::write_run(dir / "run", results, fixtures::config_yaml(8, 32));
  fixtures::write_selections(dir / "run", "when2com");
  fixtures::write_selections(dir / "run", "catall", false);
  if (images) fixtures::write_dataset_images(dir / "data");
  return dir / "run";
}

ReportSummary report(const std::vector<fs::path>& runs, const fs::path& out) {
  return write_report({runs, out});
}

// A report moves with its run folders: every path in it is relative to the report folder, none is of the
// machine it was made on (the runs and the dataset are given here as absolute paths).
TEST(Report, NoFileHoldsAnAbsolutePath) {
  test::TempDir dir;
  ASSERT_TRUE(dir.path().is_absolute());
  report({run_with_selections(dir)}, dir / "out");
  for (const std::string& file : test::list_files(dir / "out")) {
    if (file.ends_with(".png")) continue;
    const std::string text = read_text(dir / "out" / file);
    EXPECT_EQ(text.find(dir.path().string()), std::string::npos) << file;
    EXPECT_EQ(text.find(fs::path(dir.path()).parent_path().string() + "/"), std::string::npos) << file;
  }
  const json j = json::parse(read_text(dir / "out/report.json"));
  EXPECT_EQ(j["inputs"][0]["dir"], "../run");
  EXPECT_EQ(j["inputs"][0]["dataset"], "../data");
}

TEST(Report, WritesTablesPlotsGraphsPageAndListsThemInReportJson) {
  test::TempDir dir;
  const ReportSummary s = report({run_with_selections(dir)}, dir / "out");
  const std::vector<std::string> expected = {"tables.md",
                                             "plots/mrms-bandwidth.svg",
                                             "plots/mrms-selection.svg",
                                             "graphs/mrms-when2com-1.png",
                                             "index.html",
                                             "report.json"};
  EXPECT_EQ(s.files, expected);
  std::vector<std::string> sorted = expected;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(test::list_files(dir / "out"), sorted);
  const json j = json::parse(read_text(dir / "out/report.json"));
  EXPECT_EQ(j["generator"], kReportGenerator);
  EXPECT_EQ(j["files"].get<std::vector<std::string>>(), expected);
  EXPECT_EQ(j["inputs"][0]["case"], "mrms");
  EXPECT_EQ(j["inputs"][0]["selections"].size(), 2u);
}

TEST(Report, PageCountsItsImagesAndShowsTablesAsHtml) {
  test::TempDir dir;
  report({run_with_selections(dir)}, dir / "out");
  const std::string html = read_text(dir / "out/index.html");
  EXPECT_EQ(count(html, "<img "), 3u);
  EXPECT_NE(html.find("<body data-images=\"3\" data-loaded=\"0\">"), std::string::npos);
  EXPECT_NE(html.find("setAttribute('data-loaded'"), std::string::npos);
  EXPECT_NE(html.find("<td>When2com</td><td>0.385 / 0.77 (0.385 / 0.77)</td>"), std::string::npos);
  // Ours, the paper's figure in brackets, and the verdicts of the relations quoting When2com.
  EXPECT_NE(
      read_text(dir / "out/tables.md")
          .find("| When2com | 0.385 / 0.77 (0.385 / 0.77) | 56.52 (56.52) | 58.04 (58.04) | 57.28 (57.28) | "
                "90.00 | 80.00 | R"),
      std::string::npos);
}

TEST(Report, OneRunSaysThereIsNoSweepInsteadOfAnEmptyPlot) {
  test::TempDir dir;
  const ReportSummary s = report({run_with_selections(dir)}, dir / "out");
  EXPECT_NE(read_text(dir / "out/index.html").find("Only one run folder was given: a query size (Q) curve"),
            std::string::npos);
  EXPECT_EQ(std::count_if(s.files.begin(), s.files.end(),
                          [](const std::string& f) { return f.find("size") != std::string::npos; }),
            0);
}

TEST(Report, QuerySweepOfThreeRunsDrawsOneCurveOfThreePointsPerSeries) {
  test::TempDir dir;
  std::vector<fs::path> runs;
  for (int q : {4, 8, 16}) {
    json results = fixtures::mrms_results();
    results["query_size"] = q;
    results["methods"]["when2com"]["miou_noisy"] = 0.4 + 0.01 * q;
    results["methods"]["when2com"]["grouping_acc"] = 0.5 + 0.02 * q;
    results["methods"]["when2com"]["row_spread"] = 0.01 * q;
    runs.push_back(dir / std::string("q").append(std::to_string(q)));
    fixtures::write_run(runs.back(), results, fixtures::config_yaml(q, 32));
  }
  const ReportSummary s = report(runs, dir / "out");
  ASSERT_TRUE(fs::exists(dir / "out/plots/mrms-query-size.svg"));
  // mIoU noisy, mIoU avg and grouping accuracy: three series of three points.
  EXPECT_EQ(count(read_text(dir / "out/plots/mrms-query-size.svg"), "class=\"point\""), 9u);
  EXPECT_NE(read_text(dir / "out/plots/mrms-query-size.svg").find("When2com grouping accuracy"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out/plots/mrms-key-size.svg"));
  // Noisy, Normal, Avg, WhenToCom, Grouping (0.5 + 0.02 x 16), row spread (0.01 x 16), MBpf / links.
  EXPECT_NE(read_text(dir / "out/tables.md")
                .find("| 16 | " + runs[2].lexically_relative(dir / "out").string() +
                      " | 56.00 | 58.04 | 57.28 | 90.00 | 82.00 | 0.160 | 0.385 / 0.77 |"),
            std::string::npos);
}

TEST(Report, MethodWithoutSelectionsGetsANoteAndNoPicture) {
  test::TempDir dir;
  fixtures::write_run(dir / "run", fixtures::mrms_results());
  const ReportSummary s = report({dir / "run"}, dir / "out");
  EXPECT_FALSE(fs::exists(dir / "out/graphs"));
  ASSERT_FALSE(s.notes.empty());
  EXPECT_NE(
      read_text(dir / "out/index.html").find("no selections.json for AllNorm, OccDeg, CatAll, When2com"),
      std::string::npos);
}

// The dataset's path is relative to the report folder, which does not exist until the report is in
// place: the pictures must still find its images (every grid's first report drew the matrix only).
TEST(Report, GraphPicturesReadTheDatasetBeforeTheReportFolderExists) {
  test::TempDir dir;
  ASSERT_FALSE(fs::exists(dir / "out"));
  const ReportSummary s = report({run_with_selections(dir)}, dir / "out");
  EXPECT_TRUE(fs::exists(dir / "out/graphs/mrms-when2com-1.png"));
  EXPECT_EQ(read_text(dir / "out/index.html").find("could not be read"), std::string::npos);
  for (const std::string& note : s.notes)
    EXPECT_EQ(note.find("could not be read"), std::string::npos) << note;
}

TEST(Report, MovedDatasetDrawsTheMatrixOnlyAndSaysSo) {
  test::TempDir dir;
  report({run_with_selections(dir, false)}, dir / "out");
  EXPECT_TRUE(fs::exists(dir / "out/graphs/mrms-when2com-1.png"));
  EXPECT_NE(read_text(dir / "out/index.html").find("the dataset&#39;s images could not be read"),
            std::string::npos);
}

TEST(Report, GraphPictureWithImagesIsWiderThanTheMatrixAlone) {
  test::TempDir dir;
  run_with_selections(dir);
  const BenchRun run = load_run(dir / "run");
  const Selections& s = run.selections.at("when2com");
  const GraphFigure with = draw_graph_figure(s.frames[0], s.agents, run.dataset, "with");
  const GraphFigure without = draw_graph_figure(s.frames[0], s.agents, dir / "moved", "without");
  EXPECT_TRUE(with.images_read);
  EXPECT_FALSE(without.images_read);
  EXPECT_EQ(without.missing, "rgb/a0.png");  // relative to the dataset
  const cv::Mat a = cv::imdecode(with.png, cv::IMREAD_COLOR), b = cv::imdecode(without.png, cv::IMREAD_COLOR);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  EXPECT_GT(a.cols, b.cols);
  // Agent 1 is degraded: a red border just left of its tile (192 x 128 for 48 x 32 images; margin 16,
  // gap 32, title 34 + 4).
  const int left = 16 + 192 + 32, top = 34 + 4;
  const cv::Vec3b border = a.at<cv::Vec3b>(top + 64, left - 3);
  EXPECT_GT(border[2], 180);  // BGR: red
  EXPECT_LT(border[1], 100);
}

TEST(Report, PreviousReportIsReplacedWhole) {
  test::TempDir dir;
  report({run_with_selections(dir)}, dir / "out");
  fs::remove_all(dir / "run/when2com");
  const ReportSummary s = report({dir / "run"}, dir / "out");
  EXPECT_FALSE(fs::exists(dir / "out/graphs/mrms-when2com-1.png"));
  std::vector<std::string> sorted = s.files;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(test::list_files(dir / "out"), sorted);
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find(".out."), std::string::npos)
        << "left behind: " << entry.path();
}

TEST(Report, WhatAKilledReportLeftBesideTheFolderIsRemoved) {
  test::TempDir dir;
  fs::create_directories(dir / ".out.999999999.tmp/plots");  // no such pid
  fs::create_directories(dir / ".out.999999999.old");
  report({run_with_selections(dir)}, dir / "out");
  EXPECT_FALSE(fs::exists(dir / ".out.999999999.tmp"));
  EXPECT_FALSE(fs::exists(dir / ".out.999999999.old"));
}

TEST(Report, EmptyOutputFolderIsUsed) {
  test::TempDir dir;
  fs::create_directories(dir / "out");
  report({run_with_selections(dir)}, dir / "out/");
  EXPECT_TRUE(fs::exists(dir / "out/index.html"));
}

}  // namespace
}  // namespace mapsim::report
