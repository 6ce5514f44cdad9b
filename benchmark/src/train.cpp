// Training, validation and test of one method, with resumable checkpoints; and the whole run.
#include <fmt/format.h>
#include <malloc.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "mapsim/benchmark/bench.hpp"
#include "mapsim/benchmark/loader.hpp"
#include "mapsim/benchmark/method.hpp"
#include "mapsim/benchmark/metrics.hpp"
#include "mapsim/common/clock.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "results.hpp"

namespace mapsim::bench {

namespace {

constexpr const char* kLogFile = "log.txt";

torch::Device pick_device() {
  return torch::cuda::is_available() ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
}

NetworkOptions network_options(const DatasetIndex& index, const BenchConfig& c, const MethodInfo& method) {
  NetworkOptions o;
  o.task = index.task;
  o.agents = index.num_agents();
  o.classes = index.num_classes;
  o.input_height = c.input_height;
  o.input_width = c.input_width;
  o.backbone = backbone_from_name(c.backbone);
  o.width = c.width;
  o.output_stride = c.output_stride;
  o.key_query_stride = resolved_key_query_stride(c);
  o.key_query_width = resolved_key_query_width(c);
  o.query_size = c.query_size;
  o.key_size = c.key_size;
  o.delta = c.delta;
  o.variant = method.has_reference ? variant_from_name(c.variant) : Variant::kPaper;
  return o;
}

// Seeds RandCom's draws per training step and per evaluation batch, disjointly.
uint64_t step_seed(const BenchConfig& c, int64_t step) {
  return c.seed * 2654435761ULL + static_cast<uint64_t>(step);
}
uint64_t eval_seed(const BenchConfig& c, size_t batch) { return ~step_seed(c, static_cast<int64_t>(batch)); }

torch::Tensor scored_agents_tensor(const DatasetIndex& index, const torch::Device& device) {
  std::vector<int64_t> agents;
  const std::vector<bool> scored = index.scored_agents();
  for (size_t a = 0; a < scored.size(); ++a)
    if (scored[a]) agents.push_back(static_cast<int64_t>(a));
  return torch::tensor(agents, torch::kInt64).to(device);
}

// Cross-entropy over the scored agents: per pixel for segmentation, per agent for shapes.
torch::Tensor loss_of(const MethodOutput& out, const torch::Tensor& labels, const torch::Tensor& agents) {
  const torch::Tensor logits = out.logits.index_select(1, agents).flatten(0, 1);  // (M, classes[, H, W])
  return torch::nn::functional::cross_entropy(logits, labels.index_select(1, agents).flatten(0, 1));
}

// One test frame's communication, kept for the report's pictures of the learned graph.
struct SelectionSample {
  size_t frame = 0;         // index into DatasetIndex::frames
  torch::Tensor attention;  // (N, N) the learned matrix M; undefined for methods without one
  torch::Tensor kept;       // (N, N) the entries used at inference
};

// The case's figure of a confusion matrix: mIoU for segmentation, accuracy for shapes.
double figure(const ConfusionMatrix& m, Task task) {
  return task == Task::kSegmentation ? m.mean_iou() : m.accuracy();
}

struct Evaluation {
  explicit Evaluation(int classes) : noisy(classes), normal(classes) {}
  ConfusionMatrix noisy, normal;                          // agents whose own view is degraded, and the others
  std::map<std::string, ConfusionMatrix> by_degradation;  // the noisy agents again, by degradation kind
  SelectionStats selection;
  std::vector<SelectionSample> samples;  // the first frames with a degraded agent, up to the asked number

