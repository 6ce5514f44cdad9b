#pragma once
// The report's tables, laid out like the paper's: MRMS and MRMPS side by side, the 3D-shape table and
// SRMS. One Table model, written as Markdown (tables.md) and as HTML (index.html).
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mapsim/report/run.hpp"
#include "mapsim/report/sweep.hpp"

namespace mapsim::report {

struct Table {
  std::string title;    // a heading
  std::string caption;  // one line under it: units, source
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as header
};

// Per method name, the verdicts of the paper's relations that quote it: "R2 yes (3 of 3), R4 no (0 of 3)"
// (relation_marks in relations.hpp).
using RelationMarks = std::map<std::string, std::string>;

// What a case table shows beside our figures, per run of the table (both empty, or one per run): the
// paper's figures of the run's case (paper_run), in brackets after ours in the paper method's row, and a
// column of the relations' verdicts.
struct Beside {
  std::vector<const BenchRun*> paper;
  std::vector<RelationMarks> marks;
};

// Runs of the multi-agent segmentation cases side by side (MRMS and MRMPS, at least one): Model, then per
// run its bandwidth (MBpf / links), mIoU % Noisy, Normal, Avg, and WhenToCom and Grouping % where a
// method reports them.
Table segmentation_table(const std::vector<const BenchRun*>& runs, const std::string& title,
                         const Beside& beside = {});
// Model | Bandwidth (links as a fraction of full connectivity / MBpf) | Degraded | Normal (accuracy %),
// plus WhenToCom and Grouping where a method reports them.
Table shapes_table(const BenchRun& run, const std::string& title, const Beside& beside = {});
// Model | MBpf | Noisy | Normal | Avg | WhenToCom | Grouping.
Table srms_table(const BenchRun& run, const std::string& title, const Beside& beside = {});

// IoU % per class (results.json's classes), "noisy / normal", for the methods that report them.
Table class_iou_table(const BenchRun& run, const std::string& title);

// The noisy figure (mIoU, or accuracy for shapes) per degradation kind, beside the noisy figure of all
// degraded agents, for the methods that record it.
Table degradation_table(const BenchRun& run, const std::string& title);

// Where a learned selection's figures come from: per method with one, its links per degraded and per
// normal agent, and its noisy and normal figures with its own links, with soft ones and with the ground
// truth's (docs/benchmark.md, "Diagnostics").
Table selection_diagnostics_table(const BenchRun& run, const std::string& title);

// The input runs, one row each: folder, case, input size, iterations, width, stride, Q, K, methods.
Table runs_table(const std::vector<BenchRun>& runs);
// When2com's figures against the swept setting, one row per run of the sweep.
Table sweep_table(const std::vector<BenchRun>& runs, const Sweep& sweep);

// For each case present, the table of its first run with the paper's figures beside ours and `marks` (by
// case name) in a column; then the per-class IoU of those runs that record it, then one table for each
// further run.
std::vector<Table> result_tables(const std::vector<BenchRun>& runs,
                                 const std::map<std::string, RelationMarks>& marks = {});

std::string to_markdown(const Table& table);
std::string to_html(const Table& table);

// Cell formats shared with the plots: "-" for NaN.
std::string percent_cell(double fraction);  // 0.5785 -> "57.85"
std::string mbpf_cell(double mbpf);         // three significant digits: "2.5", "0.385", "0.000123"

// A figure of a method, in `format`; "mean ± std" (both in `format`) when the method has two or more seeds
// that know it.
using Figure = std::function<double(const MethodFigures&)>;
std::string seed_cell(const MethodFigures& m, const Figure& figure, std::string (*format)(double));
std::string seed_cell(const MethodFigures& m, double MethodFigures::*field, std::string (*format)(double));

// "from RUN", and over how many seeds where more than one: every table's source line.
std::string source(const BenchRun& run);

}  // namespace mapsim::report
