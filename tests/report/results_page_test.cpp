// scripts/results_page.sh: a results page's tables are the report's tables.md, put between its markers.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "mapsim/common/io.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

namespace fs = std::filesystem;

int results_page(const fs::path& report, const fs::path& page) {
  const std::string command = (test::source_dir() / "scripts/results_page.sh").string() + " " +
                              report.string() + " " + page.string() + " 2>/dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ResultsPage, ReplacesTheBlockBetweenTheMarkersWithTheTablesBelowTheirTitle) {
  test::TempDir dir;
  fs::create_directories(dir / "report");
  write_text_atomic(dir / "report/tables.md", "# MAPSim report: tables\n\n### MRMS\n\n| a | b |\n");
  write_text_atomic(dir / "page.md",
                    "reading\n<!-- tables: begin -->\nold figures\n<!-- tables: end -->\ngoals\n");
  ASSERT_EQ(results_page(dir / "report", dir / "page.md"), 0);
  EXPECT_EQ(read_text(dir / "page.md"),
            "reading\n<!-- tables: begin -->\n\n### MRMS\n\n| a | b |\n<!-- tables: end -->\ngoals\n");
  // Run again, the page is the same: nothing of the old block is left to accumulate.
  ASSERT_EQ(results_page(dir / "report", dir / "page.md"), 0);
  EXPECT_EQ(read_text(dir / "page.md"),
            "reading\n<!-- tables: begin -->\n\n### MRMS\n\n| a | b |\n<!-- tables: end -->\ngoals\n");
}

TEST(ResultsPage, APageWithoutMarkersOrAReportWithoutTablesIsRefusedAndLeftAsItWas) {
  test::TempDir dir;
  fs::create_directories(dir / "report");
  write_text_atomic(dir / "page.md", "no markers\n");
  EXPECT_NE(results_page(dir / "report", dir / "page.md"), 0);  // no tables.md
  write_text_atomic(dir / "report/tables.md", "### MRMS\n");
  EXPECT_NE(results_page(dir / "report", dir / "page.md"), 0);  // no markers
  EXPECT_EQ(read_text(dir / "page.md"), "no markers\n");
}

}  // namespace
}  // namespace mapsim