  // One number to pick the best checkpoint: the mean of the noisy and normal figures present.
  double score(Task task) const {
    const double a = figure(noisy, task), b = figure(normal, task);
    if (std::isnan(a)) return std::isnan(b) ? 0 : b;
    return std::isnan(b) ? a : (a + b) / 2;
  }
};

Evaluation evaluate(Method& model, const DatasetIndex& index, ImageCache& cache,
                    const std::vector<size_t>& frames, const BenchConfig& c, const torch::Device& device,
                    Selection selection, size_t samples = 0) {
  torch::NoGradGuard no_grad;
  model.eval();
  Evaluation e(index.num_classes);
  const std::vector<bool> scored = index.scored_agents();
  Prefetcher batches(index, evaluation_plan(frames, c.eval_batch),
                     LoadOptions{c.input_width, c.input_height, !model.clean_data()}, &cache);
  size_t k = 0;
  while (std::optional<Batch> b = batches.next()) {
    ForwardOptions forward{selection, eval_seed(c, k++)};
    if (selection == Selection::kGiven) forward.given = truth_links(b->degraded, b->supporters);
    const MethodOutput out = model.forward(b->images.to(device), forward);
    const torch::Tensor predicted = out.logits.argmax(2).cpu();  // (B, N, H, W) or (B, N)
    const int64_t batch = predicted.size(0), agents = predicted.size(1);
    for (int64_t i = 0; i < batch; ++i)
      for (int64_t a = 0; a < agents; ++a) {
        if (!scored[static_cast<size_t>(a)]) continue;
        const bool degraded = b->degraded[i][a].item<bool>();
        (degraded ? e.noisy : e.normal).add(b->labels[i][a], predicted[i][a]);
        const AgentFiles& files =
            index.frames[b->frames[static_cast<size_t>(i)]].agents[static_cast<size_t>(a)];
        if (degraded && !files.degradation.empty())
          e.by_degradation.try_emplace(files.degradation, index.num_classes)
              .first->second.add(b->labels[i][a], predicted[i][a]);
      }
    e.selection.add(out.attention, out.kept, b->degraded, b->supporters, scored);
    for (int64_t i = 0; i < batch && e.samples.size() < samples; ++i)
      if (b->degraded[i].any().item<bool>())
        e.samples.push_back({b->frames[static_cast<size_t>(i)],
                             out.attention.defined() ? out.attention[i].cpu() : torch::Tensor(),
                             out.kept[i].cpu()});
  }
  model.train();
  return e;
}

// Everything a resumed run needs besides the weights and the optimiser.
struct TrainState {
  int64_t step = 0;
  double best_score = -1;
  int64_t best_step = 0;
  std::vector<double> losses;  // one per step
  std::vector<int64_t> val_steps;
  std::vector<double> val_scores;  // at val_steps
  double timed_seconds = 0;        // training steps after the warm-up, for images/s
  int64_t timed_images = 0;
};

void save_checkpoint(const fs::path& path, const std::string& method, const std::string& config,
                     Method& model, torch::optim::Adam& optimizer, const TrainState& s) {
  torch::serialize::OutputArchive archive, weights, adam;
  archive.write("method", c10::IValue(method));
  archive.write("config", c10::IValue(config));
  archive.write("step", c10::IValue(s.step));
  archive.write("best_score", c10::IValue(s.best_score));
  archive.write("best_step", c10::IValue(s.best_step));
  archive.write("losses", torch::tensor(s.losses, torch::kDouble));
  archive.write("val_steps", torch::tensor(s.val_steps, torch::kInt64));
  archive.write("val_scores", torch::tensor(s.val_scores, torch::kDouble));
  archive.write("timed_seconds", c10::IValue(s.timed_seconds));
  archive.write("timed_images", c10::IValue(s.timed_images));
  model.save(weights);
  optimizer.save(adam);
  archive.write("model", weights);
  archive.write("optimizer", adam);
  const fs::path tmp = path.string() + ".tmp";
  archive.save_to(tmp.string());
  fs::rename(tmp, path);
}

template <typename T>
std::vector<T> read_vector(torch::serialize::InputArchive& archive, const char* key) {
  torch::Tensor t;
  archive.read(key, t);
  t = t.cpu().contiguous();
  return std::vector<T>(t.data_ptr<T>(), t.data_ptr<T>() + t.numel());
}

// Restores the weights (and, given `optimizer` and `state`, the rest); every mismatch names the file.
void load_checkpoint(const fs::path& path, const std::string& method, const std::string& config,
                     Method& model, const torch::Device& device, torch::optim::Adam* optimizer,
                     TrainState* state) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path.string(), device);
  } catch (const c10::Error&) {
    throw_error("{}: not a readable checkpoint (truncated or corrupt); delete it to start the method again",
                path.string());
  }
  try {
    c10::IValue value;
    archive.read("method", value);
    if (value.toStringRef() != method)
      throw_error("{}: a checkpoint of method '{}', not '{}'", path.string(), value.toStringRef(), method);
    archive.read("config", value);
    if (value.toStringRef() != config)
      throw_error("{}: written with another configuration than this run's", path.string());
    torch::serialize::InputArchive weights;
    archive.read("model", weights);
    model.load(weights);
    if (!optimizer) return;
    torch::serialize::InputArchive adam;
    archive.read("optimizer", adam);
    optimizer->load(adam);
    archive.read("step", value);
    state->step = value.toInt();
    archive.read("best_score", value);
    state->best_score = value.toDouble();
    archive.read("best_step", value);
    state->best_step = value.toInt();
    archive.read("timed_seconds", value);
    state->timed_seconds = value.toDouble();
    archive.read("timed_images", value);
    state->timed_images = value.toInt();
    state->losses = read_vector<double>(archive, "losses");
    state->val_steps = read_vector<int64_t>(archive, "val_steps");
    state->val_scores = read_vector<double>(archive, "val_scores");
  } catch (const c10::Error& e) {
    throw_error("{}: not a checkpoint of this method ({})", path.string(), e.what_without_backtrace());
  }
}

