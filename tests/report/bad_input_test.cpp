// mapsim report's bad inputs, one CTest case each: one line on stderr naming the file or folder at
// fault, a non-zero exit, and nothing written (no file or folder appears or changes).
#include "bad_input.hpp"

#include <gtest/gtest.h>

#include "mapsim/common/io.hpp"
#include "report_fixtures.hpp"

namespace mapsim::report {
namespace {

using fixtures::json;

using test::BadInput;
using test::write;

std::vector<std::string> args(const fs::path& dir) {
  return {"report", (dir / "run").string(), "--out", (dir / "out").string()};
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

const BadInput kCases[] = {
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
    {"TextForAFigureByDegradation",
     [](const fs::path& d) {
       return with_results(d, [](json& r) {
         r["methods"]["when2com"]["noisy_by_degradation"] = {{"occlusion", "low"}};
       });
     },
     {"{dir}/run/results.json: methods.when2com.noisy_by_degradation.occlusion: expected a number or null"}},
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

class ReportBadInput : public testing::TestWithParam<BadInput> {};

TEST_P(ReportBadInput, OneLineNamingTheCulpritNonZeroExitNothingWritten) {
  test::expect_refused_cleanly(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Report, ReportBadInput, testing::ValuesIn(kCases), test::bad_input_name);

}  // namespace
}  // namespace mapsim::report
