#pragma once
// One `mapsim bench` run folder as the report reads it: results.json, config.yaml and each method's
// selections.json (docs/benchmark.md, docs/report.md). Every figure is a fraction (0..1) as results.json
// writes it; NaN stands for null or absent (a figure that does not apply, or an older run's missing key).
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "mapsim/common/cases.hpp"

namespace mapsim::report {

namespace fs = std::filesystem;

inline constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

struct MethodFigures {
  std::string name;               // the benchmark's method name (when2com, nocom, ...)
  std::string label;              // the method's own name for tables (results.json); empty: paper_name
  std::string variant = "paper";  // paper | reference: the paper's formulas or the released code's behaviour
  double miou_noisy = kUnknown, miou_normal = kUnknown, miou_avg = kUnknown;  // segmentation, 0..1
  double accuracy = kUnknown, accuracy_normal = kUnknown;                     // 3D shapes, 0..1
  double links = kUnknown;                                 // off-diagonal kept entries per agent
  double links_noisy = kUnknown, links_normal = kUnknown;  // the same per degraded and per normal agent
  double link_fraction = kUnknown;  // links / (N - 1), where given instead of N (the paper's shapes table)
  double mbpf = kUnknown;           // MB (2^20 bytes) per agent per frame
  double when2com_acc = kUnknown, grouping_acc = kUnknown;  // 0..1
  double row_spread = kUnknown;              // how much M depends on the requester, 0..1 (docs/benchmark.md)
  double grouping_chance = kUnknown;         // the grouping accuracy of a random pick, 0..1
  double val_last_quarter_range = kUnknown;  // max - min validation score over training's last quarter, 0..1
  double train_images_per_s = kUnknown, train_seconds = kUnknown;
  // A learned selection's checkpoint tested with every link M weights (soft) and with the ground truth's
  // (oracle): the noisy and normal figures (mIoU or accuracy, 0..1) and links per agent.
  double soft_noisy = kUnknown, soft_normal = kUnknown, soft_links = kUnknown;
  double oracle_noisy = kUnknown, oracle_normal = kUnknown, oracle_links = kUnknown;
  std::vector<double> class_iou_noisy, class_iou_normal;  // per class of BenchRun::classes, NaN where absent
  std::map<std::string, double> noisy_by_degradation;     // the noisy figure per degradation kind
  // In a run averaged over seeds (average_seeds), every figure above is the mean over the seeds that
  // have it, and `seeds` holds each seed's own figures in the run's seed order; else it is empty.
  std::vector<MethodFigures> seeds;

  bool reference() const { return variant == "reference"; }
};

// A method's key in BenchRun::selections and report.json: "when2com", or "when2com@reference".
std::string method_key(const MethodFigures& m);

// A scalar figure of MethodFigures by its results.json key.
struct FigureField {
  const char* key;
  double MethodFigures::*field;
};
const std::vector<FigureField>& figure_fields();

// One test frame of selections.json: what each agent held and the matrices the method used.
struct SelectionFrame {
  std::string frame;                // the frame id as written
  std::vector<std::string> images;  // per agent, relative to the dataset folder
  std::vector<bool> degraded;       // per agent
  std::vector<int> link;            // per agent: the agent holding the view it needs (own index if none)
  std::vector<std::vector<double>> attention;  // N x N rows of M (row i = agent i's weights); empty when null
  std::vector<std::vector<double>> kept;       // N x N rows of the entries used at inference
};

struct Selections {
  fs::path path;
  std::vector<std::string> agents;
  std::vector<SelectionFrame> frames;
};

struct BenchRun {
  fs::path dir;                           // as given on the command line; the first of `parts`
  std::vector<fs::path> parts;            // every run folder merged into this one (merge_parts), dir first
  std::string case_name;                  // srms | mrms | mrmps | shapes
  fs::path dataset;                       // empty when results.json names none
  int input_width = 0, input_height = 0;  // 0 = unknown
  long long iterations = 0, query_size = 0, key_size = 0, output_stride = 0;  // 0 = unknown
  double width = kUnknown;                                                    // channel multiplier
  int num_agents = 0;                                                         // 0 = unknown
  std::vector<std::string> classes;
  std::vector<MethodFigures> methods;            // in results.json's order
  std::map<std::string, Selections> selections;  // by method_key, for the methods that wrote one
  // The resolved config (config.yaml) as key -> value text, or results.json's figures where it is absent:
  // what decides whether two runs differ only in one setting.
  // Neither `seed` nor `variant` is in it: runs that differ only in those are one table.
  std::map<std::string, std::string> settings;
  std::string seed;                 // config.yaml's seed, as written; "" when unknown
  std::string variant = "paper";    // results.json's variant (absent: paper); its methods carry it too
  std::string test_split = "test";  // the split its figures are of (results.json's; absent: test)
  // After average_seeds: the runs averaged into this one, one per seed, in the order given (one entry,
  // a copy of this run, for a single seed).
  std::vector<BenchRun> seed_runs;

  bool segmentation() const {
    const CaseInfo* c = find_case(case_name);
    return !c || c->task == Task::kSegmentation;
  }
  // The folders, for tables and notes: dir, or "PARENT/{a, b, ...}" for parts side by side.
  std::string label() const;
  // nullptr when the run has no such method of that variant.
  const MethodFigures* method(const std::string& name, const std::string& of_variant = "paper") const;
};

// Reads RUNDIR; throws mapsim::Error naming the file and key at fault. A method folder without
// selections.json is not an error (the method wrote none, or the run predates them).
BenchRun load_run(const fs::path& dir);

// Runs of one case, dataset, seed and settings that share no method of one variant are parts of one
// table (the grid's case x method runs, scripts/reproduce.sh): each is merged into the first such run
// given, its methods and selections appended (a reference-variant method beside the paper's of the same
// name). Runs sharing a method stay apart, as before (the first is the case's table).
std::vector<BenchRun> merge_parts(std::vector<BenchRun> runs);

// Merged runs that differ only in their seed become one run whose figures are the means over the seeds
// (MethodFigures::seeds, BenchRun::seed_runs keep each seed's own). A run whose seed is already in a
// group starts another. Every run returned has seed_runs, one entry for a single seed.
std::vector<BenchRun> average_seeds(std::vector<BenchRun> runs);

// Rewrites every path of `runs` (folders, parts, dataset, selections, and those of seed_runs) relative to
// the report folder `out`, so that no report file holds a path of the machine it was made on; `out / p`
// still names each for reading.
void relative_to_report(std::vector<BenchRun>& runs, const fs::path& out);

// The sample standard deviation of `get` over a method's seeds; NaN with fewer than two known values.
double seed_spread(const MethodFigures& m, const std::function<double(const MethodFigures&)>& get);

}  // namespace mapsim::report