// Test-only fault injection (like the generator's): MAPSIM_TEST_KILL_AT=K kills the process with SIGKILL
// right after training step K, counted over the whole process.
void maybe_kill_for_test() {
  static TestCountdown kill_at("MAPSIM_TEST_KILL_AT");
  if (kill_at.reached()) std::raise(SIGKILL);
}

void append_log(const TrainControl& control, const std::string& line) {
  if (control.log.empty()) return;
  std::ofstream log(control.log, std::ios::app);
  log << line << "\n";
  if (!log) throw_error("{}: cannot append to the log", control.log.string());
}

std::vector<size_t> first(std::vector<size_t> frames, int64_t count) {
  if (count > 0 && static_cast<int64_t>(frames.size()) > count) frames.resize(static_cast<size_t>(count));
  return frames;
}

constexpr size_t kSelectionSamples = 4;

nlohmann::json matrix_rows(const torch::Tensor& m) {  // (N, N) -> [[...], ...]
  if (!m.defined()) return nullptr;
  const torch::Tensor d = m.to(torch::kFloat64).contiguous();
  nlohmann::json rows = nlohmann::json::array();
  for (int64_t i = 0; i < d.size(0); ++i) {
    const double* row = d[i].data_ptr<double>();
    rows.push_back(std::vector<double>(row, row + d.size(1)));
  }
  return rows;
}

// RUNDIR/<method>/selections.json (docs/benchmark.md): the test frames' images, their communication
// labels and the matrices the method used, paths relative to the dataset.
void write_selections(const fs::path& path, const DatasetIndex& index, const std::string& method,
                      const std::vector<SelectionSample>& samples) {
  nlohmann::json frames = nlohmann::json::array();
  for (const SelectionSample& s : samples) {
    const FrameFiles& f = index.frames[s.frame];
    nlohmann::json images = nlohmann::json::array(), clean = nlohmann::json::array(),
                   degraded = nlohmann::json::array(), link = nlohmann::json::array();
    for (const AgentFiles& a : f.agents) {
      images.push_back(fs::relative(a.noisy_rgb, index.root).generic_string());
      clean.push_back(fs::relative(a.clean_rgb, index.root).generic_string());
      degraded.push_back(a.degraded);
      link.push_back(a.link);
    }
    frames.push_back({{"frame", f.index},
                      {"images", images},
                      {"clean_images", clean},
                      {"degraded", degraded},
                      {"link", link},
                      {"attention", matrix_rows(s.attention)},
                      {"kept", matrix_rows(s.kept)}});
  }
  const nlohmann::json j = {
      {"method", method}, {"case", index.case_name}, {"agents", index.agent_names}, {"frames", frames}};
  write_text_atomic(path, j.dump(1) + "\n");
}

double mean_of(const std::vector<double>& v, size_t begin, size_t end) {
  double sum = 0;
  for (size_t k = begin; k < end; ++k) sum += v[k];
  return end > begin ? sum / static_cast<double>(end - begin) : std::nan("");
}

