// Run folders that are parts of one table (one per case and method, as scripts/reproduce.sh writes
// them) are merged into one run; runs that differ, or share a method, stay apart.
#include <gtest/gtest.h>

#include "mapsim/common/io.hpp"
#include "mapsim/report/report.hpp"
#include "mapsim/report/run.hpp"
#include "report_fixtures.hpp"
#include "test_support.hpp"

namespace mapsim::report {
namespace {

using fixtures::json;

// dir/name: an MRMS run of the fixture's methods listed, at `iterations` steps, of `dataset` if given.
fs::path part(const test::TempDir& dir, const std::string& name, const std::vector<std::string>& methods,
              int iterations = 4, const fs::path& dataset = {}) {
  json results = fixtures::mrms_results();
  if (!dataset.empty()) results["dataset"] = dataset.string();
  json kept = json::object();
  for (const std::string& m : methods) kept[m] = results["methods"][m];
  results["methods"] = kept;
  results["iterations"] = iterations;
  fixtures::write_run(dir / "runs" / name, results, fixtures::config_yaml(8, 32, iterations));
  return dir / "runs" / name;
}

std::vector<std::string> names(const BenchRun& run) {
  std::vector<std::string> v;
  for (const MethodFigures& m : run.methods) v.push_back(m.name);
  return v;
}

TEST(ReportParts, RunsOfOneCaseAndSettingsWithoutACommonMethodMakeOneRun) {
  test::TempDir dir;
  const fs::path a = part(dir, "mrms-when2com", {"when2com"}),
                 b = part(dir, "mrms-other", {"nocom", "catall"});
  fixtures::write_selections(a, "when2com");
  fixtures::write_selections(b, "catall", false);
  const std::vector<BenchRun> runs = merge_parts({load_run(a), load_run(b)});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(names(runs[0]), (std::vector<std::string>{"when2com", "catall", "nocom"}));
  EXPECT_EQ(runs[0].parts, (std::vector<fs::path>{a, b}));
  EXPECT_EQ(runs[0].label(), (dir / "runs").string() + "/{mrms-when2com, mrms-other}");
  ASSERT_EQ(runs[0].selections.size(), 2u);
  EXPECT_EQ(runs[0].selections.at("catall").path, b / "catall/selections.json");
}

TEST(ReportParts, RunsThatShareAMethodOrDifferInASettingStayApart) {
  test::TempDir dir;
  const fs::path a = part(dir, "a", {"when2com", "nocom"}), b = part(dir, "b", {"nocom", "catall"});
  const fs::path longer = part(dir, "longer", {"allnorm"}, 8);
  const std::vector<BenchRun> runs = merge_parts({load_run(a), load_run(b), load_run(longer)});
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].label(), a.string());
  EXPECT_EQ(names(runs[1]), (std::vector<std::string>{"catall", "nocom"}));
  EXPECT_EQ(runs[2].parts.size(), 1u);
}

TEST(ReportParts, ADatasetReachedThroughASymlinkIsTheSameDataset) {
  test::TempDir dir;
  fs::create_directories(dir / "data");
  fs::create_directories(dir / "other");
  fs::create_directory_symlink(dir / "data", dir / "link");
  const fs::path a = part(dir, "a", {"when2com"}, 4, dir / "data"),
                 b = part(dir, "b", {"nocom"}, 4, dir / "link");
  const fs::path c = part(dir, "c", {"catall"}, 4, dir / "other");
  const std::vector<BenchRun> runs = merge_parts({load_run(a), load_run(b), load_run(c)});
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].parts, (std::vector<fs::path>{a, b}));
  EXPECT_EQ(runs[1].label(), c.string());
}

TEST(ReportParts, TheReportShowsThePartsAsOneTableAndListsThem) {
  test::TempDir dir;
  const fs::path a = part(dir, "mrms-when2com", {"when2com"}),
                 b = part(dir, "mrms-rest", {"nocom", "catall"});
  write_report({{a, b}, dir / "out"});
  const std::string tables = read_text(dir / "out/tables.md");
  for (const char* row : {"| When2com |", "| CatAll |", "| OccDeg |"})
    EXPECT_NE(tables.find(row), std::string::npos) << row;
  EXPECT_NE(tables.find("| 1 | ../runs/{mrms-when2com, mrms-rest} | MRMS |"), std::string::npos) << tables;
  EXPECT_EQ(tables.find("| 2 |"), std::string::npos) << "one run, not two";
  const json j = json::parse(read_text(dir / "out/report.json"));
  ASSERT_EQ(j["inputs"].size(), 1u);
  EXPECT_EQ(j["inputs"][0]["parts"], json::array({"../runs/mrms-when2com", "../runs/mrms-rest"}));
  EXPECT_EQ(j["inputs"][0]["methods"], json::array({"when2com", "catall", "nocom"}));
}

}  // namespace
}  // namespace mapsim::report
