#pragma once
// Which runs form a query-size or key-size sweep: runs of one case on one dataset whose settings differ
// only in that one (query_size, with a case's own cases.<case>.query_size, or key_size).
#include <string>
#include <vector>

#include "mapsim/report/run.hpp"

namespace mapsim::report {

enum class SweptSetting { kQuerySize, kKeySize };

struct Sweep {
  SweptSetting setting;
  std::string case_name;
  std::vector<size_t> runs;  // indices into the runs given, by increasing value; one run per value
};

std::string setting_name(SweptSetting setting);                      // "query size (Q)" / "key size (K)"
long long setting_value(const BenchRun& run, SweptSetting setting);  // 0 = unknown

// Every sweep in `runs`: a group of at least two runs of one case that differ in the setting and in
// nothing else. A run whose value is unknown is in none; of runs with equal values the first is kept.
std::vector<Sweep> find_sweeps(const std::vector<BenchRun>& runs, SweptSetting setting);

// The first run given of each case, in the order the tables show the cases (MRMS, MRMPS, shapes, SRMS).
std::vector<size_t> primary_runs(const std::vector<BenchRun>& runs);

}  // namespace mapsim::report
