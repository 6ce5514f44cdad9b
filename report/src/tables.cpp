#include "mapsim/report/tables.hpp"

#include <fmt/format.h>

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

// The methods of `runs`, in the paper's row order of `case_name`, unknown names last by name.
std::vector<std::string> row_order(const std::vector<const BenchRun*>& runs, const std::string& case_name) {
  std::set<std::string> names;
  for (const BenchRun* r : runs)
    for (const MethodFigures& m : r->methods) names.insert(m.name);
  std::vector<std::string> order(names.begin(), names.end());
  std::stable_sort(order.begin(), order.end(), [&](const std::string& a, const std::string& b) {
    return paper_rank(case_name, a) < paper_rank(case_name, b);
  });
  return order;
}

bool reports_selection(const BenchRun& run) {
  return std::any_of(run.methods.begin(), run.methods.end(), [](const MethodFigures& m) {
    return !std::isnan(m.when2com_acc) || !std::isnan(m.grouping_acc);
  });
}

std::string source(const BenchRun& run) {
  return run.dir == "the paper" ? "the paper (SPEC section 11)" : run.label();
}

std::string html_cell(const char* tag, const std::string& text) {
  return fmt::format("<{}>{}</{}>", tag, xml_escape(text), tag);
}

// One run's table: a row per method, Model then `cells`, then WhenToCom and Grouping where the run
// reports them.
Table one_run_table(const BenchRun& run, const std::string& title, const std::string& caption,
                    std::vector<std::string> header,
                    const std::function<std::vector<std::string>(const MethodFigures&)>& cells) {
  Table t{title, caption + "; from " + source(run), std::move(header), {}};
  const bool selection = reports_selection(run);
  if (selection) {
    t.header.insert(t.header.end(), {"WhenToCom", "Grouping"});
    t.caption += "; WhenToCom and Grouping accuracy %";
  }
  for (const std::string& name : row_order({&run}, run.case_name)) {
    const MethodFigures& m = *run.method(name);
    std::vector<std::string> row = {paper_name(name)};
    for (std::string& c : cells(m)) row.push_back(std::move(c));
    if (selection) row.insert(row.end(), {percent_cell(m.when2com_acc), percent_cell(m.grouping_acc)});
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

Table segmentation_table(const BenchRun* mrms, const BenchRun* mrmps, const std::string& title) {
  std::vector<const BenchRun*> runs;
  for (const BenchRun* r : {mrms, mrmps})
    if (r) runs.push_back(r);
  Table t;
  t.title = title;
  t.caption =
      "mIoU % on the test split (Noisy: degraded agents, Normal: the others, Avg: their mean); bandwidth in "
      "MB per agent per frame / links per agent";
  t.header = {"Model"};
  std::vector<bool> selection;
  for (const BenchRun* r : runs) {
    const std::string c = case_label(r->case_name);
    for (const char* h : {" MBpf / links", " Noisy", " Normal", " Avg"}) t.header.push_back(c + h);
    selection.push_back(reports_selection(*r));
    if (selection.back()) {
      t.header.push_back(c + " WhenToCom");
      t.header.push_back(c + " Grouping");
    }
    t.caption += (r == runs.front() ? "; from " : ", ") + source(*r);
  }
  if (std::find(selection.begin(), selection.end(), true) != selection.end())
    t.caption += "; WhenToCom and Grouping accuracy %";
  for (const std::string& name : row_order(runs, "mrms")) {
    std::vector<std::string>& row = t.rows.emplace_back(std::vector<std::string>{paper_name(name)});
    for (size_t k = 0; k < runs.size(); ++k) {
      const MethodFigures absent;
      const MethodFigures* m = runs[k]->method(name);
      if (!m) m = &absent;
      row.push_back(pair_cell(mbpf_cell(m->mbpf), links_cell(m->links)));
      for (double v : {m->miou_noisy, m->miou_normal, m->miou_avg}) row.push_back(percent_cell(v));
      if (selection[k])
        for (double v : {m->when2com_acc, m->grouping_acc}) row.push_back(percent_cell(v));
    }
  }
  return t;
}

Table shapes_table(const BenchRun& run, const std::string& title) {
  return one_run_table(
      run, title,
      "Accuracy % on the degraded agents and on the normal ones; bandwidth as links per agent over "
      "full connectivity (N - 1) / MB per agent per frame",
      {"Model", "Bandwidth (links / MBpf)", "Degraded", "Normal"}, [&](const MethodFigures& m) {
        double fraction = m.link_fraction;
        if (std::isnan(fraction) && run.num_agents > 1) fraction = m.links / (run.num_agents - 1);
        return std::vector<std::string>{pair_cell(fraction_cell(fraction), mbpf_cell(m.mbpf)),
                                        percent_cell(m.accuracy), percent_cell(m.accuracy_normal)};
      });
}

Table srms_table(const BenchRun& run, const std::string& title) {
  return one_run_table(
      run, title,
      "mIoU % of the target agent on the test split (Noisy: degraded, Normal: the others, Avg: their "
      "mean); MB per agent per frame",
      {"Model", "MBpf", "Noisy", "Normal", "Avg"}, [](const MethodFigures& m) {
        return std::vector<std::string>{mbpf_cell(m.mbpf), percent_cell(m.miou_noisy),
                                        percent_cell(m.miou_normal), percent_cell(m.miou_avg)};
      });
}

Table class_iou_table(const BenchRun& run, const std::string& title) {
  Table t;
  t.title = title;
  t.caption = "IoU % per class on the test split, noisy / normal agents (- where a class is absent); from " +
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
    std::vector<std::string>& row = t.rows.emplace_back(std::vector<std::string>{paper_name(m->name)});
    for (size_t c = 0; c < classes; ++c)
      row.push_back(
          pair_cell(percent_cell(at(m->class_iou_noisy, c)), percent_cell(at(m->class_iou_normal, c))));
  }
  return t;
}

Table degradation_table(const BenchRun& run, const std::string& title) {
  std::set<std::string> kinds;
  for (const MethodFigures& m : run.methods)
    for (const auto& [kind, v] : m.noisy_by_degradation) kinds.insert(kind);
  Table t;
  t.title = title;
  t.caption =
      fmt::format("{} % of the degraded agents, by how their view was degraded, and of them all; from {}",
                  run.segmentation() ? "mIoU" : "Accuracy", source(run));
  t.header = {"Model"};
  t.header.insert(t.header.end(), kinds.begin(), kinds.end());
  t.header.push_back("All degraded");
  for (const MethodFigures* m : methods_in_paper_order(run)) {
    if (m->noisy_by_degradation.empty()) continue;
    std::vector<std::string>& row = t.rows.emplace_back(std::vector<std::string>{paper_name(m->name)});
    for (const std::string& kind : kinds) {
      const auto v = m->noisy_by_degradation.find(kind);
      row.push_back(percent_cell(v == m->noisy_by_degradation.end() ? kUnknown : v->second));
    }
    row.push_back(percent_cell(run.segmentation() ? m->miou_noisy : m->accuracy));
  }
  return t;
}

Table runs_table(const std::vector<BenchRun>& runs) {
  Table t;
  t.title = "Runs";
  t.caption = "The run folders given, as their results.json and config.yaml describe them (- = not recorded)";
  t.header = {"#",      "Run folder", "Case", "Input",   "Iterations", "Width",
              "Stride", "Q",          "K",    "Methods", "Dataset"};
  for (size_t i = 0; i < runs.size(); ++i) {
    const BenchRun& r = runs[i];
    t.rows.push_back({std::to_string(i + 1), r.label(), case_label(r.case_name),
                      r.input_width > 0 ? fmt::format("{}x{}", r.input_width, r.input_height) : "-",
                      count_cell(r.iterations), std::isnan(r.width) ? "-" : fmt::format("{}", r.width),
                      count_cell(r.output_stride), count_cell(r.query_size), count_cell(r.key_size),
                      std::to_string(r.methods.size()), r.dataset.empty() ? "-" : r.dataset.string()});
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
    if (segmentation)
      row.insert(row.end(),
                 {percent_cell(m->miou_noisy), percent_cell(m->miou_normal), percent_cell(m->miou_avg)});
    else
      row.insert(row.end(), {percent_cell(m->accuracy), percent_cell(m->accuracy_normal)});
    row.insert(row.end(), {percent_cell(m->when2com_acc), percent_cell(m->grouping_acc),
                           fraction_cell(m->row_spread), pair_cell(mbpf_cell(m->mbpf), links_cell(m->links))});
    t.rows.push_back(row);
  }
  return t;
}

std::vector<Table> result_tables(const std::vector<BenchRun>& runs) {
  const std::vector<size_t> primary = primary_runs(runs);
  const auto first_of = [&](const std::string& c) -> const BenchRun* {
    for (size_t i : primary)
      if (runs[i].case_name == c) return &runs[i];
    return nullptr;
  };
  std::vector<Table> tables;
  const BenchRun* mrms = first_of("mrms");
  const BenchRun* mrmps = first_of("mrmps");
  if (mrms || mrmps) {
    const std::string cases = mrms && mrmps ? "MRMS and MRMPS" : mrms ? "MRMS" : "MRMPS";
    tables.push_back(segmentation_table(mrms, mrmps, cases));
    const BenchRun paper_mrms = paper_run("mrms"), paper_mrmps = paper_run("mrmps");
    tables.push_back(segmentation_table(mrms ? &paper_mrms : nullptr, mrmps ? &paper_mrmps : nullptr,
                                        cases + ": the paper"));
  }
  if (const BenchRun* shapes = first_of("shapes")) {
    tables.push_back(shapes_table(*shapes, "3D shapes"));
    tables.push_back(shapes_table(paper_run("shapes"), "3D shapes: the paper"));
  }
  if (const BenchRun* srms = first_of("srms")) {
    tables.push_back(srms_table(*srms, "SRMS"));
    tables.push_back(srms_table(paper_run("srms"), "SRMS: the paper"));
  }
  for (size_t i : primary)
    if (Table t = class_iou_table(runs[i], case_label(runs[i].case_name) + ": IoU per class");
        !t.rows.empty())
      tables.push_back(std::move(t));
  for (size_t i : primary)
    if (Table t = degradation_table(runs[i], case_label(runs[i].case_name) + ": by degradation");
        !t.rows.empty())
      tables.push_back(std::move(t));
  // Every further run of a case, in its own table.
  for (size_t i = 0; i < runs.size(); ++i) {
    if (std::find(primary.begin(), primary.end(), i) != primary.end()) continue;
    const BenchRun& r = runs[i];
    const std::string title = fmt::format("{}: run {} ({})", case_label(r.case_name), i + 1, r.label());
    if (r.case_name == "shapes")
      tables.push_back(shapes_table(r, title));
    else if (r.case_name == "srms")
      tables.push_back(srms_table(r, title));
    else
      tables.push_back(segmentation_table(r.case_name == "mrms" ? &r : nullptr,
                                          r.case_name == "mrmps" ? &r : nullptr, title));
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
