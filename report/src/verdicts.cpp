// The verdicts of the paper's relations (relations.cpp) on the runs: per seed, on the means, per variant.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "mapsim/report/paper.hpp"
#include "mapsim/report/relations.hpp"
#include "mapsim/report/sweep.hpp"

namespace mapsim::report {

namespace {

using M = MethodFigures;

// The last quarter of training moves a converged method's validation score by less than this (issue 22).
constexpr double kConvergedRange = 0.01;

// What the convergence line covers: the case's methods, then its sweep points (When2com at a Q or K),
// each run once.
std::vector<std::pair<std::string, const M*>> trained_rows(const CaseFigures& f) {
  std::vector<std::pair<std::string, const M*>> rows;
  std::set<const M*> seen;
  const auto add = [&](std::string label, const M* m) {
    if (seen.insert(m).second) rows.emplace_back(std::move(label), m);
  };
  for (const auto& [name, m] : f.methods) add(row_name(*m), m);
  for (const auto& [q, m] : f.query_sweep) add(fmt::format("When2com Q = {}", q), m);
  for (const auto& [k, m] : f.key_sweep) add(fmt::format("When2com K = {}", k), m);
  return rows;
}

const Relation kConverged{
    "",
    "converged: every method's (and sweep point's) validation score moved < 1 point over the last quarter",
    {},
    [](const CaseFigures& f) {
      if (f.methods.empty()) return Verdict::kNotMeasured;
      bool holds = true;
      for (const auto& [label, m] : trained_rows(f)) {
        if (std::isnan(m->val_last_quarter_range)) return Verdict::kNotMeasured;
        holds = holds && m->val_last_quarter_range < kConvergedRange;
      }
      return holds ? Verdict::kHolds : Verdict::kFails;
    }};

// A run's methods by name: the paper rows, or the reference rows in place of the paper rows they have.
std::map<std::string, const M*> rows_of(const BenchRun& run, bool reference) {
  std::map<std::string, const M*> rows;
  for (const M& m : run.methods)
    if (!m.reference()) rows[m.name] = &m;
  if (reference)
    for (const M& m : run.methods)
      if (m.reference()) rows[m.name] = &m;
  return rows;
}

// When2com at each point of `sweep`: the means (seed nullptr), or that seed's run of each point.
std::map<long long, const M*> sweep_rows(const std::vector<BenchRun>& runs, const Sweep* sweep,
                                         const std::string* seed) {
  std::map<long long, const M*> rows;
  if (!sweep) return rows;
  for (size_t i : sweep->runs) {
    const BenchRun* source = &runs[i];
    if (seed) {
      const auto it = std::find_if(runs[i].seed_runs.begin(), runs[i].seed_runs.end(),
                                   [&](const BenchRun& s) { return s.seed == *seed; });
      source = it == runs[i].seed_runs.end() ? nullptr : &*it;
    }
    if (const M* w = source ? source->method("when2com") : nullptr)
      rows[setting_value(runs[i], sweep->setting)] = w;
  }
  return rows;
}

const Sweep* sweep_of(const std::vector<Sweep>& sweeps, const std::string& case_name) {
  for (const Sweep& s : sweeps)
    if (s.case_name == case_name) return &s;
  return nullptr;
}

// The methods and sweep points that moved by a point or more in a seed's last quarter, as "When2com
// (seed 1: 1.52)".
void add_unconverged(const CaseFigures& f, const std::string& seed, std::vector<std::string>& failing) {
  for (const auto& [label, m] : trained_rows(f))
    if (m->val_last_quarter_range >= kConvergedRange)
      failing.push_back(fmt::format("{} (seed {}: {:.2f})", label, seed, 100 * m->val_last_quarter_range));
}

CaseVerdicts evaluate_case(const std::vector<BenchRun>& runs, const BenchRun& run, bool reference,
                           const Sweep* query, const Sweep* key) {
  CaseVerdicts out{run.case_name, reference ? "reference" : "paper", run.seed_runs.size(), {}};
  const CaseFigures means{rows_of(run, reference), sweep_rows(runs, query, nullptr),
                          sweep_rows(runs, key, nullptr)};
  std::vector<CaseFigures> seeds;
  for (const BenchRun& s : run.seed_runs)
    seeds.push_back(
        {rows_of(s, reference), sweep_rows(runs, query, &s.seed), sweep_rows(runs, key, &s.seed)});
  std::vector<const Relation*> relations;
  for (const Relation& r : paper_relations())
    if (r.case_name == run.case_name) relations.push_back(&r);
  relations.push_back(&kConverged);
  for (const Relation* r : relations) {
    RelationVerdict v{r, r->holds(means), 0, 0, {}};
    for (size_t k = 0; k < seeds.size(); ++k) {
      const Verdict in_seed = r->holds(seeds[k]);
      v.measured += in_seed != Verdict::kNotMeasured;
      v.holds += in_seed == Verdict::kHolds;
      if (r == &kConverged) add_unconverged(seeds[k], run.seed_runs[k].seed, v.failing);
    }
    out.relations.push_back(std::move(v));
  }
  return out;
}

std::string relation_id(size_t k) { return fmt::format("R{}", k + 1); }

std::string verdict_cell(Verdict v) {
  return v == Verdict::kHolds ? "yes" : v == Verdict::kFails ? "no" : "not measured";
}
std::string seeds_cell(const RelationVerdict& v) {
  return v.measured == 0 ? "not measured" : fmt::format("{} of {}", v.holds, v.measured);
}

std::string quote_format(double M::*field, double value) {
  if (field == &M::links) return std::isnan(value) ? "-" : fmt::format("{:.2f}", value);
  return field == &M::mbpf ? mbpf_cell(value) : percent_cell(value);
}

// "When2com noisy 56.52, TarMac noisy 51.09" from `run`'s rows (mean ± std where it has seeds).
std::string quotes_cell(const Relation& r, const BenchRun& run) {
  static const std::pair<double M::*, const char*> kLabels[] = {{&M::miou_noisy, "noisy"},
                                                                {&M::miou_normal, "normal"},
                                                                {&M::miou_avg, "avg"},
                                                                {&M::links, "links"},
                                                                {&M::mbpf, "MBpf"},
                                                                {&M::when2com_acc, "WhenToCom"},
                                                                {&M::grouping_acc, "grouping"},
                                                                {&M::grouping_chance, "chance"},
                                                                {&M::accuracy, "degraded"}};
  std::vector<std::string> parts;
  for (const Quote& q : r.quotes) {
    const M* m = run.method(q.method);
    const double mean = m ? m->*q.field : kUnknown;
    std::string text = quote_format(q.field, mean);
    if (const double spread = m ? seed_spread(*m, [f = q.field](const M& x) { return x.*f; }) : kUnknown;
        !std::isnan(spread))
      text += " ± " + quote_format(q.field, spread);
    const auto label = std::find_if(std::begin(kLabels), std::end(kLabels),
                                    [&](const auto& l) { return l.first == q.field; });
    parts.push_back(fmt::format("{} {} {}", paper_name(q.method), label->second, text));
  }
  return parts.empty() ? "(the sweep tables)" : fmt::format("{}", fmt::join(parts, ", "));
}

}  // namespace

std::vector<CaseVerdicts> evaluate_relations(const std::vector<BenchRun>& runs) {
  const std::vector<Sweep> query = find_sweeps(runs, SweptSetting::kQuerySize),
                           key = find_sweeps(runs, SweptSetting::kKeySize);
  std::vector<CaseVerdicts> out;
  for (size_t i : primary_runs(runs)) {
    const BenchRun& run = runs[i];
    const Sweep *q = sweep_of(query, run.case_name), *k = sweep_of(key, run.case_name);
    out.push_back(evaluate_case(runs, run, false, q, k));
    if (std::any_of(run.methods.begin(), run.methods.end(), [](const M& m) { return m.reference(); }))
      out.push_back(evaluate_case(runs, run, true, q, k));
  }
  return out;
}

std::vector<Table> relation_tables(const std::vector<BenchRun>& runs,
                                   const std::vector<CaseVerdicts>& verdicts) {
  std::vector<Table> tables;
  for (size_t i : primary_runs(runs)) {
    const BenchRun& run = runs[i];
    const auto find = [&](const char* variant) -> const CaseVerdicts* {
      for (const CaseVerdicts& v : verdicts)
        if (v.case_name == run.case_name && v.variant == variant) return &v;
      return nullptr;
    };
    const CaseVerdicts* paper = find("paper");
    const CaseVerdicts* reference = find("reference");
    if (!paper) continue;
    Table t{
        case_label(run.case_name) + ": the paper's relations",
        fmt::format("Each relation evaluated on the paper variant's rows over {} seed(s): in the mean of the "
                    "seeds, and in how many seeds it holds, of those that measure it{}; {}",
                    paper->seeds, reference ? "; and with the reference code's rows in their place" : "",
                    source(run)),
        {"#", "Relation", "The paper", "Ours (mean)", "Holds in the mean", "Holds in seeds"},
        {}};
    if (reference)
      t.header.insert(t.header.end(), {"Reference code: in the mean", "Reference code: in seeds"});
    const BenchRun paper_figures = paper_run(run.case_name);
    for (size_t k = 0; k < paper->relations.size(); ++k) {
      const RelationVerdict& v = paper->relations[k];
      std::string text = v.relation->text;
      if (!v.failing.empty()) text += fmt::format("; moved more: {}", fmt::join(v.failing, ", "));
      std::vector<std::string> row = {
          relation_id(k),
          text,
          v.relation->quotes.empty() ? "(figure)" : quotes_cell(*v.relation, paper_figures),
          quotes_cell(*v.relation, run),
          verdict_cell(v.mean),
          seeds_cell(v)};
      if (reference)
        row.insert(row.end(),
                   {verdict_cell(reference->relations[k].mean), seeds_cell(reference->relations[k])});
      t.rows.push_back(std::move(row));
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

std::map<std::string, RelationMarks> relation_marks(const std::vector<CaseVerdicts>& verdicts) {
  std::map<std::string, RelationMarks> marks;
  for (const CaseVerdicts& c : verdicts) {
    if (c.variant != "paper") continue;
    RelationMarks& of_case = marks[c.case_name];
    for (size_t k = 0; k < c.relations.size(); ++k) {
      const RelationVerdict& v = c.relations[k];
      std::set<std::string> quoted;
      for (const Quote& q : v.relation->quotes) quoted.insert(q.method);
      for (const std::string& method : quoted) {
        std::string& cell = of_case[method];
        cell += fmt::format("{}{} {}{}", cell.empty() ? "" : ", ", relation_id(k), verdict_cell(v.mean),
                            v.measured == 0 ? "" : fmt::format(" ({} of {})", v.holds, v.measured));
      }
    }
  }
  return marks;
}

std::vector<std::string> relation_lines(const std::vector<CaseVerdicts>& verdicts) {
  std::vector<std::string> lines;
  for (const CaseVerdicts& c : verdicts)
    for (const RelationVerdict& v : c.relations)
      lines.push_back(fmt::format(
          "{}{}: {}: holds in {}; in the mean: {}{}", case_label(c.case_name),
          c.variant == "reference" ? " (reference code)" : "", v.relation->text,
          v.measured == 0 ? "no seed (not measured)" : fmt::format("{} of {} seeds", v.holds, v.measured),
          verdict_cell(v.mean),
          v.failing.empty() ? "" : fmt::format("; moved more: {}", fmt::join(v.failing, ", "))));
  return lines;
}

}  // namespace mapsim::report