void set_learning_rate(torch::optim::Adam& optimizer, double lr) {
  for (torch::optim::OptimizerParamGroup& group : optimizer.param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

// How far the validation score moved from the last quarter of the steps on (nan with fewer than two
// validations there): the convergence check of docs/benchmark.md.
double last_quarter_range(const TrainState& s, int64_t iterations) {
  double lo = INFINITY, hi = -INFINITY;
  int count = 0;
  for (size_t k = 0; k < s.val_steps.size(); ++k)
    if (4 * s.val_steps[k] >= 3 * iterations) {
      lo = std::min(lo, s.val_scores[k]);
      hi = std::max(hi, s.val_scores[k]);
      ++count;
    }
  return count >= 2 ? hi - lo : std::nan("");
}

// glibc hands every freed block above 128 KiB back to the OS and faults it in again on the next step;
// keeping them in the heap more than doubles CPU training speed (docs/benchmark.md, measured).
void keep_freed_tensors_in_the_heap() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

// What one method's training and testing share.
struct MethodRun {
  const DatasetIndex& index;
  ImageCache& cache;  // the images of every split, decoded once
  const std::string& name;
  const BenchConfig& c;
  const TrainControl& control;
  const std::string config;  // the checkpoints' record of the settings
  const fs::path last, best;
  const torch::Device device;
  Method& model;
  torch::optim::Adam& optimizer;
};

// Validates at an evaluation step, keeps best.pt and logs the step.
void validate(const MethodRun& run, const std::vector<size_t>& val, Selection selection, TrainState& s,
              double images_per_s) {
  double score = s.best_score;
  if (!val.empty()) {
    score =
        evaluate(run.model, run.index, run.cache, val, run.c, run.device, selection).score(run.index.task);
    s.val_steps.push_back(s.step);
    s.val_scores.push_back(score);
  }
  const bool better = val.empty() || score > s.best_score;
  if (better) {
    s.best_score = score;
    s.best_step = s.step;
    save_checkpoint(run.best, run.name, run.config, run.model, run.optimizer, s);
  }
  const std::string val_text = val.empty() ? "no val split, the last is kept"
                                           : fmt::format("val {:.4f}{}", score, better ? " (best)" : "");
  append_log(run.control, fmt::format("{} step {}/{} loss {:.4f} {} {:.1f} images/s", run.name, s.step,
                                      run.c.iterations, s.losses.back(), val_text, images_per_s));
}

// After each step: last.pt when due or when a stop was asked for, which then throws Interrupted.
void checkpoint_or_stop(const MethodRun& run, const TrainState& s) {
  const bool stopping = run.control.stop && run.control.stop->after_unit();
  if (stopping || s.step % run.c.checkpoint_every == 0 || s.step == run.c.iterations)
    save_checkpoint(run.last, run.name, run.config, run.model, run.optimizer, s);
  maybe_kill_for_test();
  if (!stopping) return;
  if (!run.control.quiet) std::fprintf(stderr, "\n");
  append_log(run.control, fmt::format("{} interrupted at step {}", run.name, s.step));
  throw Interrupted(fmt::format(
      "interrupted: {} stopped after step {} of {} (saved in {}); run the same command with --resume to "
      "continue",
      run.name, s.step, run.c.iterations, run.last.string()));
}

// Trains from step s.step to the last, validating every eval_every steps.
void train_steps(const MethodRun& run, const std::vector<size_t>& train, const std::vector<size_t>& val,
                 TrainState& s) {
  const BenchConfig& c = run.c;
  const torch::Tensor agents = scored_agents_tensor(run.index, run.device);
  // The released code picks its best checkpoint with the soft attention of training (ptsemseg/trainer.py);
  // the paper variant with the pruning the test uses.
  const Selection val_selection =
      run.model.options().variant == Variant::kReference ? Selection::kSoft : run.model.inference_selection();
  const int64_t images_per_step = static_cast<int64_t>(c.batch) * run.index.num_agents();
  run.model.train();
  Prefetcher batches(run.index, training_plan(train, c.batch, s.step, c.iterations, c.seed),
                     LoadOptions{c.input_width, c.input_height, !run.model.clean_data()}, &run.cache);
  while (std::optional<Batch> b = batches.next()) {
    const auto start = Clock::now();
    const MethodOutput out = run.model.forward(
        b->images.to(run.device),
        {Selection::kSoft, step_seed(c, s.step), self_candidate_at(c, s.step), c.own_dropout});
    const torch::Tensor loss = loss_of(out, b->labels.to(run.device), agents);
    run.optimizer.zero_grad();
    loss.backward();
    set_learning_rate(run.optimizer, learning_rate_at(c, s.step));
    run.optimizer.step();
    s.losses.push_back(loss.item<double>());
    ++s.step;
    const double step_s = seconds_since(start);
    const double images_per_s = static_cast<double>(images_per_step) / step_s;
    if (s.step > 2) {  // the first steps allocate and tune
      s.timed_seconds += step_s;
      s.timed_images += images_per_step;
    }
    if (!run.control.quiet)
      std::fprintf(stderr, "\r%-16s %7lld/%lld  loss %.4f  %.1f images/s   ", run.name.c_str(),
                   static_cast<long long>(s.step), static_cast<long long>(c.iterations), s.losses.back(),
                   images_per_s);
    if (s.step % c.eval_every == 0 || s.step == c.iterations)
      validate(run, val, val_selection, s, images_per_s);
    checkpoint_or_stop(run, s);
  }
  if (!run.control.quiet) std::fprintf(stderr, "\n");
}

// The test figures of the evaluation `e` (mIoU for segmentation, accuracy for 3D shapes; nan for the
// other task's), its selections, and the bandwidth they cost.
void add_test_figures(MethodResult& r, const Evaluation& e, const MethodRun& run) {
  const DatasetIndex& index = run.index;
  r.miou_noisy = e.noisy.mean_iou();
  r.miou_normal = e.normal.mean_iou();
  r.miou_avg = (r.miou_noisy + r.miou_normal) / 2;
  if (index.task == Task::kSegmentation) {
    for (int k = 0; k < e.noisy.classes(); ++k) {
      r.class_iou_noisy.push_back(e.noisy.iou(k));
      r.class_iou_normal.push_back(e.normal.iou(k));
    }
  }
  r.accuracy = e.noisy.accuracy();
  r.accuracy_normal = e.normal.accuracy();
  for (const auto& [kind, m] : e.by_degradation) r.noisy_by_degradation[kind] = figure(m, index.task);
  if (index.task == Task::kSegmentation)
    r.accuracy = r.accuracy_normal = std::nan("");
  else
    r.miou_noisy = r.miou_normal = r.miou_avg = std::nan("");
  r.links = e.selection.links();
  r.links_noisy = e.selection.links_noisy();
  r.links_normal = e.selection.links_normal();
  const int64_t feature_floats = run.model.feature_channels() *
                                 feature_size(run.c.input_height, run.c.output_stride) *
                                 feature_size(run.c.input_width, run.c.output_stride);
  r.mbpf = megabytes_per_frame(r.links, feature_floats, run.model.message_cost(), index.num_agents());
  r.when2com_acc = e.selection.when2com_acc();
  r.grouping_acc = e.selection.grouping_acc();
  r.grouping_chance = e.selection.grouping_chance();
  r.row_spread = e.selection.row_spread();
}

// The training figures: validation scores, convergence, losses and speed.
void add_training_figures(MethodResult& r, const TrainState& s, int64_t iterations) {
  for (size_t k = 0; k < s.val_steps.size(); ++k) r.val_scores.emplace_back(s.val_steps[k], s.val_scores[k]);
  r.val_last_quarter_range = last_quarter_range(s, iterations);
  const size_t tenth = std::max<size_t>(1, s.losses.size() / 10);
  r.first_loss = mean_of(s.losses, 0, tenth);
  r.last_loss = mean_of(s.losses, s.losses.size() - tenth, s.losses.size());
  r.train_images_per_s =
      s.timed_seconds > 0 ? static_cast<double>(s.timed_images) / s.timed_seconds : std::nan("");
  r.train_seconds = s.timed_seconds;
  r.best_step = s.best_step;
}

}  // namespace

std::vector<size_t> scored_frames(const DatasetIndex& index, const BenchConfig& config) {
  const std::vector<size_t> frames = first(index.split_frames(config.test_split), config.test_frames);
  if (frames.empty())
    throw_error(
        "{}: no frames in the {} split to score; --test-split val or train scores another (results.json "
        "and the report name it)",
        index.root.string(), config.test_split);
  return frames;
}

MethodResult train_method(const DatasetIndex& index, const std::string& name, const BenchConfig& run_config,
                          const fs::path& dir, const TrainControl& control) {
  const BenchConfig c = for_case(run_config, index);
  const MethodInfo& info = find_method(name);
  if (info.shapes_only && index.task != Task::kClassification)
    throw_error("--methods: '{}' is for the 3D-shape case only, not {}", name, index.case_name);
  const std::vector<size_t> train = index.split_frames("train");
  const std::vector<size_t> val = first(index.split_frames("val"), c.val_frames);
  const std::vector<size_t> test = scored_frames(index, c);
  if (train.empty()) throw_error("{}: no frames in the train split", index.root.string());

  const torch::Device device = pick_device();
  torch::manual_seed(c.seed);
  const NetworkOptions options = network_options(index, c, info);
  const std::shared_ptr<Method> model = info.make(options);
  model->to(device);
  torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(c.learning_rate));
  // The trainer's folder when its training is finished there: its result.json is written last.
  const std::string trainer = info.trains_as ? info.trains_as(options) : "";
  const bool shared = !trainer.empty() && fs::exists(dir.parent_path() / trainer / "result.json");
  const fs::path trained = shared ? dir.parent_path() / trainer : dir;
  const std::string& trained_name = shared ? trainer : name;
  fs::create_directories(dir);
  ImageCache cache;
  const MethodRun run{index,
                      cache,
                      trained_name,
                      c,
                      control,
                      to_yaml(c) + "case: " + index.case_name + "\n",
                      trained / "last.pt",
                      trained / "best.pt",
                      device,
                      *model,
                      optimizer};
  TrainState s;
  if (shared || (control.resume && fs::exists(run.last)))
    load_checkpoint(run.last, trained_name, run.config, *model, device, &optimizer, &s);
  append_log(control,
             shared ? fmt::format("{}: {}; trained as {} (the same network, loss and validation), "
                                  "tested with its own selection",
                                  name, info.summary, trainer)
                    : fmt::format("{}: {}; from step {} of {}", name, info.summary, s.step, c.iterations));
  if (s.step < c.iterations) train_steps(run, train, val, s);

  load_checkpoint(run.best, trained_name, run.config, *model, device, nullptr, nullptr);
  const Evaluation e =
      evaluate(*model, index, cache, test, c, device, model->inference_selection(), kSelectionSamples);
  write_selections(dir / "selections.json", index, name, e.samples);
  MethodResult r;
  r.method = name;
  if (shared) r.trained_as = trainer;
  add_test_figures(r, e, run);
  // What the links cost: the same checkpoint with every link M weights, and with the ground truth's.
  if (model->selects_links())
    for (auto [diagnostic, selection] :
         {std::pair{&r.soft, Selection::kSoft}, {&r.oracle, Selection::kGiven}}) {
      const Evaluation other = evaluate(*model, index, cache, test, c, device, selection);
      *diagnostic = {figure(other.noisy, index.task), figure(other.normal, index.task),
                     other.selection.links()};
    }
  add_training_figures(r, s, c.iterations);
  append_log(control, fmt::format("{} test: best step {}, {:.1f} training images/s", name, r.best_step,
                                  r.train_images_per_s));
  write_method_result(dir / "result.json", r);
  return r;
}

