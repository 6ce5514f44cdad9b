// mapsim report's bad inputs, one CTest case each: one line on stderr naming the file or folder at
// fault, a non-zero exit, and nothing written (no file or folder appears or changes).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "mapsim/common/io.hpp"
#include "report_fixtures.hpp"
#include "test_support.hpp"

namespace mapsim::report {
namespace {

using fixtures::json;

struct BadReport {
  const char* name;
  // Writes the case's run folder(s) under `dir` and returns mapsim's arguments; the report goes to dir/out.
  std::function<std::vector<std::string>(const fs::path& dir)> setup;
  std::vector<std::string> message;  // substrings of the one-line message ("{dir}" = the test folder)
};

std::vector<std::string> args(const fs::path& dir) {
  return {"report", (dir / "run").string(), "--out", (dir / "out").string()};
}
void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}
std::vector<std::string> with_results(const fs::path& dir, const std::function<void(json&)>& edit) {
  json results = fixtures::mrms_results();
  edit(results);
  fixtures::write_run(dir / "run", results);
  return args(dir);
}

// A valid run, then `text` written at dir/`rel`: a file of the run, or in the output folder.
std::vector<std::string> with_file(const fs::path& dir, const std::string& rel, const std::string& text) {
  auto a = with_results(dir, [](json&) {});
  write(dir / rel, text);
  return a;
}

const BadReport kCases[] = {
    {"MissingRunFolder", [](const fs::path& d) { return args(d); }, {"{dir}/run: no such run folder"}},
    {"RunFolderWithoutResultsJson",
     [](const fs::path& d) {
       fs::create_directories(d / "run");
       return args(d);
     },
     {"{dir}/run/results.json: no such file"}},
    {"CorruptResultsJson",
     [](const fs::path& d) {
       write(d / "run/results.json", "{\"case\": \"mrms\", \"methods\": {");
       return args(d);
     },
     {"{dir}/run/results.json: not valid JSON"}},
    {"ResultsJsonNotAnObject",
     [](const fs::path& d) {
       write(d / "run/results.json", "[1, 2]");
       return args(d);
     },
     {"{dir}/run/results.json: expected an object"}},
    {"UnknownCase",
     [](const fs::path& d) { return with_results(d, [](json& r) { r["case"] = "mrmx"; }); },
     {"{dir}/run/results.json: case: 'mrmx'"}},
    {"TextForAFigure",
     [](const fs::path& d) {
       return with_results(d, [](json& r) { r["methods"]["when2com"]["miou_noisy"] = "high"; });
     },
     {"{dir}/run/results.json: methods.when2com.miou_noisy: expected a number"}},
    {"MethodsMissing",
     [](const fs::path& d) { return with_results(d, [](json& r) { r.erase("methods"); }); },
     {"{dir}/run/results.json: methods:"}},
    {"CorruptSelectionsJson",
     [](const fs::path& d) { return with_file(d, "run/when2com/selections.json", "{\"frames\": ["); },
     {"{dir}/run/when2com/selections.json: not valid JSON"}},
    {"SelectionsMatrixOfTheWrongSize",
     [](const fs::path& d) {
       auto a = with_results(d, [](json&) {});
       fixtures::write_selections(d / "run", "when2com");
       json s = json::parse(read_text(d / "run/when2com/selections.json"));
       s["frames"][0]["attention"] = {{1.0, 0.0}, {0.0, 1.0}};
       write(d / "run/when2com/selections.json", s.dump());
       return a;
     },
     {"{dir}/run/when2com/selections.json: frames[0].attention: expected 3 rows"}},
    {"CorruptConfigYaml",
     [](const fs::path& d) { return with_file(d, "run/config.yaml", "a: [1,\n"); },
     {"{dir}/run/config.yaml: not valid YAML"}},
    {"ForeignNonEmptyOutputFolder",
     [](const fs::path& d) { return with_file(d, "out/notes.txt", "mine\n"); },
     {"{dir}/out: not empty and not a previous report (notes.txt"}},
    {"PreviousReportWithAForeignFile",
     [](const fs::path& d) {
       auto a = with_results(d, [](json&) {});
       write(d / "out/report.json",
             json{{"generator", "mapsim report"}, {"files", {"index.html", "report.json"}}}.dump());
       write(d / "out/index.html", "<html></html>\n");
       write(d / "out/plots/mine.svg", "<svg/>\n");
       return a;
     },
     {"{dir}/out: not empty and not a previous report (plots/mine.svg"}},
    {"OutputIsAFile",
     [](const fs::path& d) { return with_file(d, "out", "a file\n"); },
     {"{dir}/out: exists and is not a folder"}},
    {"NoRunFolder",
     [](const fs::path& d) {
       return std::vector<std::string>{"report", "--out", (d / "out").string()};
     },
     {"RUNDIR"}},
};

// Every file and folder under `dir` with its contents, to see that nothing changed.
std::vector<std::string> snapshot(const fs::path& dir) {
  std::vector<std::string> entries;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    entries.push_back(fs::relative(e.path(), dir).string() +
                      (e.is_regular_file() ? std::string("=").append(read_text(e.path())) : "/"));
  std::sort(entries.begin(), entries.end());
  return entries;
}

std::string replace_dir(std::string text, const fs::path& dir) {
  const std::string key = "{dir}";
  if (const size_t at = text.find(key); at != std::string::npos) text.replace(at, key.size(), dir.string());
  return text;
}

// gtest prints a parameter in test listings (and so in CTest's names): the case's name, not its bytes.
void PrintTo(const BadReport& c, std::ostream* os) { *os << c.name; }

class ReportBadInput : public testing::TestWithParam<BadReport> {};

TEST_P(ReportBadInput, OneLineNamingTheCulpritNonZeroExitNothingWritten) {
  const BadReport& c = GetParam();
  test::TempDir dir;
  const std::vector<std::string> arguments = c.setup(dir.path());
  const std::vector<std::string> before = snapshot(dir.path());
  const test::RunResult result = test::run_mapsim(arguments);
  EXPECT_EQ(result.signal, 0) << result.err;
  EXPECT_GT(result.exit_code, 0) << result.out;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  for (const std::string& part : c.message)
    EXPECT_NE(result.err.find(replace_dir(part, dir.path())), std::string::npos)
        << "expected '" << replace_dir(part, dir.path()) << "' in: " << result.err;
  EXPECT_EQ(snapshot(dir.path()), before) << "something was written";
}

INSTANTIATE_TEST_SUITE_P(Report, ReportBadInput, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<BadReport>& param_info) {
                           return std::string(param_info.param.name);
                         });

}  // namespace
}  // namespace mapsim::report
