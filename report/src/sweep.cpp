#include "mapsim/report/sweep.hpp"

#include <algorithm>
#include <set>

namespace mapsim::report {

namespace {

// Everything that must be equal for two runs to be points of one sweep: the case, the dataset and every
// setting but the swept one.
std::map<std::string, std::string> signature(const BenchRun& run, SweptSetting setting) {
  std::map<std::string, std::string> s = run.settings;
  const char* key = setting == SweptSetting::kQuerySize ? "query_size" : "key_size";
  s.erase(key);
  for (const CaseInfo& c : all_cases()) s.erase("cases." + c.name + "." + key);
  s["(case)"] = run.case_name;
  s["(dataset)"] = run.dataset.lexically_normal().string();
  return s;
}

}  // namespace

std::string setting_name(SweptSetting setting) {
  return setting == SweptSetting::kQuerySize ? "query size (Q)" : "key size (K)";
}

long long setting_value(const BenchRun& run, SweptSetting setting) {
  return setting == SweptSetting::kQuerySize ? run.query_size : run.key_size;
}

std::vector<Sweep> find_sweeps(const std::vector<BenchRun>& runs, SweptSetting setting) {
  std::vector<Sweep> sweeps;
  std::vector<bool> grouped(runs.size(), false);
  for (size_t a = 0; a < runs.size(); ++a) {
    if (grouped[a] || setting_value(runs[a], setting) <= 0) continue;
    const auto key = signature(runs[a], setting);
    Sweep sweep{setting, runs[a].case_name, {}};
    std::set<long long> values;
    for (size_t b = a; b < runs.size(); ++b) {
      const long long v = setting_value(runs[b], setting);
      if (grouped[b] || v <= 0 || signature(runs[b], setting) != key) continue;
      grouped[b] = true;
      if (values.insert(v).second) sweep.runs.push_back(b);
    }
    if (sweep.runs.size() < 2) continue;
    std::sort(sweep.runs.begin(), sweep.runs.end(), [&](size_t x, size_t y) {
      return setting_value(runs[x], setting) < setting_value(runs[y], setting);
    });
    sweeps.push_back(std::move(sweep));
  }
  return sweeps;
}

std::vector<size_t> primary_runs(const std::vector<BenchRun>& runs) {
  // The cases in the order of the report's tables, each case's in SPEC order.
  std::vector<const CaseInfo*> cases;
  for (const CaseInfo& c : all_cases()) cases.push_back(&c);
  std::stable_sort(cases.begin(), cases.end(),
                   [](const CaseInfo* a, const CaseInfo* b) { return a->table < b->table; });
  std::vector<size_t> primary;
  for (const CaseInfo* c : cases)
    for (size_t i = 0; i < runs.size(); ++i)
      if (runs[i].case_name == c->name) {
        primary.push_back(i);
        break;
      }
  return primary;
}

}  // namespace mapsim::report