namespace {

// --methods as names, each checked against the registry and the case.
std::vector<std::string> chosen_methods(const BenchOptions& o, const DatasetIndex& index) {
  if (o.methods == "all") return all_methods(index.task);
  std::vector<std::string> methods;
  std::string name;
  std::istringstream list(o.methods);
  while (std::getline(list, name, ',')) {
    try {
      const MethodInfo& m = find_method(name);
      if (m.shapes_only && index.task != Task::kClassification)
        throw_error("'{}' is for the 3D-shape case only, not {}", name, index.case_name);
    } catch (const Error& e) {
      throw_error("--methods: {}", e.what());
    }
    methods.push_back(name);
  }
  if (methods.empty()) throw_error("--methods: no method named");
  return methods;
}

// Whether --out holds this very run to continue (--resume), after refusing a folder this run may not
// write into: another run, or files of another kind unless --force (and then none of the run's names).
bool check_run_folder(const BenchOptions& o, const std::string& config_text,
                      const std::vector<std::string>& methods) {
  const fs::path config_path = o.out / "config.yaml";
  // --resume on a run that had not started yet (killed before its config was written) starts it.
  const bool fresh = !fs::exists(o.out) || (fs::is_directory(o.out) && fs::is_empty(o.out));
  if (o.resume && !fresh) {
    if (!fs::exists(config_path))
      throw_error("--resume: {} has no config.yaml (not a run folder)", o.out.string());
    if (read_text(config_path) != config_text)
      throw_error("--resume: {} was written by another command or configuration", config_path.string());
    return true;
  }
  if (fresh) return false;
  if (fs::exists(config_path))
    throw_error("--out: {} holds a run already (give --resume to continue it, or a new folder)",
                o.out.string());
  if (!o.force)
    throw_error(
        "--out: {}: not empty and not a MAPSim run (no config.yaml); give a new or empty folder, or "
        "--force to write the run beside what is there",
        o.out.string());
  std::vector<std::string> ours(std::begin(kResultFiles), std::end(kResultFiles));
  ours.push_back(kLogFile);
  ours.insert(ours.end(), methods.begin(), methods.end());
  for (const std::string& name : ours)
    if (fs::exists(o.out / name))
      throw_error("--out: {} exists (--force writes the run beside other files, never over one)",
                  (o.out / name).string());
  return false;
}

}  // namespace

