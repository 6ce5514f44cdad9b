// scripts/reproduce.sh at the smoke preset: the whole grid in one process, and split over two shares
// running at the same time (--jobs 2, the default on two cores), give the same datasets and the same
// figures, and a report; a cut-down grid (--cases, --methods) makes every seed's and variant's runs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "mapsim/common/io.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

// Every run's metrics without the timings, by run name.
nlohmann::json figures(const fs::path& runs) {
  nlohmann::json all = nlohmann::json::object();
  for (const auto& run : fs::directory_iterator(runs)) {
    nlohmann::json methods = nlohmann::json::parse(read_text(run.path() / "results.json"))["methods"];
    for (auto& [name, m] : methods.items())
      for (const char* timing : {"train_images_per_s", "train_seconds"}) m.erase(timing);
    all[run.path().filename().string()] = methods;
  }
  return all;
}

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs the script at the smoke preset into dir/out with `flags`; "" on success, else its log.
std::string reproduce(const fs::path& dir, const std::string& out, const std::string& flags) {
  const std::string script = (test::source_dir() / "scripts/reproduce.sh").string();
  const std::string log = (dir / (out + ".log")).string();
  const std::string command = "'" + script + "' --preset smoke --threads 1 " + flags +
                              " --mapsim '" MAPSIM_BINARY "' --out '" + (dir / out).string() + "' > '" + log +
                              "' 2>&1";
  return shell(command) == 0 ? std::string() : read_text(log);  // the log where it failed
}

// Run folders by name.
std::set<std::string> run_names(const fs::path& runs) {
  std::set<std::string> names;
  for (const auto& run : fs::directory_iterator(runs)) names.insert(run.path().filename().string());
  return names;
}

TEST(Reproduce, TwoSharesGiveTheFiguresOfOneRun) {
  if (!MAPSIM_WITH_BENCHMARK) GTEST_SKIP() << "built with MAPSIM_WITH_BENCHMARK=OFF: no mapsim bench";
  TempDir dir;
  // The paper variant only: the reference runs would add a third to a test that CI runs twice.
  ASSERT_EQ(reproduce(dir.path(), "whole", "--variants paper --jobs 1"), "");
  // Share 0 runs its half, then waits for share 1 and writes the report.
  ASSERT_EQ(reproduce(dir.path(), "split", "--variants paper --jobs 2"), "");

  for (const char* c : {"srms", "mrms", "mrmps", "shapes"}) {
    EXPECT_EQ(shell("diff -r '" + (dir / "whole/data" / c).string() + "' '" +
                    (dir / "split/data" / c).string() + "' > /dev/null"),
              0)
        << c;
  }
  const nlohmann::json whole = figures(dir / "whole/runs");
  // A run per case and method (11 on each segmentation case, 12 on 3D shapes with MVCNN), eight query
  // sizes and three more key sizes, less the preset's own (Q = 8, K = 16): the shapes table's When2com
  // (shapes-when2com) is that point, and the report takes it from there.
  EXPECT_EQ(whole.size(), 3 * 11 + 12 + 10u);
  EXPECT_EQ(whole["mrms-when2com-s1337"].size(), 1u);
  EXPECT_FALSE(whole.contains("shapes-q8-k16-s1337"));
  const std::string tables = read_text(dir / "whole/report/tables.md");
  // The report makes one table of each case's runs: one run per case in its list, then the sweep points.
  for (const char* c : {"srms", "mrms", "mrmps"})
    EXPECT_NE(tables.find(std::string("../runs/{") + c + "-allnorm-s1337, " + c + "-nocom-s1337, "),
              std::string::npos)
        << c;
  EXPECT_NE(tables.find("| 8 | ../runs/{shapes-allnorm-s1337, shapes-nocom-s1337, "), std::string::npos)
      << tables;
  EXPECT_NE(tables.find("| 14 | "), std::string::npos);
  EXPECT_EQ(tables.find("| 15 | "), std::string::npos);
  EXPECT_EQ(figures(dir / "split/runs"), whole);
  // The tables name each run's folder relative to the report, so the two are the same to the byte.
  EXPECT_EQ(read_text(dir / "split/report/tables.md"), read_text(dir / "whole/report/tables.md"));
  EXPECT_TRUE(fs::exists(dir / "split/report/index.html"));
  EXPECT_TRUE(fs::exists(dir / "split/timings.tsv"));
}

TEST(Reproduce, EverySeedAndVariantGetsItsOwnRun) {
  if (!MAPSIM_WITH_BENCHMARK) GTEST_SKIP() << "built with MAPSIM_WITH_BENCHMARK=OFF: no mapsim bench";
  TempDir dir;
  ASSERT_EQ(reproduce(dir.path(), "cut", "--cases mrms --methods nocom,when2com --seeds 2 --jobs 2"), "");
  // The methods whose reference variant differs, as the script asks; none from a binary without it.
  const std::string listed = (dir / "reference.txt").string();
  std::set<std::string> expected = {"mrms-nocom-s1337", "mrms-nocom-s1", "mrms-when2com-s1337",
                                    "mrms-when2com-s1"};
  if (shell("'" MAPSIM_BINARY "' bench --split mrms --print-methods --variant reference > '" + listed +
            "' 2>/dev/null") == 0) {
    std::istringstream methods(read_text(listed));
    for (std::string m; methods >> m;)
      if (m == "nocom" || m == "when2com")
        for (const char* seed : {"1337", "1"}) expected.insert("mrms-" + m + "-ref-s" + seed);
  } else {
    EXPECT_NE(read_text(dir / "cut.log").find("no reference-variant runs"), std::string::npos);
  }
  EXPECT_EQ(run_names(dir / "cut/runs"), expected);
  EXPECT_EQ(read_text(dir / "cut/configs/mrms-when2com-s1.yaml"), "seed: 1\n");
  if (expected.count("mrms-when2com-ref-s1")) {
    EXPECT_EQ(read_text(dir / "cut/configs/mrms-when2com-ref-s1.yaml"), "seed: 1\nvariant: reference\n");
  }
  const nlohmann::json runs = figures(dir / "cut/runs");
  EXPECT_NE(runs["mrms-when2com-s1"], runs["mrms-when2com-s1337"]) << "the seed changes the figures";
}

TEST(Reproduce, ALineOfPrintMethodsIsOneRun) {
  if (!MAPSIM_WITH_BENCHMARK) GTEST_SKIP() << "built with MAPSIM_WITH_BENCHMARK=OFF: no mapsim bench";
  TempDir dir;
  // The reference AuxAttend tests the reference Who2com's checkpoint in Who2com's run ...
  const std::string cut = "--cases mrms --variants reference --seeds 1 --jobs 1 --methods ";
  ASSERT_EQ(reproduce(dir.path(), "both", cut + "who2com,auxattend"), "");
  EXPECT_EQ(run_names(dir / "both/runs"), std::set<std::string>{"mrms-who2com-ref-s1337"});
  const nlohmann::json both = figures(dir / "both/runs")["mrms-who2com-ref-s1337"];
  EXPECT_EQ(both["auxattend"]["trained_as"], "who2com") << both.dump();
  EXPECT_EQ(both["who2com"]["trained_as"], "");
  // ... and without it trains itself.
  ASSERT_EQ(reproduce(dir.path(), "alone", cut + "auxattend"), "");
  EXPECT_EQ(run_names(dir / "alone/runs"), std::set<std::string>{"mrms-auxattend-ref-s1337"});
  EXPECT_EQ(figures(dir / "alone/runs")["mrms-auxattend-ref-s1337"]["auxattend"]["trained_as"], "");
}

}  // namespace
}  // namespace mapsim
