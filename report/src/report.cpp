#include "mapsim/report/report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "html.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/report/graph_figure.hpp"
#include "mapsim/report/paper.hpp"
#include "mapsim/report/plots.hpp"
#include "mapsim/report/relations.hpp"
#include "mapsim/report/run.hpp"
#include "mapsim/report/svg.hpp"
#include "mapsim/report/sweep.hpp"
#include "mapsim/report/tables.hpp"
#include "output_dir.hpp"

namespace mapsim::report {

namespace {

// A method name as a file name part: letters, digits, '-' and '_' only.
std::string file_part(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s;
}

std::vector<uint8_t> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

// Each seed's own figures of a run: [{"seed", "parts", "methods": {key: {figure: value or null}}}].
nlohmann::json seeds_json(const BenchRun& run) {
  nlohmann::json seeds = nlohmann::json::array();
  for (const BenchRun& s : run.seed_runs) {
    nlohmann::json methods = nlohmann::json::object(), parts = nlohmann::json::array();
    for (const MethodFigures& m : s.methods) {
      nlohmann::json& figures = methods[method_key(m)] = nlohmann::json::object();
      for (const auto& [key, field] : figure_fields())
        figures[key] = std::isnan(m.*field) ? nlohmann::json(nullptr) : nlohmann::json(m.*field);
    }
    for (const fs::path& part : s.parts) parts.push_back(part.string());
    seeds.push_back({{"seed", s.seed}, {"parts", parts}, {"methods", methods}});
  }
  return seeds;
}

// Every verdict: [{"case", "variant", "relation", "mean", "holds", "measured", "failing"}].
nlohmann::json relations_json(const std::vector<CaseVerdicts>& verdicts) {
  const auto text = [](Verdict v) {
    return v == Verdict::kHolds ? "holds" : v == Verdict::kFails ? "fails" : "not measured";
  };
  nlohmann::json all = nlohmann::json::array();
  for (const CaseVerdicts& c : verdicts)
    for (const RelationVerdict& v : c.relations)
      all.push_back({{"case", c.case_name},
                     {"variant", c.variant},
                     {"relation", v.relation->text},
                     {"mean", text(v.mean)},
                     {"holds", v.holds},
                     {"measured", v.measured},
                     {"seeds", c.seeds},
                     {"failing", v.failing}});
  return all;
}

// Collects the report's files, its page and its Markdown tables while the sections are made.
class Builder {
 public:
  Builder(const std::vector<BenchRun>& runs, const fs::path& out)
      : runs_(runs), primary_(primary_runs(runs)), out_(out), verdicts_(evaluate_relations(runs)) {}

  void tables() {
    add_table(runs_table(runs_));
    html_ += "<h2>Results</h2>\n";
    markdown_ += "## Results\n\n";
    for (const Table& t : result_tables(runs_, relation_marks(verdicts_))) add_table(t);
  }

  void relations() {
    html_ += "<h2>The paper's relations</h2>\n";
    markdown_ += "## The paper's relations\n\n";
    for (const Table& t : relation_tables(runs_, verdicts_)) add_table(t);
  }

  void bandwidth_plots() {
    case_plots("Bandwidth against accuracy", "bandwidth", bandwidth_plot, [](const BenchRun& r) {
      return fmt::format("{}: MBpf (log scale) against {}; methods without communication as dashed levels",
                         case_label(r.case_name), r.segmentation() ? "mIoU" : "accuracy");
    });
  }

  void selection_plots() {
    case_plots("WhenToCom and grouping accuracy", "selection", selection_plot, [](const BenchRun& r) {
      return fmt::format(
          "{}: how often a method communicates exactly when its agent is degraded (WhenToCom), and "
          "picks the agent holding the needed view (Grouping)",
          case_label(r.case_name));
    });
  }