std::vector<MethodResult> run_benchmark(const BenchOptions& o) {
  // Everything that can be refused is checked before the run folder is touched.
  BenchConfig c = resolve_config(o.preset, o.config);
  if (!o.variant.empty()) c.variant = o.variant;
  if (!o.test_split.empty()) c.test_split = o.test_split;
  const DatasetIndex index = read_dataset(o.data);
  if (o.split != index.case_name)
    throw_error("--split {}: {} holds the '{}' case", o.split, o.data.string(), index.case_name);
  scored_frames(index, c);
  const std::vector<std::string> chosen = chosen_methods(o, index);
  // A method that trains as another one of the run goes after it, to test its checkpoint.
  std::vector<std::string> methods = chosen;
  std::stable_partition(methods.begin(), methods.end(), [&](const std::string& name) {
    const MethodInfo& info = find_method(name);
    if (!info.trains_as) return true;
    const std::string trainer = info.trains_as(network_options(index, for_case(c, index), info));
    return std::find(chosen.begin(), chosen.end(), trainer) == chosen.end();
  });
  const std::string header =
      fmt::format("# mapsim bench --data {} --split {} --methods {} --preset {}{}{}{}\n", o.data.string(),
                  o.split, o.methods, o.preset, o.config.empty() ? "" : " --config " + o.config.string(),
                  o.variant.empty() ? "" : " --variant " + o.variant,
                  o.test_split.empty() ? "" : " --test-split " + o.test_split);
  const std::string config_text = header + to_yaml(c);
  const bool continuing = check_run_folder(o, config_text, methods);

  keep_freed_tensors_in_the_heap();
  at::set_num_threads(o.threads > 0 ? o.threads
                                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  ensure_writable_dir(o.out);
  if (!continuing) write_text_atomic(o.out / "config.yaml", config_text);
  const StopRequest stop;
  const TrainControl control{o.resume, o.quiet, o.out / kLogFile, &stop};
  append_log(control, fmt::format("{} on {}, {} thread(s){}", pick_device().is_cuda() ? "CUDA" : "CPU",
                                  o.data.string(), at::get_num_threads(), o.resume ? ", resumed" : ""));
  std::vector<MethodResult> results;
  try {
    for (const std::string& name : methods) {
      if (stop.requested())
        throw Interrupted(
            fmt::format("interrupted before {}; run the same command with --resume to continue", name));
      const fs::path dir = o.out / name;
      if (o.resume && fs::exists(dir / "result.json"))
        results.push_back(read_method_result(dir / "result.json"));
      else
        results.push_back(train_method(index, name, c, dir, control));
    }
  } catch (const c10::Error& e) {
    throw_error("torch: {}", e.what_without_backtrace());
  }
  write_results(o.out, index, c, results);
  return results;
}

}  // namespace mapsim::bench
