#include "mapsim/common/config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mapsim/benchmark/bench.hpp"

namespace mapsim::bench {

std::map<std::string, CaseSettings> default_case_settings() {
  std::map<std::string, CaseSettings> cases;
  for (const CaseInfo& info : all_cases())
    if (info.query_size > 0) cases[info.name].query_size = info.query_size;
  return cases;
}

BenchConfig for_case(const BenchConfig& config, const DatasetIndex& index) {
  BenchConfig c = config;
  const auto it = config.cases.find(index.case_name);
  if (it == config.cases.end()) return c;
  const CaseSettings& s = it->second;
  if (s.input_size) c.input_width = c.input_height = *s.input_size;
  if (s.batch) c.batch = *s.batch;
  if (s.iterations) c.iterations = *s.iterations;
  if (s.output_stride) c.output_stride = *s.output_stride;
  if (s.query_size) c.query_size = *s.query_size;
  if (s.self_warmup) c.self_warmup = *s.self_warmup;
  if (s.own_dropout) c.own_dropout = *s.own_dropout;
  if (s.key_query_width) c.key_query_width = *s.key_query_width;
  return c;
}

BenchConfig preset_config(const std::string& name) {
  BenchConfig c;
  if (name == "smoke") {  // seconds per method: only that every part runs
    c.input_width = c.input_height = 32;
    c.width = 0.125;
    c.iterations = 4;
    c.eval_every = 2;
    c.checkpoint_every = 2;
    c.val_frames = 4;
    c.test_frames = 8;
    c.query_size = 8;
    c.key_size = 16;  // a point of the query-size sweep (K = 16), as cpu's and paper's (Q, K) are of theirs
  } else if (name == "cpu") {  // one seed of the whole grid (scripts/reproduce.sh) on 2 cores in an hour
    // A six-layer ConvNet at 64 x 64 instead of ResNet18 (docs/benchmark.md, "Presets"): its 16 x 16
    // grid is the paper's, and a method trains in about a minute and a half on one core.
    c.backbone = "convnet";
    c.input_width = c.input_height = 64;
    c.width = 0.125;  // 32 channels
    // A 16 x 16 feature grid, the paper's at 512 x 512, for the encoder and the key/query trunk (4 x 4
    // after its convs, as the paper's): at stride 16 (1 x 1) M was flatter and MRMS's selection worse
    // (docs/results/notes/2026-12-21-key-query-stride.md).
    c.output_stride = 4;
    c.batch = 2;
    c.iterations = 3000;  // at 2,000 MRMS's handshake did not form (2026-12-21-hour-levers.md)
    c.learning_rate = 1e-3;
    c.lr_schedule = "cosine";  // the last quarter's validation scores settle (the convergence check)
    c.eval_every = 250;
    c.checkpoint_every = 250;
    c.val_frames = 0;   // the whole validation split chooses the best checkpoint
    c.eval_batch = 16;  // a validation plus a test of MRMS in 0.86 of the time at 4
    c.key_size = 256;
    // Measured on the grid's data (docs/results/notes/2026-12-18-own-dropout.md): without the own-feature
    // dropout no handshake matches; with it MRMS matches best with no warm-up and SRMS only with one,
    // a quarter of the steps: it scored higher on validation than half in 6 of 6 seeds
    // (2026-12-21-srms-warmup.md).
    c.own_dropout = 0.5;
    c.cases["srms"].self_warmup = 0.25;
    // MRMS and the 3D shapes at a quarter: When2com's validation higher in 2 of 3 seeds in both, MRMS's
    // normal agents' links 0.4 instead of 0.6 to 0.9 (2026-12-22-mrms-own-dropout.md).
    c.cases["mrms"].own_dropout = 0.25;
    c.cases["shapes"].own_dropout = 0.25;
    c.cases["shapes"].output_stride = 16;  // a 3 x 3 grid: at 16 x 16 the degraded views lost their object
    // 72 views a step: at 18 the held-out validation still rose through the last quarter, and batch 8
    // scored 6 to 8 points higher (docs/results/notes/2026-12-20-shapes-validation.md).
    c.cases["shapes"].batch = 8;
    c.cases["shapes"].iterations = 3000;
    // Its key/query trunk runs at the encoder's stride and cost as much: at 16 channels the selection
    // methods trained 1.25x faster and the handshake still formed (2026-12-21-hour-levers.md).
    c.cases["shapes"].key_query_width = 0.0625;
    // The 64 x 64 views area-averaged to 48 x 48 (a 3 x 3 grid): the accuracy of TarMac and When2com
    // held and TarMac trained in 0.57 of the time (docs/results/notes/2026-12-20-shapes-table-batch8.md).
    c.cases["shapes"].input_size = 48;
  } else if (name == "paper") {  // SPEC section 9
    c.input_width = c.input_height = 512;
    c.cases["shapes"].input_size = 224;  // the paper dataset's own
    c.width = 1.0;
    c.batch = 2;
    c.iterations = 200000;
    c.learning_rate = 1e-5;
    c.eval_every = 5000;
    c.checkpoint_every = 1000;
    c.key_size = 1024;
  } else {
    throw_error("--preset: '{}' is not smoke, cpu or paper", name);
  }
  return c;
}

namespace {

// A key that is absent keeps `value` unset.
template <typename T>
void get_optional(ConfigMap& m, const char* key, std::optional<T>& value, T lo, T hi) {
  T v = value.value_or(lo);
  m.get(key, v, lo, hi);
  if (m.has(key)) value = v;
}

// Throws unless `value` is an output stride that the backbone offers, or 0 where `zero_allowed`.
void check_stride(const fs::path& path, const std::string& key, int value, bool zero_allowed,
                  const std::string& backbone) {
  // ResNet18 dilates its last two stages at most; the ConvNet strides as many of its layers as asked.
  const std::vector<int> strides =
      backbone == "resnet18" ? std::vector<int>{8, 16, 32} : std::vector<int>{4, 8, 16, 32};
  if ((zero_allowed && value == 0) || std::find(strides.begin(), strides.end(), value) != strides.end())
    return;
  throw_error("{}: {}: {} is not {}{} (backbone {})", path.string(), key, value, zero_allowed ? "0, " : "",
              fmt::join(strides, ", "), backbone);
}

// The file's `cases` section: per known case, its own settings over the preset's.
void apply_cases(BenchConfig& c, ConfigMap cases, const fs::path& path) {
  for (const CaseInfo& info : all_cases()) {
    if (!cases.has(info.name)) {
      cases.raw(info.name);  // a known key of the section, for the message of an unknown one
      continue;
    }
    ConfigMap e = cases.map(info.name);
    CaseSettings& s = c.cases[info.name];
    get_optional(e, "input_size", s.input_size, 32, 4096);
    get_optional(e, "batch", s.batch, 1, 1024);
    get_optional(e, "iterations", s.iterations, int64_t{1}, int64_t{100000000});
    get_optional(e, "output_stride", s.output_stride, 4, 32);
    if (s.output_stride)
      check_stride(path, "cases." + info.name + ".output_stride", *s.output_stride, false, c.backbone);
    get_optional(e, "query_size", s.query_size, int64_t{1}, int64_t{65536});
    get_optional(e, "self_warmup", s.self_warmup, 0.0, 0.99);
    get_optional(e, "own_dropout", s.own_dropout, 0.0, 0.99);
    get_optional(e, "key_query_width", s.key_query_width, 0.0, 4.0);
    e.finish();
  }
  cases.finish();
}

}  // namespace

void apply_config_file(BenchConfig& c, const fs::path& path) {
  ConfigMap m = ConfigMap::load_file(path);
  for (const MovedCaseKey& moved : kMovedCaseKeys)
    if (m.has(moved.old_key))
      m.fail(moved.old_key, fmt::format("now cases.{}.{} (a case's own settings are in the cases section)",
                                        moved.case_name, moved.key));
  // A key whose value is one of two names.
  const auto get_either = [&](const char* key, std::string& value, const char* a, const char* b) {
    m.get(key, value);
    if (value != a && value != b)
      throw_error("{}: {}: '{}' is not {} or {}", path.string(), key, value, a, b);
  };
  m.get("input_width", c.input_width, 32, 4096);
  m.get("input_height", c.input_height, 32, 4096);
  get_either("backbone", c.backbone, "resnet18", "convnet");
  m.get("width", c.width, 0.01, 4.0);
  m.get("output_stride", c.output_stride, 4, 32);
  check_stride(path, "output_stride", c.output_stride, false, c.backbone);
  m.get("key_query_stride", c.key_query_stride, 0, 32);
  check_stride(path, "key_query_stride", c.key_query_stride, true, c.backbone);
  m.get("key_query_width", c.key_query_width, 0.0, 4.0);
  m.get("batch", c.batch, 1, 1024);
  m.get("iterations", c.iterations, int64_t{1}, int64_t{100000000});
  m.get("learning_rate", c.learning_rate, 1e-9, 1.0);
  get_either("lr_schedule", c.lr_schedule, "constant", "cosine");
  m.get("seed", c.seed);
  m.get("eval_every", c.eval_every, int64_t{1}, int64_t{100000000});
  m.get("checkpoint_every", c.checkpoint_every, int64_t{1}, int64_t{100000000});
  m.get("val_frames", c.val_frames, int64_t{0}, int64_t{100000000});
  m.get("test_frames", c.test_frames, int64_t{0}, int64_t{100000000});
  m.get("eval_batch", c.eval_batch, 1, 1024);
  m.get("query_size", c.query_size, int64_t{1}, int64_t{65536});
  m.get("key_size", c.key_size, int64_t{1}, int64_t{65536});
  m.get("delta", c.delta, 0.0, 1.0);
  m.get("self_warmup", c.self_warmup, 0.0, 0.99);
  m.get("own_dropout", c.own_dropout, 0.0, 0.99);
  get_either("variant", c.variant, "paper", "reference");
  m.get("test_split", c.test_split);
  if (c.test_split != "test" && c.test_split != "val" && c.test_split != "train")
    throw_error("{}: test_split: '{}' is not test, val or train", path.string(), c.test_split);
  apply_cases(c, m.map("cases"), path);
  m.finish();
}

bool self_candidate_at(const BenchConfig& c, int64_t step) {
  return static_cast<double>(step) >= c.self_warmup * static_cast<double>(c.iterations);
}

double learning_rate_at(const BenchConfig& c, int64_t step) {
  if (c.lr_schedule == "constant") return c.learning_rate;
  const double t = static_cast<double>(step) / static_cast<double>(std::max<int64_t>(1, c.iterations - 1));
  return c.learning_rate * 0.5 * (1 + std::cos(M_PI * std::min(1.0, t)));
}

int resolved_key_query_stride(const BenchConfig& c) {
  return c.key_query_stride == 0 ? c.output_stride : c.key_query_stride;
}

double resolved_key_query_width(const BenchConfig& c) {
  return c.key_query_width == 0 ? c.width : c.key_query_width;
}

BenchConfig resolve_config(const std::string& preset, const fs::path& path) {
  BenchConfig c = preset_config(preset);
  if (!path.empty()) apply_config_file(c, path);
  return c;
}

std::string to_yaml(const BenchConfig& c) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "input_width" << YAML::Value << c.input_width;
  out << YAML::Key << "input_height" << YAML::Value << c.input_height;
  out << YAML::Key << "backbone" << YAML::Value << c.backbone;
  out << YAML::Key << "width" << YAML::Value << c.width;
  out << YAML::Key << "output_stride" << YAML::Value << c.output_stride;
  out << YAML::Key << "key_query_stride" << YAML::Value << c.key_query_stride;
  out << YAML::Key << "key_query_width" << YAML::Value << c.key_query_width;
  out << YAML::Key << "batch" << YAML::Value << c.batch;
  out << YAML::Key << "iterations" << YAML::Value << c.iterations;
  out << YAML::Key << "learning_rate" << YAML::Value << c.learning_rate;
  out << YAML::Key << "lr_schedule" << YAML::Value << c.lr_schedule;
  out << YAML::Key << "seed" << YAML::Value << c.seed;
  out << YAML::Key << "eval_every" << YAML::Value << c.eval_every;
  out << YAML::Key << "checkpoint_every" << YAML::Value << c.checkpoint_every;
  out << YAML::Key << "val_frames" << YAML::Value << c.val_frames;
  out << YAML::Key << "test_frames" << YAML::Value << c.test_frames;
  out << YAML::Key << "eval_batch" << YAML::Value << c.eval_batch;
  out << YAML::Key << "query_size" << YAML::Value << c.query_size;
  out << YAML::Key << "key_size" << YAML::Value << c.key_size;
  out << YAML::Key << "delta" << YAML::Value << c.delta;
  out << YAML::Key << "self_warmup" << YAML::Value << c.self_warmup;
  out << YAML::Key << "own_dropout" << YAML::Value << c.own_dropout;
  out << YAML::Key << "variant" << YAML::Value << c.variant;
  out << YAML::Key << "test_split" << YAML::Value << c.test_split;
  out << YAML::Key << "cases" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, s] : c.cases) {
    out << YAML::Key << name << YAML::Value << YAML::BeginMap;
    if (s.input_size) out << YAML::Key << "input_size" << YAML::Value << *s.input_size;
    if (s.batch) out << YAML::Key << "batch" << YAML::Value << *s.batch;
    if (s.iterations) out << YAML::Key << "iterations" << YAML::Value << *s.iterations;
    if (s.output_stride) out << YAML::Key << "output_stride" << YAML::Value << *s.output_stride;
    if (s.query_size) out << YAML::Key << "query_size" << YAML::Value << *s.query_size;
    if (s.self_warmup) out << YAML::Key << "self_warmup" << YAML::Value << *s.self_warmup;
    if (s.own_dropout) out << YAML::Key << "own_dropout" << YAML::Value << *s.own_dropout;
    if (s.key_query_width) out << YAML::Key << "key_query_width" << YAML::Value << *s.key_query_width;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace mapsim::bench