  void sweeps() {
    html_ += "<h2>Query and key size</h2>\n";
    markdown_ += "## Query and key size\n\n";
    for (SweptSetting setting : {SweptSetting::kQuerySize, SweptSetting::kKeySize}) {
      const std::string name = setting == SweptSetting::kQuerySize ? "query-size" : "key-size";
      const std::vector<Sweep> found = find_sweeps(runs_, setting);
      if (found.empty()) {
        add_note(
            runs_.size() == 1
                ? fmt::format(
                      "Only one run folder was given: a {} curve needs two or more runs of one case that "
                      "differ only in it",
                      setting_name(setting))
                : fmt::format("No two runs of one case differ only in the {}: no {} curve",
                              setting_name(setting), setting_name(setting)));
        continue;
      }
      std::map<std::string, int> per_case;
      for (const Sweep& sweep : found) {
        add_table(sweep_table(runs_, sweep));
        std::string note;
        const std::string svg = sweep_plot(runs_, sweep, note);
        const int k = ++per_case[sweep.case_name];
        if (svg.empty())
          add_note(note);
        else
          add_figure(
              fmt::format("plots/{}-{}{}.svg", sweep.case_name, name, k > 1 ? fmt::format("-{}", k) : ""),
              svg,
              fmt::format("{}: When2com against the {}, {} runs", case_label(sweep.case_name),
                          setting_name(setting), sweep.runs.size()));
      }
    }
  }

  void graphs() {
    html_ += "<h2>Learned communication graphs</h2>\n";
    for (size_t i : primary_) {
      const BenchRun& run = runs_[i];
      std::vector<std::string> without_file, without_matrix;
      std::string missing_image;
      for (const MethodFigures* m : methods_in_paper_order(run)) {
        const auto it = run.selections.find(method_key(*m));
        if (it == run.selections.end()) {
          without_file.push_back(row_name(*m));
          continue;
        }
        const Selections& s = it->second;
        int k = 0;
        for (const SelectionFrame& frame : s.frames) {
          if (frame.attention.empty()) continue;
          const GraphFigure figure = draw_graph_figure(
              frame, s.agents, dataset_of(run),
              fmt::format("{} {}, test frame {}", case_label(run.case_name), row_name(*m), frame.frame));
          if (!figure.images_read && missing_image.empty())
            missing_image = (run.dataset / figure.missing).string();
          add_figure(fmt::format("graphs/{}-{}-{}.png", run.case_name, file_part(method_key(*m)), ++k),
                     figure.png,
                     fmt::format("{} {}, test frame {}{}", case_label(run.case_name), row_name(*m),
                                 frame.frame, figure.images_read ? "" : " (matrix only)"));
        }
        if (k == 0) without_matrix.push_back(row_name(*m));
      }
      const auto names = [](const std::vector<std::string>& v) {
        return fmt::format("{}", fmt::join(v, ", "));
      };
      if (!missing_image.empty())
        add_note(fmt::format(
            "{}: the dataset's images could not be read (first: {}); the pictures show the matrix only",
            run.label(), missing_image));
      if (!without_file.empty())
        add_note(fmt::format(
            "{}: no selections.json for {} (a run from before they were written): no graph picture",
            run.label(), names(without_file)));
      if (!without_matrix.empty())
        add_note(fmt::format("{}: no learned attention matrix in the selections of {}", run.label(),
                             names(without_matrix)));
    }
  }

