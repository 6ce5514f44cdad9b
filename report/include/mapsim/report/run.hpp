#pragma once
// One `mapsim bench` run folder as the report reads it: results.json, config.yaml and each method's
// selections.json (docs/benchmark.md, docs/report.md). Every figure is a fraction (0..1) as results.json
// writes it; NaN stands for null or absent (a figure that does not apply, or an older run's missing key).
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace mapsim::report {

namespace fs = std::filesystem;

inline constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

struct MethodFigures {
  std::string name;  // the benchmark's method name (when2com, nocom, ...)
  double miou_noisy = kUnknown, miou_normal = kUnknown, miou_avg = kUnknown;  // segmentation, 0..1
  double accuracy = kUnknown, accuracy_normal = kUnknown;                     // 3D shapes, 0..1
  double links = kUnknown;          // off-diagonal kept entries per agent
  double link_fraction = kUnknown;  // links / (N - 1), where given instead of N (the paper's shapes table)
  double mbpf = kUnknown;           // MB (2^20 bytes) per agent per frame
  double when2com_acc = kUnknown, grouping_acc = kUnknown;  // 0..1
  double row_spread = kUnknown;  // how much M depends on the requester, 0..1 (docs/benchmark.md)
  double train_images_per_s = kUnknown, train_seconds = kUnknown;
  std::vector<double> class_iou_noisy, class_iou_normal;  // per class of BenchRun::classes, NaN where absent
  std::map<std::string, double> noisy_by_degradation;     // the noisy figure per degradation kind
};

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
  std::map<std::string, Selections> selections;  // by method, for the methods that wrote one
  // The resolved config (config.yaml) as key -> value text, or results.json's figures where it is absent:
  // what decides whether two runs differ only in one setting.
  std::map<std::string, std::string> settings;

  bool segmentation() const { return case_name != "shapes"; }
  // The folders, for tables and notes: dir, or "PARENT/{a, b, ...}" for parts side by side.
  std::string label() const;
  const MethodFigures* method(const std::string& name) const;  // nullptr when the run has none of that name
};

// Reads RUNDIR; throws mapsim::Error naming the file and key at fault. A method folder without
// selections.json is not an error (the method wrote none, or the run predates them).
BenchRun load_run(const fs::path& dir);

// Runs of one case, dataset and settings that share no method are parts of one table (the grid's
// case x method runs, scripts/reproduce.sh): each is merged into the first such run given, its methods
// and selections appended. Runs sharing a method stay apart, as before (the first is the case's table).
std::vector<BenchRun> merge_parts(std::vector<BenchRun> runs);

}  // namespace mapsim::report
