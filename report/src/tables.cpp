#include "mapsim/report/tables.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "mapsim/report/paper.hpp"
#include "mapsim/report/svg.hpp"

namespace mapsim::report {

namespace {

std::string links_cell(double links) { return std::isnan(links) ? "-" : fmt::format("{:.2f}", links); }
std::string fraction_cell(double f) { return std::isnan(f) ? "-" : fmt::format("{:.3f}", f); }
std::string pair_cell(const std::string& a, const std::string& b) {
  return a == "-" && b == "-" ? "-" : a + " / " + b;
}
std::string count_cell(long long v) { return v > 0 ? std::to_string(v) : "-"; }
std::string seeds_cell(const BenchRun& run) {
  std::vector<std::string> seeds;
  for (const BenchRun& s : run.seed_runs)
    if (!s.seed.empty()) seeds.push_back(s.seed);
  return seeds.empty() ? "-" : fmt::format("{}", fmt::join(seeds, ", "));
}

// The (name, variant) of the methods of `runs`, in the paper's row order of `case_name` (a reference
// row after its paper row), unknown names last by name.
using RowKey = std::pair<std::string, std::string>;
std::vector<RowKey> row_order(const std::vector<const BenchRun*>& runs, const std::string& case_name) {
  std::set<RowKey> keys;
  for (const BenchRun* r : runs)
    for (const MethodFigures& m : r->methods) keys.insert({m.name, m.variant});
  std::vector<RowKey> order(keys.begin(), keys.end());
  std::stable_sort(order.begin(), order.end(), [&](const RowKey& a, const RowKey& b) {
    return std::pair(paper_rank(case_name, a.first), a.second == "reference") <
           std::pair(paper_rank(case_name, b.first), b.second == "reference");
  });
  return order;
}

// The split the runs' figures are of: "test", or their common other one, or several named.
std::string scored_split(const std::vector<const BenchRun*>& runs) {
  std::set<std::string> splits;
  for (const BenchRun* r : runs) splits.insert(r->test_split);
  return fmt::format("{}", fmt::join(splits, " / "));
}

bool reports_selection(const BenchRun& run) {
  return std::any_of(run.methods.begin(), run.methods.end(), [](const MethodFigures& m) {
    return !std::isnan(m.when2com_acc) || !std::isnan(m.grouping_acc);
  });
}

std::string html_cell(const char* tag, const std::string& text) {
  return fmt::format("<{}>{}</{}>", tag, xml_escape(text), tag);
}

Figure field(double MethodFigures::*f) {
  return [f](const MethodFigures& m) { return m.*f; };
}

// The paper's figures of row (name, variant) of the table's run k; only the paper variant's row has them.
const MethodFigures* paper_row(const Beside& beside, size_t k, const std::string& name,
                               const std::string& variant) {
  if (k >= beside.paper.size() || variant == "reference") return nullptr;
  return beside.paper[k]->method(name);
}

// Ours, then the paper's figure in brackets where it has one.
std::string with_paper(const MethodFigures& m, const MethodFigures* paper, const Figure& figure,
                       std::string (*format)(double)) {
  const std::string ours = seed_cell(m, figure, format);
  if (!paper || std::isnan(figure(*paper))) return ours;
  return ours + " (" + format(figure(*paper)) + ")";
}
std::string pair_with_paper(const MethodFigures& m, const MethodFigures* paper, const Figure& a,
                            std::string (*format_a)(double), const Figure& b,
                            std::string (*format_b)(double)) {
  const std::string ours = pair_cell(seed_cell(m, a, format_a), seed_cell(m, b, format_b));
  const std::string theirs = paper ? pair_cell(format_a(a(*paper)), format_b(b(*paper))) : "-";
  return theirs == "-" ? ours : ours + " (" + theirs + ")";
}

// The caption's words for what `beside` adds.
std::string beside_caption(const Beside& beside) {
  std::string text;
  if (!beside.paper.empty()) text += "; in brackets the paper's figure (SPEC section 11)";
  if (!beside.marks.empty())
    text +=
        "; Relations: the verdicts of the paper's relations quoting the method (numbered as in the "
        "relations table), in the mean (of k of K seeds)";
  return text;
}

std::string marks_cell(const Beside& beside, size_t k, const std::string& name, const std::string& variant) {
  if (k >= beside.marks.size() || variant == "reference") return "-";
  const auto it = beside.marks[k].find(name);
  return it == beside.marks[k].end() ? "-" : it->second;
}

// The rows of `runs` and of the paper's runs beside them.
std::vector<RowKey> rows_with_paper(std::vector<const BenchRun*> runs, const Beside& beside) {
  const std::string case_name = runs.front()->case_name;
  runs.insert(runs.end(), beside.paper.begin(), beside.paper.end());
  return row_order(runs, case_name);
}

// One run's table: a row per method, Model then `cells` (of ours and the paper's figures), then WhenToCom
// and Grouping where the run reports them, then the relations' verdicts where given.
Table one_run_table(
    const BenchRun& run, const std::string& title, const std::string& caption,
    std::vector<std::string> header, const Beside& beside,
    const std::function<std::vector<std::string>(const MethodFigures&, const MethodFigures*)>& cells) {
  Table t{title, caption + "; " + source(run), std::move(header), {}};
  const bool selection = reports_selection(run);
  if (selection) {
    t.header.insert(t.header.end(), {"WhenToCom", "Grouping"});
    t.caption += "; WhenToCom and Grouping accuracy %";
  }
  if (!beside.marks.empty()) t.header.push_back("Relations");
  t.caption += beside_caption(beside);
  for (const auto& [name, variant] : rows_with_paper({&run}, beside)) {
    MethodFigures absent;
    absent.name = name;
    absent.variant = variant;
    const MethodFigures* ours = run.method(name, variant);
    const MethodFigures& m = ours ? *ours : absent;
    const MethodFigures* paper = paper_row(beside, 0, name, variant);
    std::vector<std::string> row = {row_name(m)};
    for (std::string& c : cells(m, paper)) row.push_back(std::move(c));
    if (selection)
      row.insert(row.end(), {seed_cell(m, &MethodFigures::when2com_acc, percent_cell),
                             seed_cell(m, &MethodFigures::grouping_acc, percent_cell)});
    if (!beside.marks.empty()) row.push_back(marks_cell(beside, 0, name, variant));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace

std::string percent_cell(double fraction) {
  return std::isnan(fraction) ? "-" : fmt::format("{:.2f}", 100 * fraction);
}

std::string mbpf_cell(double mbpf) {
  if (std::isnan(mbpf)) return "-";
  return mbpf == 0 ? "0" : fmt::format("{:.3g}", mbpf);
}

std::string seed_cell(const MethodFigures& m, const Figure& figure, std::string (*format)(double)) {
  const double spread = seed_spread(m, figure);
  return std::isnan(spread) ? format(figure(m)) : format(figure(m)) + " ± " + format(spread);
}

std::string seed_cell(const MethodFigures& m, double MethodFigures::*f, std::string (*format)(double)) {
  return seed_cell(m, field(f), format);
}

std::string source(const BenchRun& run) {
  if (run.dir == "the paper") return "from the paper (SPEC section 11)";
  std::string text = "from " + run.label();
  if (run.seed_runs.size() > 1) {
    std::vector<std::string> seeds;
    for (const BenchRun& s : run.seed_runs) seeds.push_back(s.seed.empty() ? "?" : s.seed);
    text += fmt::format("; mean ± sample standard deviation over K = {} seeds ({})", seeds.size(),
                        fmt::join(seeds, ", "));
  }
  return text;
}

Table segmentation_table(const std::vector<const BenchRun*>& runs, const std::string& title,
                         const Beside& beside) {
  Table t;
  t.title = title;
  t.caption = fmt::format(
      "mIoU % on the {} split (Noisy: degraded agents, Normal: the others, Avg: their mean); bandwidth in "
      "MB per agent per frame / links per agent",
      scored_split(runs));
  t.header = {"Model"};
  std::vector<bool> selection;
  for (size_t k = 0; k < runs.size(); ++k) {
    const BenchRun* r = runs[k];
    const std::string c = case_label(r->case_name);
    for (const char* h : {" MBpf / links", " Noisy", " Normal", " Avg"}) t.header.push_back(c + h);
    selection.push_back(reports_selection(*r));
    if (selection.back()) {
      t.header.push_back(c + " WhenToCom");
      t.header.push_back(c + " Grouping");
    }
    if (k < beside.marks.size()) t.header.push_back(c + " Relations");
    t.caption += "; " + case_label(r->case_name) + " " + source(*r);
  }
  if (std::find(selection.begin(), selection.end(), true) != selection.end())
    t.caption += "; WhenToCom and Grouping accuracy %";
  t.caption += beside_caption(beside);
  for (const auto& [name, variant] : rows_with_paper(runs, beside)) {
    MethodFigures absent;
    absent.name = name;
    absent.variant = variant;
    const MethodFigures* named = nullptr;  // the row is named by the first run that has the method
    for (const BenchRun* r : runs)
      if (const MethodFigures* m = r->method(name, variant); m && !named) named = m;
    for (size_t k = 0; k < beside.paper.size() && !named; ++k) named = paper_row(beside, k, name, variant);
    std::vector<std::string>& row =
        t.rows.emplace_back(std::vector<std::string>{row_name(named ? *named : absent)});
    for (size_t k = 0; k < runs.size(); ++k) {
      const MethodFigures* m = runs[k]->method(name, variant);
      if (!m) m = &absent;
      const MethodFigures* paper = paper_row(beside, k, name, variant);
      row.push_back(pair_with_paper(*m, paper, field(&MethodFigures::mbpf), mbpf_cell,
                                    field(&MethodFigures::links), links_cell));
      for (auto f : {&MethodFigures::miou_noisy, &MethodFigures::miou_normal, &MethodFigures::miou_avg})
        row.push_back(with_paper(*m, paper, field(f), percent_cell));
      if (selection[k])
        for (auto f : {&MethodFigures::when2com_acc, &MethodFigures::grouping_acc})
          row.push_back(seed_cell(*m, f, percent_cell));
      if (k < beside.marks.size()) row.push_back(marks_cell(beside, k, name, variant));
    }
  }
  return t;
}

Table shapes_table(const BenchRun& run, const std::string& title, const Beside& beside) {
  const Figure fraction = [n = run.num_agents](const MethodFigures& x) {
    return std::isnan(x.link_fraction) && n > 1 ? x.links / (n - 1) : x.link_fraction;
  };
  return one_run_table(
      run, title,
      fmt::format("Accuracy % on the {} split's degraded agents and on its normal ones; bandwidth as links "
                  "per agent over full connectivity (N - 1) / MB per agent per frame",
                  run.test_split),
      {"Model", "Bandwidth (links / MBpf)", "Degraded", "Normal"}, beside,
      [&](const MethodFigures& m, const MethodFigures* paper) {
        return std::vector<std::string>{
            pair_with_paper(m, paper, fraction, fraction_cell, field(&MethodFigures::mbpf), mbpf_cell),
            with_paper(m, paper, field(&MethodFigures::accuracy), percent_cell),
            with_paper(m, paper, field(&MethodFigures::accuracy_normal), percent_cell)};
      });
}

Table srms_table(const BenchRun& run, const std::string& title, const Beside& beside) {
  return one_run_table(
      run, title,
      fmt::format("mIoU % of the target agent on the {} split (Noisy: degraded, Normal: the others, Avg: "
                  "their mean); MB per agent per frame",
                  run.test_split),
      {"Model", "MBpf", "Noisy", "Normal", "Avg"}, beside,
      [](const MethodFigures& m, const MethodFigures* paper) {
        std::vector<std::string> cells = {with_paper(m, paper, field(&MethodFigures::mbpf), mbpf_cell)};
        for (auto f : {&MethodFigures::miou_noisy, &MethodFigures::miou_normal, &MethodFigures::miou_avg})
          cells.push_back(with_paper(m, paper, field(f), percent_cell));
        return cells;
      });
}

Table class_iou_table(const BenchRun& run, const std::string& title) {
  Table t;
  t.title = title;
  t.caption =
      fmt::format("IoU % per class on the {} split, noisy / normal agents (- where a class is absent); ",
                  run.test_split) +
      source(run);
  size_t classes = run.classes.size();
  for (const MethodFigures& m : run.methods)
    classes = std::max({classes, m.class_iou_noisy.size(), m.class_iou_normal.size()});
  t.header = {"Model"};
  for (size_t c = 0; c < classes; ++c)
    t.header.push_back(c < run.classes.size() ? run.classes[c] : fmt::format("class {}", c));
  const auto at = [](const std::vector<double>& v, size_t c) { return c < v.size() ? v[c] : kUnknown; };
  for (const MethodFigures* m : methods_in_paper_order(run)) {
    if (m->class_iou_noisy.empty() && m->class_iou_normal.empty()) continue;
    std::vector<std::string>& row = t.rows.emplace_back(std::vector<std::string>{row_name(*m)});
    for (size_t c = 0; c < classes; ++c)
      row.push_back(pair_cell(
          seed_cell(
              *m, [&](const MethodFigures& x) { return at(x.class_iou_noisy, c); }, percent_cell),
          seed_cell(
              *m, [&](const MethodFigures& x) { return at(x.class_iou_normal, c); }, percent_cell)));
  }
  return t;
}

Table degradation_table(const BenchRun& run, const std::string& title) {
  std::set<std::string> kinds;
  for (const MethodFigures& m : run.methods)
    for (const auto& [kind, v] : m.noisy_by_degradation) kinds.insert(kind);
  Table t;
  t.title = title;
  t.caption = fmt::format("{} % of the degraded agents, by how their view was degraded, and of them all; {}",
                          run.segmentation() ? "mIoU" : "Accuracy", source(run));
  t.header = {"Model"};
  t.header.insert(t.header.end(), kinds.begin(), kinds.end());
  t.header.push_back("All degraded");
  for (const MethodFigures* m : methods_in_paper_order(run)) {
    if (m->noisy_by_degradation.empty()) continue;
    std::vector<std::string>& row = t.rows.emplace_back(std::vector<std::string>{row_name(*m)});
    for (const std::string& kind : kinds)
      row.push_back(seed_cell(
          *m,
          [&](const MethodFigures& x) {
            const auto v = x.noisy_by_degradation.find(kind);
            return v == x.noisy_by_degradation.end() ? kUnknown : v->second;
          },
          percent_cell));
    row.push_back(seed_cell(*m, run.segmentation() ? &MethodFigures::miou_noisy : &MethodFigures::accuracy,
                            percent_cell));
  }
  return t;
}

Table selection_diagnostics_table(const BenchRun& run, const std::string& title) {
  const bool segmentation = run.segmentation();
  Table t;
  t.title = title;
  t.caption = fmt::format(
      "Links per degraded and per normal agent, then {} % noisy / normal of the same checkpoint tested with "
      "its own links, with every link M weights (soft) and with the ground truth's (oracle: a degraded agent "
      "its supporters, every other agent itself); {}",
      segmentation ? "mIoU" : "accuracy", source(run));
  t.header = {"Model", "Links noisy / normal", "Own links", "Soft", "Oracle", "Oracle links"};
  const auto pair = [](const MethodFigures& m, double MethodFigures::*a, double MethodFigures::*b,
                       std::string (*format)(double)) {
    return pair_cell(seed_cell(m, a, format), seed_cell(m, b, format));
  };
  for (const MethodFigures* m : methods_in_paper_order(run)) {
    if (std::isnan(m->soft_links)) continue;
    t.rows.push_back(
        {row_name(*m), pair(*m, &MethodFigures::links_noisy, &MethodFigures::links_normal, links_cell),
         segmentation ? pair(*m, &MethodFigures::miou_noisy, &MethodFigures::miou_normal, percent_cell)
                      : pair(*m, &MethodFigures::accuracy, &MethodFigures::accuracy_normal, percent_cell),
         pair(*m, &MethodFigures::soft_noisy, &MethodFigures::soft_normal, percent_cell),
         pair(*m, &MethodFigures::oracle_noisy, &MethodFigures::oracle_normal, percent_cell),
         seed_cell(*m, &MethodFigures::oracle_links, links_cell)});
  }
  return t;
}

Table runs_table(const std::vector<BenchRun>& runs) {
  Table t;
  t.title = "Runs";
  t.caption = "The run folders given, as their results.json and config.yaml describe them (- = not recorded)";
  t.header = {"#",      "Run folder", "Case", "Input",   "Iterations", "Width",
              "Stride", "Q",          "K",    "Methods", "Seeds",      "Dataset"};
  for (size_t i = 0; i < runs.size(); ++i) {
    const BenchRun& r = runs[i];
    t.rows.push_back({std::to_string(i + 1), r.label(), case_label(r.case_name),
                      r.input_width > 0 ? fmt::format("{}x{}", r.input_width, r.input_height) : "-",
                      count_cell(r.iterations), std::isnan(r.width) ? "-" : fmt::format("{}", r.width),
                      count_cell(r.output_stride), count_cell(r.query_size), count_cell(r.key_size),
                      std::to_string(r.methods.size()), seeds_cell(r),
                      r.dataset.empty() ? "-" : r.dataset.string()});
  }
  return t;
}

Table sweep_table(const std::vector<BenchRun>& runs, const Sweep& sweep) {
  const bool segmentation = runs[sweep.runs.front()].segmentation();
  Table t;
  t.title =
      fmt::format("{}: When2com against the {}", case_label(sweep.case_name), setting_name(sweep.setting));
  // Row spread (0 = every agent weights the supporters alike) says whether a larger query is used at all.
  t.caption = fmt::format(
      "When2com's {} %, WhenToCom and grouping accuracy %, row spread and bandwidth in each run of the sweep "
      "(row spread: mean total-variation distance between two agents' rows of M, 0 to 1)",
      segmentation ? "mIoU" : "accuracy");
  size_t seeds = 1;
  for (size_t i : sweep.runs) seeds = std::max(seeds, runs[i].seed_runs.size());
  if (seeds > 1)
    t.caption +=
        fmt::format("; each point the mean ± sample standard deviation over its seeds (K = {})", seeds);
  t.header = {sweep.setting == SweptSetting::kQuerySize ? "Q" : "K", "Run folder"};
  if (segmentation)
    t.header.insert(t.header.end(), {"Noisy", "Normal", "Avg"});
  else
    t.header.insert(t.header.end(), {"Degraded", "Normal"});
  t.header.insert(t.header.end(), {"WhenToCom", "Grouping", "Row spread", "MBpf / links"});
  for (size_t i : sweep.runs) {
    const BenchRun& r = runs[i];
    const MethodFigures absent;
    const MethodFigures* m = r.method("when2com");
    if (!m) m = &absent;
    std::vector<std::string> row = {std::to_string(setting_value(r, sweep.setting)), r.label()};
    const std::vector<double MethodFigures::*> figures =
        segmentation
            ? std::vector{&MethodFigures::miou_noisy, &MethodFigures::miou_normal, &MethodFigures::miou_avg}
            : std::vector{&MethodFigures::accuracy, &MethodFigures::accuracy_normal};
    for (auto f : figures) row.push_back(seed_cell(*m, f, percent_cell));
    row.insert(row.end(), {seed_cell(*m, &MethodFigures::when2com_acc, percent_cell),
                           seed_cell(*m, &MethodFigures::grouping_acc, percent_cell),
                           seed_cell(*m, &MethodFigures::row_spread, fraction_cell),
                           pair_cell(seed_cell(*m, &MethodFigures::mbpf, mbpf_cell),
                                     seed_cell(*m, &MethodFigures::links, links_cell))});
    t.rows.push_back(row);
  }
  return t;
}

namespace {

// The table of `runs`, all of cases tabulated as `kind`: side by side, or one run's alone.
Table case_table(CaseTable kind, const std::vector<const BenchRun*>& runs, const std::string& title,
                 const Beside& beside = {}) {
  if (kind == CaseTable::kSegmentation) return segmentation_table(runs, title, beside);
  return kind == CaseTable::kClassification ? shapes_table(*runs.front(), title, beside)
                                            : srms_table(*runs.front(), title, beside);
}

// "MRMS", "MRMS and MRMPS".
std::string titles(const std::vector<const BenchRun*>& runs) {
  std::string text;
  for (size_t i = 0; i < runs.size(); ++i)
    text += (i == 0 ? "" : i + 1 == runs.size() ? " and " : ", ") + case_label(runs[i]->case_name);
  return text;
}

}  // namespace

std::vector<Table> result_tables(const std::vector<BenchRun>& runs,
                                 const std::map<std::string, RelationMarks>& marks) {
  const std::vector<size_t> primary = primary_runs(runs);
  // The first run of each case with the paper's figures beside ours: the segmentation cases side by side
  // in one table (the paper's tables 1 and 2), each other case alone.
  std::vector<Table> tables;
  for (CaseTable kind : {CaseTable::kSegmentation, CaseTable::kClassification, CaseTable::kTarget}) {
    std::vector<size_t> of_kind;
    for (size_t i : primary)
      if (case_info(runs[i].case_name).table == kind) of_kind.push_back(i);
    std::vector<std::vector<size_t>> groups;
    if (kind == CaseTable::kSegmentation && !of_kind.empty())
      groups.push_back(of_kind);
    else
      for (size_t i : of_kind) groups.push_back({i});
    for (const std::vector<size_t>& group : groups) {
      std::vector<const BenchRun*> ours;
      std::vector<BenchRun> paper;
      Beside beside;
      for (size_t i : group) {
        ours.push_back(&runs[i]);
        paper.push_back(paper_run(runs[i].case_name));
        if (!marks.empty()) {
          const auto it = marks.find(runs[i].case_name);
          beside.marks.push_back(it == marks.end() ? RelationMarks{} : it->second);
        }
      }
      for (const BenchRun& p : paper) beside.paper.push_back(&p);
      tables.push_back(case_table(kind, ours, titles(ours), beside));
    }
  }
  for (size_t i : primary)
    if (Table t = class_iou_table(runs[i], case_label(runs[i].case_name) + ": IoU per class");
        !t.rows.empty())
      tables.push_back(std::move(t));
  for (size_t i : primary)
    if (Table t = degradation_table(runs[i], case_label(runs[i].case_name) + ": by degradation");
        !t.rows.empty())
      tables.push_back(std::move(t));
  for (size_t i : primary)
    if (Table t =
            selection_diagnostics_table(runs[i], case_label(runs[i].case_name) + ": the selection's links");
        !t.rows.empty())
      tables.push_back(std::move(t));
  // Every further run of a case, in its own table.
  for (size_t i = 0; i < runs.size(); ++i) {
    if (std::find(primary.begin(), primary.end(), i) != primary.end()) continue;
    const BenchRun& r = runs[i];
    const std::string title = fmt::format("{}: run {} ({})", case_label(r.case_name), i + 1, r.label());
    tables.push_back(case_table(case_info(r.case_name).table, {&r}, title));
  }
  return tables;
}

std::string to_markdown(const Table& table) {
  const auto cell = [](std::string s) {
    for (size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.replace(p, 1, "\\|");
    return s;
  };
  std::string md = "### " + table.title + "\n\n";
  if (!table.caption.empty()) md += table.caption + "\n\n";
  md += "|";
  for (const std::string& h : table.header) md += fmt::format(" {} |", cell(h));
  md += "\n|";
  for (size_t k = 0; k < table.header.size(); ++k) md += "---|";
  md += "\n";
  for (const auto& row : table.rows) {
    md += "|";
    for (const std::string& c : row) md += fmt::format(" {} |", cell(c));
    md += "\n";
  }
  return md + "\n";
}

std::string to_html(const Table& table) {
  std::string html = "<h3>" + xml_escape(table.title) + "</h3>\n";
  if (!table.caption.empty()) html += "<p class=\"caption\">" + xml_escape(table.caption) + "</p>\n";
  html += "<table>\n<thead><tr>";
  for (const std::string& h : table.header) html += html_cell("th", h);
  html += "</tr></thead>\n<tbody>\n";
  for (const auto& row : table.rows) {
    html += "<tr>";
    for (const std::string& c : row) html += html_cell("td", c);
    html += "</tr>\n";
  }
  return html + "</tbody>\n</table>\n";
}

}  // namespace mapsim::report