  std::vector<OutputFile> finish(const fs::path& out, ReportSummary& summary) {
    if (!notes_.empty()) {
      html_ += "<h2>Notes</h2>\n<ul>\n";
      for (const std::string& n : notes_) html_ += "<li>" + xml_escape(n) + "</li>\n";
      html_ += "</ul>\n";
    }
    files_.insert(files_.begin(), {"tables.md", bytes_of("# MAPSim report: tables\n\n" + markdown_)});
    files_.push_back({"index.html", bytes_of(html_page("MAPSim report", html_, images_))});

    nlohmann::json inputs = nlohmann::json::array();
    for (const BenchRun& r : runs_) {
      nlohmann::json methods = nlohmann::json::array(), selections = nlohmann::json::array();
      for (const MethodFigures& m : r.methods) methods.push_back(method_key(m));
      for (const auto& [name, s] : r.selections)  // relative to dir, also for another part's
        selections.push_back(s.path.lexically_relative(r.dir).generic_string());
      nlohmann::json parts = nlohmann::json::array();
      for (const fs::path& part : r.parts) parts.push_back(part.string());
      inputs.push_back({{"dir", r.dir.string()},
                        {"parts", parts},
                        {"case", r.case_name},
                        {"dataset", r.dataset.string()},
                        {"query_size", r.query_size},
                        {"key_size", r.key_size},
                        {"methods", methods},
                        {"selections", selections},
                        {"seeds", seeds_json(r)}});
    }
    nlohmann::json written = nlohmann::json::array();
    for (const OutputFile& f : files_) written.push_back(f.path);
    written.push_back("report.json");
    const nlohmann::json report = {{"generator", kReportGenerator},
                                   {"inputs", inputs},
                                   {"files", written},
                                   {"notes", notes_},
                                   {"relations", relations_json(verdicts_)}};
    files_.push_back({"report.json", bytes_of(report.dump(2) + "\n")});

    summary.out = out;
    for (const OutputFile& f : files_) summary.files.push_back(f.path);
    summary.notes = notes_;
    summary.relations = relation_lines(verdicts_);
    return std::move(files_);
  }

 private:
  // The run's dataset (empty if unknown), resolved without the file system: the report folder, which
  // the run's paths are relative to, does not exist until the report is in place.
  fs::path dataset_of(const BenchRun& run) const {
    return run.dataset.empty() ? fs::path() : (fs::absolute(out_) / run.dataset).lexically_normal();
  }

  // One plot per case, of its first run: `plot` gives the SVG, or "" and a note.
  void case_plots(const char* heading, const char* file, std::string (*plot)(const BenchRun&, std::string&),
                  const std::function<std::string(const BenchRun&)>& caption) {
    html_ += fmt::format("<h2>{}</h2>\n", heading);
    for (size_t i : primary_) {
      std::string note;
      const std::string svg = plot(runs_[i], note);
      if (svg.empty())
        add_note(note);
      else
        add_figure(fmt::format("plots/{}-{}.svg", runs_[i].case_name, file), svg, caption(runs_[i]));
    }
  }

  void add_table(const Table& t) {
    html_ += to_html(t);
    markdown_ += to_markdown(t);
  }
  void add_note(const std::string& note) {
    html_ += html_note(note);
    notes_.push_back(note);
  }
  void add_figure(const std::string& path, const std::string& text, const std::string& caption) {
    add_figure(path, bytes_of(text), caption);
  }
  void add_figure(const std::string& path, std::vector<uint8_t> bytes, const std::string& caption) {
    files_.push_back({path, std::move(bytes)});
    html_ += html_figure(path, caption);
    ++images_;
  }

  const std::vector<BenchRun>& runs_;
  std::vector<size_t> primary_;
  fs::path out_;  // the report folder, which every path of runs_ is relative to
  std::vector<OutputFile> files_;
  std::string html_, markdown_;
  std::vector<std::string> notes_;
  std::vector<CaseVerdicts> verdicts_;
  int images_ = 0;
};

}  // namespace

ReportSummary write_report(const ReportOptions& options) {
  if (options.runs.empty()) throw_error("RUNDIR: give at least one mapsim bench run folder");
  if (options.out.empty()) throw_error("--out: give the report's folder");
  fs::path out = options.out.lexically_normal();
  if (out.filename().empty()) out = out.parent_path();  // "OUT/"

  std::vector<BenchRun> runs;
  for (const fs::path& dir : options.runs) runs.push_back(load_run(dir));
  runs = average_seeds(merge_parts(std::move(runs)));
  check_report_dir(out);
  relative_to_report(runs, out);

  Builder builder(runs, out);
  builder.tables();
  builder.relations();
  builder.bandwidth_plots();
  builder.selection_plots();
  builder.sweeps();
  builder.graphs();
  ReportSummary summary;
  install_report(out, builder.finish(out, summary));
  return summary;
}

}  // namespace mapsim::report
