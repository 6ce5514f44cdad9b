// The whole chain on a tiny generated dataset: mapsim generate, mapsim bench, mapsim report, then the
// report's index.html opened in headless Chromium, which must load every image it shows.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <regex>

#include "mapsim/common/io.hpp"
#include "test_support.hpp"

namespace mapsim::report {
namespace {

namespace fs = std::filesystem;

const fs::path kChromium = "/usr/bin/chromium";

// The DOM after the page's scripts ran (Chromium's --dump-dom), or "" when Chromium failed.
std::string dump_dom(const fs::path& html, const fs::path& profile) {
  const std::string command = "timeout 180 " + kChromium.string() +
                              " --headless --no-sandbox --disable-gpu --disable-background-networking "
                              "--no-first-run --user-data-dir=" +
                              profile.string() + " --virtual-time-budget=5000 --dump-dom 'file://" +
                              fs::absolute(html).string() + "' 2>/dev/null";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return "";
  std::string out;
  std::array<char, 4096> buffer{};
  while (const size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) out.append(buffer.data(), n);
  ::pclose(pipe);
  return out;
}

TEST(ReportEndToEnd, BenchThenReportLoadsEveryImageInHeadlessChromium) {
  if (!MAPSIM_WITH_BENCHMARK) GTEST_SKIP() << "built with MAPSIM_WITH_BENCHMARK=OFF: no mapsim bench";
  ASSERT_TRUE(fs::exists(kChromium)) << kChromium
                                     << " is missing: run scripts/install_deps.sh (it installs chromium)";
  test::TempDir dir;
  const auto generated = test::run_mapsim(
      {"generate", "--preset", "ci", "--case", "mrms", "--out", (dir / "data").string(), "--quiet"});
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  const auto bench =
      test::run_mapsim({"bench", "--data", (dir / "data").string(), "--split", "mrms", "--methods",
                        "when2com,catall,nocom,allnorm", "--preset", "smoke", "--test-split", "train",
                        "--out", (dir / "run").string(), "--quiet", "--threads", "2"});
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  const auto report =
      test::run_mapsim({"report", (dir / "run").string(), "--out", (dir / "report").string()});
  ASSERT_EQ(report.exit_code, 0) << report.err;
  EXPECT_NE(report.out.find("report in"), std::string::npos) << report.out;

  EXPECT_NE(read_text(dir / "report/tables.md").find("| When2com |"), std::string::npos);
  EXPECT_NE(read_text(dir / "report/tables.md").find("mIoU % on the train split"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "report/plots/mrms-bandwidth.svg"));
  // A picture of When2com's graph exactly when the benchmark wrote its selections.
  EXPECT_EQ(fs::exists(dir / "report/graphs/mrms-when2com-1.png"),
            fs::exists(dir / "run/when2com/selections.json"));

  const std::string dom = dump_dom(dir / "report/index.html", dir / "chromium-profile");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex("<body data-images=\"(\\d+)\" data-loaded=\"(\\d+)\"")))
      << "no counted <body> in Chromium's DOM:\n"
      << dom.substr(0, 2000);
  EXPECT_GT(std::stoi(m[1]), 0);
  EXPECT_EQ(m[2], m[1]) << "images that did not load in Chromium";
}

}  // namespace
}  // namespace mapsim::report
