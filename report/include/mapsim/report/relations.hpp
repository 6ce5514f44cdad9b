#pragma once
// The paper's relations between methods (the "relation in the paper" rows of
// docs/results/notes/2026-12-18-resnet18-cpu-grids.md and the targets of issue 22), kept as data beside the
// paper's numbers (paper.cpp), and their verdicts on a set of runs: in each seed, and on the means over the
// seeds.
#include <map>
#include <string>
#include <vector>

#include "mapsim/report/run.hpp"
#include "mapsim/report/tables.hpp"

namespace mapsim::report {

enum class Verdict { kHolds, kFails, kNotMeasured };

// What a relation reads: one case's methods by name (one seed's figures, or the means), and When2com at
// each point of the case's query- and key-size sweeps, by Q or K.
struct CaseFigures {
  std::map<std::string, const MethodFigures*> methods;
  std::map<long long, const MethodFigures*> query_sweep, key_sweep;
  const MethodFigures* method(const std::string& name) const;  // nullptr when absent
};

// A figure of one method that a relation quotes: the paper's value and ours are shown beside it.
struct Quote {
  const char* method;
  double MethodFigures::*field;
};

struct Relation {
  const char* case_name;
  const char* text;
  std::vector<Quote> quotes;
  Verdict (*holds)(const CaseFigures&);
};

const std::vector<Relation>& paper_relations();

struct RelationVerdict {
  const Relation* relation = nullptr;
  Verdict mean = Verdict::kNotMeasured;  // on the means over the seeds
  int holds = 0, measured = 0;           // seeds where it holds, of those where it could be measured
  std::vector<std::string> failing;      // what failed, where the relation names it (convergence)
};

// A case's verdicts with one variant's rows: "paper", or "reference" (the reference-code rows in place
// of the paper rows of the same methods).
struct CaseVerdicts {
  std::string case_name, variant;
  size_t seeds = 0;
  std::vector<RelationVerdict> relations;
};

// For each case's first run (and the case's sweeps), every relation of the case and the convergence line;
// with the reference rows too where the run has any.
std::vector<CaseVerdicts> evaluate_relations(const std::vector<BenchRun>& runs);

// Per case name, the marks of the paper variant's relations for the case tables (R1, R2, ... in the order
// of relation_tables), each method's the relations that quote it.
std::map<std::string, RelationMarks> relation_marks(const std::vector<CaseVerdicts>& verdicts);

// One table per case: its number (R1, ...), relation, the paper's figures, ours (the means), its verdicts,
// and the reference code's beside them where evaluated.
std::vector<Table> relation_tables(const std::vector<BenchRun>& runs,
                                   const std::vector<CaseVerdicts>& verdicts);

// One line per relation and variant, for stdout: "MRMS: TEXT: holds in k of K seeds; in the mean: yes".
std::vector<std::string> relation_lines(const std::vector<CaseVerdicts>& verdicts);

}  // namespace mapsim::report
