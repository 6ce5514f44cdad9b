#include "mapsim/common/config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mapsim/benchmark/bench.hpp"

namespace mapsim::bench {

BenchConfig for_case(const BenchConfig& config, const DatasetIndex& index) {
  BenchConfig c = config;
  if (index.task == Task::kClassification) {
    c.input_width = c.input_height = c.shapes_input_size;
    c.iterations = c.shapes_iterations;
    if (c.shapes_output_stride > 0) c.output_stride = c.shapes_output_stride;
  } else if (index.case_name == "mrms" && c.mrms_iterations > 0) {
    c.iterations = c.mrms_iterations;
  } else if (index.case_name == "srms") {
    c.self_warmup = c.srms_self_warmup;
  }
  return c;
}

BenchConfig preset_config(const std::string& name) {
  BenchConfig c;
  if (name == "smoke") {  // seconds per method: only that every part runs
    c.input_width = c.input_height = c.shapes_input_size = 32;
    c.width = 0.125;
    c.iterations = c.shapes_iterations = 4;
    c.eval_every = 2;
    c.checkpoint_every = 2;
    c.val_frames = 4;
    c.test_frames = 8;
    c.query_size = c.srms_query_size = 8;
    c.key_size = 16;  // a point of the query-size sweep (K = 16), as cpu's and paper's (Q, K) are of theirs
  } else if (name == "cpu") {  // one seed of the whole grid (scripts/reproduce.sh) on 2 cores in an hour
    // A six-layer ConvNet at 64 x 64 instead of ResNet18 (docs/benchmark.md, "Presets"): its 16 x 16
    // grid is the paper's, and a method trains in about a minute and a half on one core.
    c.backbone = "convnet";
    c.input_width = c.input_height = c.shapes_input_size = 64;
    c.width = 0.125;          // 32 channels
    c.output_stride = 4;      // a 16 x 16 feature grid, the paper's at 512 x 512
    c.key_query_stride = 16;  // 4 x 4 before the key/query convs, one descriptor (1 x 1) after them
    c.batch = 2;
    c.iterations = 3000;
    c.learning_rate = 1e-3;
    c.lr_schedule = "cosine";  // the last quarter's validation scores settle (the convergence check)
    c.eval_every = 250;
    c.checkpoint_every = 250;
    c.val_frames = 0;  // the whole validation split chooses the best checkpoint
    c.key_size = 256;
    // Measured on the grid's data (docs/results/notes/2026-12-18-own-dropout.md): without the own-feature
    // dropout no handshake matches; with it MRMS matches best with no warm-up and SRMS only with one.
    c.own_dropout = 0.5;
    c.srms_self_warmup = 0.5;
    c.shapes_output_stride = 16;  // a 4 x 4 grid: at 16 x 16 the degraded views lost their object
    c.shapes_iterations = 6000;   // steps at that stride cost a third of a segmentation step
  } else if (name == "paper") {   // SPEC section 9
    c.input_width = c.input_height = 512;
    c.shapes_input_size = 224;  // the paper dataset's own
    c.width = 1.0;
    c.batch = 2;
    c.iterations = c.shapes_iterations = 200000;
    c.learning_rate = 1e-5;
    c.eval_every = 5000;
    c.checkpoint_every = 1000;
    c.key_size = 1024;
  } else {
    throw_error("--preset: '{}' is not smoke, cpu or paper", name);
  }
  return c;
}

void apply_config_file(BenchConfig& c, const fs::path& path) {
  ConfigMap m = ConfigMap::load_file(path);
  // A key whose value is one of two names.
  const auto get_either = [&](const char* key, std::string& value, const char* a, const char* b) {
    m.get(key, value);
    if (value != a && value != b)
      throw_error("{}: {}: '{}' is not {} or {}", path.string(), key, value, a, b);
  };
  m.get("input_width", c.input_width, 32, 4096);
  m.get("input_height", c.input_height, 32, 4096);
  m.get("shapes_input_size", c.shapes_input_size, 32, 4096);
  get_either("backbone", c.backbone, "resnet18", "convnet");
  m.get("width", c.width, 0.01, 4.0);
  // ResNet18 dilates its last two stages at most; the ConvNet strides as many of its layers as asked.
  const std::vector<int> strides =
      c.backbone == "resnet18" ? std::vector<int>{8, 16, 32} : std::vector<int>{4, 8, 16, 32};
  const auto check_stride = [&](const char* key, int value, bool zero_allowed) {
    if ((zero_allowed && value == 0) || std::find(strides.begin(), strides.end(), value) != strides.end())
      return;
    throw_error("{}: {}: {} is not {}{} (backbone {})", path.string(), key, value, zero_allowed ? "0, " : "",
                fmt::join(strides, ", "), c.backbone);
  };
  m.get("output_stride", c.output_stride, 4, 32);
  check_stride("output_stride", c.output_stride, false);
  m.get("shapes_output_stride", c.shapes_output_stride, 0, 32);
  check_stride("shapes_output_stride", c.shapes_output_stride, true);
  m.get("key_query_stride", c.key_query_stride, 0, 32);
  check_stride("key_query_stride", c.key_query_stride, true);
  m.get("batch", c.batch, 1, 1024);
  m.get("iterations", c.iterations, int64_t{1}, int64_t{100000000});
  m.get("shapes_iterations", c.shapes_iterations, int64_t{1}, int64_t{100000000});
  m.get("mrms_iterations", c.mrms_iterations, int64_t{0}, int64_t{100000000});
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
  m.get("srms_query_size", c.srms_query_size, int64_t{1}, int64_t{65536});
  m.get("delta", c.delta, 0.0, 1.0);
  m.get("self_warmup", c.self_warmup, 0.0, 0.99);
  m.get("srms_self_warmup", c.srms_self_warmup, 0.0, 0.99);
  m.get("own_dropout", c.own_dropout, 0.0, 0.99);
  get_either("variant", c.variant, "paper", "reference");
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
  out << YAML::Key << "shapes_input_size" << YAML::Value << c.shapes_input_size;
  out << YAML::Key << "backbone" << YAML::Value << c.backbone;
  out << YAML::Key << "width" << YAML::Value << c.width;
  out << YAML::Key << "output_stride" << YAML::Value << c.output_stride;
  out << YAML::Key << "shapes_output_stride" << YAML::Value << c.shapes_output_stride;
  out << YAML::Key << "key_query_stride" << YAML::Value << c.key_query_stride;
  out << YAML::Key << "batch" << YAML::Value << c.batch;
  out << YAML::Key << "iterations" << YAML::Value << c.iterations;
  out << YAML::Key << "shapes_iterations" << YAML::Value << c.shapes_iterations;
  out << YAML::Key << "mrms_iterations" << YAML::Value << c.mrms_iterations;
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
  out << YAML::Key << "srms_query_size" << YAML::Value << c.srms_query_size;
  out << YAML::Key << "delta" << YAML::Value << c.delta;
  out << YAML::Key << "self_warmup" << YAML::Value << c.self_warmup;
  out << YAML::Key << "srms_self_warmup" << YAML::Value << c.srms_self_warmup;
  out << YAML::Key << "own_dropout" << YAML::Value << c.own_dropout;
  out << YAML::Key << "variant" << YAML::Value << c.variant;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace mapsim::bench
