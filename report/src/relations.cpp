#include "mapsim/report/relations.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "mapsim/report/paper.hpp"
#include "mapsim/report/sweep.hpp"

namespace mapsim::report {

namespace {

using M = MethodFigures;
using F = CaseFigures;
constexpr Verdict kHolds = Verdict::kHolds, kFails = Verdict::kFails, kNotMeasured = Verdict::kNotMeasured;

// A figure of a method, NaN where the method or the figure is absent.
double at(const F& f, const char* method, double M::*field) {
  const MethodFigures* m = f.method(method);
  return m ? m->*field : kUnknown;
}

Verdict verdict(bool holds) { return holds ? kHolds : kFails; }

// a < b - margin; not measured where either is unknown.
Verdict below(double a, double b, double margin = 0) {
  return std::isnan(a) || std::isnan(b) ? kNotMeasured : verdict(a < b - margin);
}
Verdict not_below(double a, double b, double margin = 0) {
  return std::isnan(a) || std::isnan(b) ? kNotMeasured : verdict(a >= b - margin);
}

// Every part must hold; a part not measured makes the whole not measured.
Verdict all(std::initializer_list<Verdict> parts) {
  if (std::find(parts.begin(), parts.end(), kNotMeasured) != parts.end()) return kNotMeasured;
  return verdict(std::find(parts.begin(), parts.end(), kFails) == parts.end());
}

// `field` of `method` against every other present method `pick` accepts: `compare(method's, other's)`
// must hold for each; not measured without the method or any other.
Verdict against_others(const F& f, const char* method, double M::*field, bool (*pick)(const std::string&),
                       Verdict (*compare)(double, double)) {
  const double own = at(f, method, field);
  int compared = 0;
  bool holds = true;
  for (const auto& [name, m] : f.methods) {
    if (name == method || !pick(name)) continue;
    const Verdict v = compare(own, m->*field);
    if (v == kNotMeasured) return kNotMeasured;
    holds = holds && v == kHolds;
    ++compared;
  }
  return compared == 0 ? kNotMeasured : verdict(holds);
}

bool communicates(const std::string& name) { return name != "allnorm" && name != "nocom"; }
bool any_method(const std::string&) { return true; }
bool fully_connected(const std::string& name) {
  return name == "catall" || name == "auxattend" || name == "commnet" || name == "vain" || name == "tarmac";
}
Verdict above(double a, double b) { return below(b, a); }

// When2com's `field` over a sweep's points up to `last`: higher at `last` than at the first point, and
// no step down by more than a point. Not measured without two points ending at `last`.
Verdict rising(const std::map<long long, const M*>& sweep, long long last, double M::*field) {
  std::vector<double> values;
  for (const auto& [value, m] : sweep)
    if (value <= last) values.push_back(m->*field);
  if (values.size() < 2 || !sweep.count(last)) return kNotMeasured;
  for (size_t i = 1; i < values.size(); ++i)
    if (const Verdict v = not_below(values[i], values[i - 1], 0.01); v != kHolds) return v;
  return above(values.back(), values.front());
}

// Shorthands for the figures the relations quote.
constexpr auto kNoisy = &M::miou_noisy, kNormal = &M::miou_normal, kAvg = &M::miou_avg, kLinks = &M::links,
               kMbpf = &M::mbpf, kWhen = &M::when2com_acc, kGrouping = &M::grouping_acc,
               kChance = &M::grouping_chance, kAccuracy = &M::accuracy;

// When2com within `points` of TarMac on `fields` at no more than `share` of its bandwidth.
Verdict near_tarmac(const F& f, std::initializer_list<double M::*> fields, double points, double share) {
  Verdict v = all({not_below(share * at(f, "tarmac", kMbpf), at(f, "when2com", kMbpf))});
  for (double M::*field : fields)
    v = all({v, not_below(at(f, "when2com", field), at(f, "tarmac", field), points)});
  return v;
}

// MRMS (the paper's table 1), docs/results/notes/2026-12-18-resnet18-cpu-grids.md's relation rows and
// issue 22's targets.
std::vector<Relation> mrms_relations() {
  return {
      {"mrms",
       "AllNorm is the ceiling: its avg above every other method's",
       {{"allnorm", kAvg}},
       [](const F& f) { return against_others(f, "allnorm", kAvg, any_method, above); }},
      {"mrms",
       "degradation hurts: OccDeg noisy more than 10 points below its normal",
       {{"nocom", kNoisy}, {"nocom", kNormal}},
       [](const F& f) { return below(at(f, "nocom", kNoisy), at(f, "nocom", kNormal), 0.10); }},
      {"mrms",
       "fusing everything hurts normal frames: CatAll and CommNet below OccDeg",
       {{"catall", kNormal}, {"commnet", kNormal}, {"nocom", kNormal}},
       [](const F& f) {
         return all({below(at(f, "catall", kNormal), at(f, "nocom", kNormal)),
                     below(at(f, "commnet", kNormal), at(f, "nocom", kNormal))});
       }},
      {"mrms",
       "CatAll, CommNet and RandCom below OccDeg on noisy frames",
       {{"catall", kNoisy}, {"commnet", kNoisy}, {"randcom", kNoisy}, {"nocom", kNoisy}},
       [](const F& f) {
         return all({below(at(f, "catall", kNoisy), at(f, "nocom", kNoisy)),
                     below(at(f, "commnet", kNoisy), at(f, "nocom", kNoisy)),
                     below(at(f, "randcom", kNoisy), at(f, "nocom", kNoisy))});
       }},
      {"mrms",
       "When2com above every other communicating method on noisy frames",
       {{"when2com", kNoisy}, {"tarmac", kNoisy}},
       [](const F& f) { return against_others(f, "when2com", kNoisy, communicates, above); }},
      {"mrms",
       "When2com within 5 points of AllNorm on noisy frames",
       {{"when2com", kNoisy}, {"allnorm", kNoisy}},
       [](const F& f) { return not_below(at(f, "when2com", kNoisy), at(f, "allnorm", kNoisy), 0.05); }},
      {"mrms",
       "When2com not below OccDeg on normal frames",
       {{"when2com", kNormal}, {"nocom", kNormal}},
       [](const F& f) { return not_below(at(f, "when2com", kNormal), at(f, "nocom", kNormal)); }},
      {"mrms",
       "When2com uses fewer than 1 link per agent",
       {{"when2com", kLinks}},
       [](const F& f) { return below(at(f, "when2com", kLinks), 1); }},
      {"mrms",
       "Who2com (one link) below When2com on noisy frames",
       {{"who2com", kNoisy}, {"when2com", kNoisy}},
       [](const F& f) { return below(at(f, "who2com", kNoisy), at(f, "when2com", kNoisy)); }},
      {"mrms",
       "w/o H-Com below When2com in WhenToCom and grouping",
       {{"when2com", kWhen},
        {"when2com_no_hcom", kWhen},
        {"when2com", kGrouping},
        {"when2com_no_hcom", kGrouping}},
       [](const F& f) {
         return all({below(at(f, "when2com_no_hcom", kWhen), at(f, "when2com", kWhen)),
                     below(at(f, "when2com_no_hcom", kGrouping), at(f, "when2com", kGrouping))});
       }},
  };
}

// MRMPS (table 2).
std::vector<Relation> mrmps_relations() {
  return {
      {"mrmps",
       "When2com within 1 point of TarMac (noisy and normal) at a third of its bandwidth or less",
       {{"when2com", kNoisy},
        {"tarmac", kNoisy},
        {"when2com", kNormal},
        {"tarmac", kNormal},
        {"when2com", kMbpf},
        {"tarmac", kMbpf}},
       [](const F& f) {
         return near_tarmac(f, {kNoisy, kNormal}, 0.01, 1.0 / 3);
       }},
      {"mrmps",
       "learned fusion helps noisy frames: When2com and TarMac above OccDeg",
       {{"when2com", kNoisy}, {"tarmac", kNoisy}, {"nocom", kNoisy}},
       [](const F& f) {
         return all({above(at(f, "when2com", kNoisy), at(f, "nocom", kNoisy)),
                     above(at(f, "tarmac", kNoisy), at(f, "nocom", kNoisy))});
       }},
      {"mrmps",
       "fusion does not hurt normal frames: When2com and TarMac not below OccDeg",
       {{"when2com", kNormal}, {"tarmac", kNormal}, {"nocom", kNormal}},
       [](const F& f) {
         return all({not_below(at(f, "when2com", kNormal), at(f, "nocom", kNormal)),
                     not_below(at(f, "tarmac", kNormal), at(f, "nocom", kNormal))});
       }},
      {"mrmps",
       "When2com uses about one link per agent (0.5 to 1.5)",
       {{"when2com", kLinks}},
       [](const F& f) {
         const double links = at(f, "when2com", kLinks);
         return all({not_below(links, 0.5), not_below(1.5, links)});
       }},
      {"mrmps",
       "H-Com helps: When2com above w/o H-Com in WhenToCom and grouping",
       {{"when2com", kWhen},
        {"when2com_no_hcom", kWhen},
        {"when2com", kGrouping},
        {"when2com_no_hcom", kGrouping}},
       [](const F& f) {
         return all({above(at(f, "when2com", kWhen), at(f, "when2com_no_hcom", kWhen)),
                     above(at(f, "when2com", kGrouping), at(f, "when2com_no_hcom", kGrouping))});
       }},
  };
}

// SRMS (the paper's figure).
std::vector<Relation> srms_relations() {
  return {
      {"srms",
       "most fully connected methods (CatAll, AuxAttend, CommNet, VAIN, TarMac) above OccDeg on noisy frames",
       {{"nocom", kNoisy}, {"tarmac", kNoisy}},
       [](const F& f) {
         int above_nocom = 0, present = 0;
         for (const auto& [name, m] : f.methods) {
           if (!fully_connected(name)) continue;
           const Verdict v = above(m->miou_noisy, at(f, "nocom", kNoisy));
           if (v == kNotMeasured) return kNotMeasured;
           present += 1;
           above_nocom += v == kHolds;
         }
         return present == 0 ? kNotMeasured : verdict(2 * above_nocom > present);
       }},
      {"srms",
       "When2com above Who2com on noisy frames at less bandwidth",
       {{"when2com", kNoisy}, {"who2com", kNoisy}, {"when2com", kMbpf}, {"who2com", kMbpf}},
       [](const F& f) {
         return all({above(at(f, "when2com", kNoisy), at(f, "who2com", kNoisy)),
                     below(at(f, "when2com", kMbpf), at(f, "who2com", kMbpf))});
       }},
      {"srms",
       "When2com above Who2com on normal frames",
       {{"when2com", kNormal}, {"who2com", kNormal}},
       [](const F& f) { return above(at(f, "when2com", kNormal), at(f, "who2com", kNormal)); }},
      {"srms",
       "When2com near the fully connected methods: at most 2 points below the best on noisy frames",
       {{"when2com", kNoisy}, {"tarmac", kNoisy}},
       [](const F& f) {
         double best = kUnknown;
         for (const auto& [name, m] : f.methods)
           if (fully_connected(name) && !(m->miou_noisy <= best)) best = m->miou_noisy;
         return not_below(at(f, "when2com", kNoisy), best, 0.02);
       }},
      {"srms",
       "When2com's grouping at least twice chance",
       {{"when2com", kGrouping}, {"when2com", kChance}},
       [](const F& f) { return not_below(at(f, "when2com", kGrouping), 2 * at(f, "when2com", kChance)); }},
      {"srms",
       "the handshake finds the supporter: When2com's grouping above w/o H-Com's",
       {{"when2com", kGrouping}, {"when2com_no_hcom", kGrouping}},
       [](const F& f) { return above(at(f, "when2com", kGrouping), at(f, "when2com_no_hcom", kGrouping)); }},
      {"srms",
       "H-Com decides when: When2com's WhenToCom above w/o H-Com's",
       {{"when2com", kWhen}, {"when2com_no_hcom", kWhen}},
       [](const F& f) { return above(at(f, "when2com", kWhen), at(f, "when2com_no_hcom", kWhen)); }},
  };
}

// 3D shapes (table 3); accuracy on degraded views.
std::vector<Relation> shapes_relations() {
  return {
      {"shapes",
       "AllNorm is the ceiling: above every other method",
       {{"allnorm", kAccuracy}},
       [](const F& f) { return against_others(f, "allnorm", kAccuracy, any_method, above); }},
      {"shapes",
       "degradation hurts: OccDeg more than 10 points below AllNorm",
       {{"nocom", kAccuracy}, {"allnorm", kAccuracy}},
       [](const F& f) { return below(at(f, "nocom", kAccuracy), at(f, "allnorm", kAccuracy), 0.10); }},
      {"shapes",
       "fusion helps degraded views: CatAll, CommNet, VAIN and TarMac above OccDeg",
       {{"catall", kAccuracy},
        {"commnet", kAccuracy},
        {"vain", kAccuracy},
        {"tarmac", kAccuracy},
        {"nocom", kAccuracy}},
       [](const F& f) {
         const double nocom = at(f, "nocom", kAccuracy);
         return all({above(at(f, "catall", kAccuracy), nocom), above(at(f, "commnet", kAccuracy), nocom),
                     above(at(f, "vain", kAccuracy), nocom), above(at(f, "tarmac", kAccuracy), nocom)});
       }},
      {"shapes",
       "MVCNN's max over all views is poor: below OccDeg",
       {{"mvcnn", kAccuracy}, {"nocom", kAccuracy}},
       [](const F& f) { return below(at(f, "mvcnn", kAccuracy), at(f, "nocom", kAccuracy)); }},
      {"shapes",
       "When2com within 2 points of TarMac at a fifth of its bandwidth or less",
       {{"when2com", kAccuracy}, {"tarmac", kAccuracy}, {"when2com", kMbpf}, {"tarmac", kMbpf}},
       [](const F& f) { return near_tarmac(f, {kAccuracy}, 0.02, 1.0 / 5); }},
      {"shapes",
       "When2com's grouping above chance",
       {{"when2com", kGrouping}, {"when2com", kChance}},
       [](const F& f) { return above(at(f, "when2com", kGrouping), at(f, "when2com", kChance)); }},
  };
}

// 3D shapes: the query- and key-size figure.
std::vector<Relation> shapes_sweep_relations() {
  return {
      {"shapes",
       "When2com's grouping rises with Q up to 16 (K = 16 sweep; no step down by more than a point)",
       {},
       [](const F& f) { return rising(f.query_sweep, 16, kGrouping); }},
      {"shapes",
       "When2com's grouping saturates at Q = 16: no larger Q more than 2 points above it",
       {},
       [](const F& f) {
         if (!f.query_sweep.count(16) || f.query_sweep.rbegin()->first <= 16) return kNotMeasured;
         const double at16 = f.query_sweep.at(16)->grouping_acc;
         Verdict v = kHolds;
         for (auto it = f.query_sweep.upper_bound(16); it != f.query_sweep.end(); ++it)
           v = all({v, not_below(at16, it->second->grouping_acc, 0.02)});
         return v;
       }},
      {"shapes",
       "When2com's accuracy rises with Q: higher at the largest Q than at the smallest",
       {},
       [](const F& f) {
         if (f.query_sweep.size() < 2) return kNotMeasured;
         return above(f.query_sweep.rbegin()->second->accuracy, f.query_sweep.begin()->second->accuracy);
       }},
      {"shapes",
       "When2com's grouping rises with K up to 1024 (no step down by more than a point)",
       {},
       [](const F& f) { return rising(f.key_sweep, 1024, kGrouping); }},
  };
}

std::vector<Relation> make_relations() {
  std::vector<Relation> relations;
  for (auto* part :
       {&mrms_relations, &mrmps_relations, &srms_relations, &shapes_relations, &shapes_sweep_relations}) {
    std::vector<Relation> r = part();
    relations.insert(relations.end(), r.begin(), r.end());
  }
  return relations;
}

}  // namespace

const MethodFigures* CaseFigures::method(const std::string& name) const {
  const auto it = methods.find(name);
  return it == methods.end() ? nullptr : it->second;
}

const std::vector<Relation>& paper_relations() {
  static const std::vector<Relation> kRelations = make_relations();
  return kRelations;
}

}  // namespace mapsim::report
