#pragma once
// `mapsim bench`: train and evaluate methods on one dataset and write the run folder (SPEC section 12,
// docs/benchmark.md). Torch-free, so the CLI does not compile against Torch.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mapsim/common/interrupt.hpp"
#include "mapsim/generator/dataset_index.hpp"

namespace mapsim::bench {

// A case's own settings in place of the run's (a config's `cases.<case>` section); unset: the run's.
struct CaseSettings {
  std::optional<int> input_size;  // a square network input, pixels (3D shapes: its images' size)
  std::optional<int> batch;       // frames per step
  std::optional<int64_t> iterations;
  std::optional<int> output_stride;  // where a whole object needs a coarser grid than a street
  std::optional<int64_t> query_size;
  std::optional<double> self_warmup;
  std::optional<double> own_dropout;
  std::optional<double> key_query_width;
};

// The cases' own settings that every preset keeps: the paper's query size where a case has its own.
std::map<std::string, CaseSettings> default_case_settings();

// Every setting of a run; a preset fills it, a YAML file (benchmark/examples/bench.yaml) may override keys.
struct BenchConfig {
  int input_width = 64, input_height = 64;  // network input, pixels (the dataset is resized at load)
  std::string backbone = "resnet18";  // the trunk: resnet18 (the paper's) or convnet (docs/benchmark.md)
  double width = 0.25;                // channel multiplier (1 = the paper's ResNet18)
  // The encoder's output stride: resnet18 32 (the paper's), 16 or 8 (dilated); convnet 4 to 32.
  int output_stride = 32;
  int key_query_stride = 0;     // When2com's key/query trunk's, as output_stride, or 0 = output_stride
  double key_query_width = 0;   // When2com's key/query trunk's channel multiplier, or 0 = width
  int batch = 2;                // frames per step, each with all N agents
  int64_t iterations = 1000;    // training steps per method
  double learning_rate = 1e-3;  // Adam
  std::string lr_schedule = "constant";  // constant, or cosine: from learning_rate down to 0 at the last step
  uint64_t seed = 1337;
  int64_t eval_every = 250;        // steps between validations (best checkpoint by validation score)
  int64_t checkpoint_every = 100;  // steps between resumable checkpoints
  int64_t val_frames = 0;          // validation frames used (0 = the whole split)
  int64_t test_frames = 0;         // test frames used (0 = the whole split)
  int eval_batch = 4;
  int64_t query_size = 32, key_size = 1024;  // When2com's Q and K
  double delta = 0;  // activation threshold; 0 = the variant's (1/N paper, 0.2 reference)
  // Fraction of the training steps in which an agent is not a candidate of its own softmax row, so the
  // match between agents forms before the self entry (When2com's "when") can take every row.
  double self_warmup = 0;
  // Probability, per agent and training step, that the decoder's copy of the agent's own features beside
  // a fused map is zeroed, so that the decoder must read the fused map and the attention gets gradient
  // (docs/results/notes/2026-12-18-own-dropout.md); 0 = the paper's. Validation and test read both.
  double own_dropout = 0;
  // paper: the paper's formulas; reference: the authors' released code's where it differs, for the
  // methods it has (docs/benchmark.md, "Variants").
  std::string variant = "paper";
  // The split the figures are of: test, or val or train where asked (a dataset without test frames).
  std::string test_split = "test";
  std::map<std::string, CaseSettings> cases = default_case_settings();  // by case name
};

// The settings the dataset's case trains with: the run's, with its `cases` entry's in their place.
BenchConfig for_case(const BenchConfig& config, const DatasetIndex& index);

// Whether training step `step` (counted from 0) lets each agent be a candidate of its own row of M:
// not during the first self_warmup * iterations steps.
bool self_candidate_at(const BenchConfig& config, int64_t step);

// The learning rate of training step `step` (counted from 0) under lr_schedule.
double learning_rate_at(const BenchConfig& config, int64_t step);

// key_query_stride with 0 resolved to output_stride, key_query_width with 0 to width.
int resolved_key_query_stride(const BenchConfig& config);
double resolved_key_query_width(const BenchConfig& config);

// What `--methods all` runs on a case of `task`: every registered method, MVCNN on 3D shapes only;
// with `reference_only`, those of them that the reference variant changes.
std::vector<std::string> all_methods(Task task, bool reference_only = false);
// all_methods(task, reference) as runs: a method, then those of them that test its checkpoint
// (MethodInfo::trains_as), as `mapsim bench --print-methods` prints them for reproduce.sh.
std::vector<std::vector<std::string>> method_runs(Task task, bool reference);

BenchConfig preset_config(const std::string& name);  // smoke | cpu | paper; throws naming --preset
void apply_config_file(BenchConfig& config, const fs::path& path);  // strict: unknown keys are errors
// The preset, then the file's keys (none when `path` is empty): what a run trains with and writes.
BenchConfig resolve_config(const std::string& preset, const fs::path& path);
std::string to_yaml(const BenchConfig& config);

// A learned selection's checkpoint tested again with other links (docs/benchmark.md, "Diagnostics");
// nan for a method without one (Method::selects_links).
struct SelectionDiagnostic {
  static constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  double noisy = kNan, normal = kNan;  // mIoU (segmentation) or accuracy (shapes), 0..1
  double links = kNan;                 // per agent
};

// One method's test-split figures; nan where a figure does not apply.
struct MethodResult {
  std::string method;
  double miou_noisy = 0, miou_normal = 0, miou_avg = 0;   // segmentation, 0..1
  std::vector<double> class_iou_noisy, class_iou_normal;  // segmentation: IoU per class id, nan if absent
  double accuracy = 0, accuracy_normal = 0;               // shapes: degraded and normal agents, 0..1
  // The noisy figure (mIoU, or accuracy for shapes) over the degraded agents of each degradation kind.
  std::map<std::string, double> noisy_by_degradation;
  double links = 0, mbpf = 0;                          // per agent per frame
  double links_noisy = 0, links_normal = 0;            // links per degraded and per normal agent
  double when2com_acc = 0, grouping_acc = 0;           // 0..1
  double grouping_chance = 0;                          // SelectionStats::grouping_chance, 0..1
  double row_spread = 0;                               // SelectionStats::row_spread, 0..1
  std::vector<std::pair<int64_t, double>> val_scores;  // (step, validation score) at every evaluation
  // max - min of the validation scores from the last quarter of the steps on: under 0.01 is "converged".
  double val_last_quarter_range = 0;
  double first_loss = 0, last_loss = 0;  // mean training loss of the first and last tenth of steps
  double train_images_per_s = 0, train_seconds = 0;
  int64_t best_step = 0;
  std::string trained_as;  // the method whose checkpoint was tested (MethodInfo::trains_as); "" = its own
  SelectionDiagnostic soft, oracle;  // with M itself, as trained; with the ground truth's (truth_links)
};

struct TrainControl {
  bool resume = false;                // continue from the method folder's checkpoint
  bool quiet = false;                 // no progress bar
  fs::path log;                       // appended to when set
  const StopRequest* stop = nullptr;  // checked after every step: save, then throw Interrupted
};

// Trains `method` on the train split, keeps the best checkpoint by validation, evaluates it on the test
// split. Writes last.pt, best.pt and result.json into `dir`. A method that trains as another
// (MethodInfo::trains_as) whose folder beside `dir` holds its finished training tests that checkpoint.
MethodResult train_method(const DatasetIndex& index, const std::string& method, const BenchConfig& config,
                          const fs::path& dir, const TrainControl& control);

struct BenchOptions {
  fs::path data;
  std::string split;            // the dataset's case: srms | mrms | mrmps | shapes
  std::string methods = "all";  // all, or names separated by commas
  std::string preset = "smoke";
  fs::path config;         // optional YAML overriding the preset
  std::string variant;     // paper | reference over the config's; empty: the config's
  std::string test_split;  // test | val | train over the config's; empty: the config's
  fs::path out;
  int threads = 0;  // intra-op threads (0 = the cores)
  bool resume = false;
  bool force = false;  // write into a non-empty folder that is not a run, beside its files
  bool quiet = false;
};

std::vector<MethodResult> run_benchmark(const BenchOptions& options);

// The files write_results puts in a run folder, beside config.yaml, log.txt and one folder per method.
inline constexpr const char *kResultsJson = "results.json", *kResultsCsv = "results.csv",
                            *kResultsMd = "results.md";
inline constexpr const char* kResultFiles[] = {kResultsJson, kResultsCsv, kResultsMd};

// results.json, results.csv and results.md in `dir` (laid out like the paper's tables).
void write_results(const fs::path& dir, const DatasetIndex& index, const BenchConfig& config,
                   const std::vector<MethodResult>& results);
std::string results_markdown(const DatasetIndex& index, const BenchConfig& config,
                             const std::vector<MethodResult>& results);

// The frames the figures are of (config.test_split's, the first test_frames); throws naming the dataset
// and the flag to pass when that split has none.
std::vector<size_t> scored_frames(const DatasetIndex& index, const BenchConfig& config);

}  // namespace mapsim::bench
