#include "mapsim/generator/config.hpp"

#include <fmt/ranges.h>

#include <cmath>
#include <functional>
#include <map>

#include "mapsim/common/config.hpp"
#include "mapsim/generator/cases.hpp"

namespace mapsim {

namespace {

// ci: a small grid city, two edges, three frames each: seconds on two cores.
GenerateConfig ci_preset() {
  GenerateConfig c;
  c.graph = "grid";
  c.grid_nx = 3;
  c.grid_ny = 2;
  c.grid_spacing_m = 80;
  c.max_edges = 2;
  c.width = c.height = 96;
  c.speed_mps = 10;
  c.step_hz = 10;
  c.capture_every = 20;
  c.max_frames_per_edge = 3;
  // shapes: 6 classes x 3 models (2 train, 1 test) at 64 x 64, a few trials per split; too few models
  // to hold some out for validation.
  c.shapes.classes = {"airplane", "bed", "car", "chair", "guitar", "lamp"};
  c.shapes.models_per_class = 3;
  c.shapes.test_fraction = 1.0 / 3;
  c.shapes.val_fraction = 0;
  c.shapes.size = 64;
  c.shapes.train_trials = 6;
  c.shapes.val_trials = c.shapes.test_trials = 3;
  return c;
}

// cpu: every reference edge at 128 x 128, a frame every 10 m (about 1,000 frames): what the benchmark's
// cpu preset trains on in minutes per method on two cores (it downsamples further on loading).
GenerateConfig cpu_preset() {
  GenerateConfig c;
  c.width = c.height = 128;
  c.capture_every = 60;
  // shapes: every class, 12 models each (8 train, 2 val, 2 test) at 64 x 64: a CPU benchmark trains on
  // it in minutes. 2,000 train trials: on 400, CatAll fits the training trials without generalising
  // (docs/results/notes/2026-12-18-resnet18-cpu-grids.md). 300 val and test trials: on 100 a degraded
  // accuracy is a draw of about 300 views, +-2.8 points (docs/results/notes/2026-12-20-shapes-validation.md).
  c.shapes.models_per_class = 12;
  c.shapes.val_fraction = 0.2;
  c.shapes.size = 64;
  c.shapes.train_trials = 2000;
  c.shapes.val_trials = c.shapes.test_trials = 300;
  return c;
}

// paper: every reference edge at the paper's 512 x 512.
GenerateConfig paper_preset() { return GenerateConfig{}; }

const std::map<std::string, std::function<GenerateConfig()>>& presets() {
  static const std::map<std::string, std::function<GenerateConfig()>> registry = {
      {"ci", ci_preset}, {"cpu", cpu_preset}, {"paper", paper_preset}};
  return registry;
}

std::vector<int> integers(ConfigMap& map, const std::string& key, std::vector<int> current) {
  if (!map.has(key)) return current;
  std::vector<double> values;
  map.get(key, values);
  std::vector<int> out;
  for (double v : values) {
    if (v != std::floor(v) || v < 0 || v > 1e6)
      map.fail(key, fmt::format("{} is not a non-negative integer", v));
    out.push_back(static_cast<int>(v));
  }
  return out;
}

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& [name, make] : presets()) names.push_back(name);
  return names;
}

GenerateConfig preset_config(const std::string& name) {
  const auto it = presets().find(name);
  if (it == presets().end())
    throw_error("--preset {}: unknown (known: {})", name, fmt::join(preset_names(), ", "));
  return it->second();
}

namespace {

// A file named in a config is found next to it, wherever the command runs.
void beside_config(std::string& file, const std::filesystem::path& config) {
  if (file.empty() || !std::filesystem::path(file).is_relative()) return;
  // A name the system refuses (too long, ...) stays as written: opening it later names it in an Error.
  std::error_code ec;
  const auto full = std::filesystem::weakly_canonical(config.parent_path() / file, ec);
  file = (ec ? (config.parent_path() / file).lexically_normal() : full).string();
}

void apply_world(GenerateConfig& c, ConfigMap world, const std::filesystem::path& path) {
  world.get("graph", c.graph);
  if (world.has("grid")) {
    std::vector<double> grid;
    world.get("grid", grid);
    // Range-checked before the int casts below (as the grid graph's own 2..100 limit).
    const auto count = [](double n) { return n == std::floor(n) && n >= 2 && n <= 100; };
    if (grid.size() != 3 || !count(grid[0]) || !count(grid[1]))
      world.fail("grid", "expected [NX, NY, SPACING_M] with integer NX and NY in 2..100");
    c.grid_nx = static_cast<int>(grid[0]);
    c.grid_ny = static_cast<int>(grid[1]);
    c.grid_spacing_m = grid[2];
  }
  world.get("scene", c.scene);
  world.get("city_detail", c.city_detail, 1, 8);
  world.finish();
  if (world.has("graph") && c.graph != "reference" && c.graph != "grid") beside_config(c.graph, path);
  if (world.has("scene")) beside_config(c.scene, path);
}

void apply_edges(GenerateConfig& c, ConfigMap edges) {
  edges.get("split", c.edge_split);
  if (c.edge_split != "all" && c.edge_split != "train" && c.edge_split != "val" && c.edge_split != "test")
    edges.fail("split", fmt::format("'{}' is not all, train, val or test", c.edge_split));
  c.edge_indices = integers(edges, "indices", c.edge_indices);
  edges.get("max_count", c.max_edges, 0, 100000);
  edges.finish();
}

void apply_swarm(GenerateConfig& c, ConfigMap swarm) {
  swarm.get("altitude_m", c.altitude_m, 0.5, 10000.0);
  swarm.get("speed_mps", c.speed_mps, 0.01, 1000.0);
  swarm.get("formation_spacing_m", c.formation_spacing_m, 0.0, 1000.0);
  if (swarm.has("agents")) {
    c.agents.clear();
    for (ConfigMap agent : swarm.list_of_maps("agents")) {
      AgentConfig a;
      std::vector<double> offset;
      agent.get("offset_m", offset);
      if (agent.has("offset_m") && offset.size() != 2) agent.fail("offset_m", "expected [ALONG, ACROSS]");
      if (offset.size() == 2) a.along_m = offset[0], a.across_m = offset[1];
      agent.get("yaw_deg", a.yaw_deg, -360.0, 360.0);
      agent.get("yaw_rate_dps", a.yaw_rate_dps, -720.0, 720.0);
      agent.finish();
      c.agents.push_back(a);
    }
  }
  swarm.finish();
}

// camera, sim and render: a few numbers each, read in that order.
void apply_capture(GenerateConfig& c, ConfigMap& root) {
  ConfigMap camera = root.map("camera");
  camera.get("pitch_deg", c.pitch_deg, -90.0, 90.0);
  camera.get("hfov_deg", c.hfov_deg, 1.0, 170.0);
  camera.get("width", c.width, 1, 8192);
  camera.get("height", c.height, 1, 8192);
  camera.finish();
  ConfigMap sim = root.map("sim");
  sim.get("step_hz", c.step_hz, 0.01, 10000.0);
  sim.get("capture_every", c.capture_every, 1, 1000000);
  sim.get("max_frames_per_edge", c.max_frames_per_edge, 0, 999999);
  sim.finish();
  ConfigMap render = root.map("render");
  render.get("supersampling", c.supersampling, 1, 8);
  render.get("shadows", c.shadows);
  render.finish();
}

void apply_shapes(ShapesConfig& s, ConfigMap shapes, const std::filesystem::path& path) {
  shapes.get("source", s.source);
  if (shapes.has("classes")) {
    s.classes.clear();
    shapes.get("classes", s.classes);
  }
  shapes.get("models_per_class", s.models_per_class, 1, 100000);
  shapes.get("test_fraction", s.test_fraction, 0.0, 1.0);
  shapes.get("val_fraction", s.val_fraction, 0.0, 0.9);
  shapes.get("views", s.views, 3, 360);
  shapes.get("elevation_deg", s.elevation_deg, -89.0, 89.0);
  shapes.get("size", s.size, 8, 8192);
  shapes.get("hfov_deg", s.hfov_deg, 1.0, 170.0);
  shapes.get("train_trials", s.train_trials, 0, 10000000);
  shapes.get("val_trials", s.val_trials, 0, 10000000);
  shapes.get("test_trials", s.test_trials, 0, 10000000);
  shapes.finish();
  if (shapes.has("source") && s.source != "cad") beside_config(s.source, path);
}

}  // namespace

void apply_config_file(GenerateConfig& c, const std::filesystem::path& path) {
  ConfigMap root = ConfigMap::load_file(path);
  root.get("seed", c.seed);
  root.get("case", c.case_name);
  apply_world(c, root.map("world"), path);
  apply_edges(c, root.map("edges"));
  apply_swarm(c, root.map("swarm"));
  apply_capture(c, root);
  ConfigMap degradation = root.map("degradation");
  degradation.get("fraction", c.degraded_fraction, 0.0, 1.0);
  if (degradation.has("options")) c.degradation = parse_degradation_mix(degradation);
  degradation.finish();
  apply_shapes(c.shapes, root.map("shapes"), path);
  root.finish();
}

void resolve_config(GenerateConfig& c) {
  // The 3D-shape case flies no swarm; generate_shapes_dataset checks its own section.
  if (case_info(c.case_name).task == Task::kClassification) return;
  const SwarmCase& swarm = swarm_case(c.case_name);
  if (c.agents.empty()) {
    for (AgentConfig a : swarm.formation) {
      a.along_m *= c.formation_spacing_m;
      a.across_m *= c.formation_spacing_m;
      c.agents.push_back(a);
    }
  }
  if (c.agents.size() != swarm.info().cameras.size())
    throw_error("swarm.agents: case {} flies {} drones, the config lists {}", c.case_name,
                swarm.info().cameras.size(), c.agents.size());
  if (c.graph == "grid" && (c.grid_nx < 2 || c.grid_ny < 2))
    throw_error("world.grid: {} x {} intersections, need at least 2 x 2", c.grid_nx, c.grid_ny);
  if (!(c.width >= 1 && c.height >= 1))
    throw_error("camera: {} x {} pixels is not an image size", c.width, c.height);
  if (!(c.step_hz > 0 && c.speed_mps > 0 && c.capture_every >= 1))
    throw_error("sim: step_hz {} and speed_mps {} must be positive, capture_every {} at least 1", c.step_hz,
                c.speed_mps, c.capture_every);
}

nlohmann::json config_to_json(const GenerateConfig& c) {
  nlohmann::json agents = nlohmann::json::array();
  for (const auto& a : c.agents)
    agents.push_back(
        {{"offset_m", {a.along_m, a.across_m}}, {"yaw_deg", a.yaw_deg}, {"yaw_rate_dps", a.yaw_rate_dps}});
  nlohmann::json options = nlohmann::json::array();
  for (size_t i = 0; i < c.degradation.options.size(); ++i)
    options.push_back({{"name", c.degradation.options[i].name},
                       {"severity", c.degradation.options[i].severity},
                       {"weight", c.degradation.weights[i]}});
  return {
      {"seed", c.seed},
      {"case", c.case_name},
      {"world",
       {{"graph", c.graph},
        {"grid", {c.grid_nx, c.grid_ny, c.grid_spacing_m}},
        {"scene", c.scene},
        {"city_detail", c.city_detail}}},
      {"edges", {{"split", c.edge_split}, {"indices", c.edge_indices}, {"max_count", c.max_edges}}},
      {"swarm",
       {{"altitude_m", c.altitude_m},
        {"speed_mps", c.speed_mps},
        {"formation_spacing_m", c.formation_spacing_m},
        {"agents", agents}}},
      {"camera",
       {{"pitch_deg", c.pitch_deg}, {"hfov_deg", c.hfov_deg}, {"width", c.width}, {"height", c.height}}},
      {"sim",
       {{"step_hz", c.step_hz},
        {"capture_every", c.capture_every},
        {"max_frames_per_edge", c.max_frames_per_edge}}},
      {"render", {{"supersampling", c.supersampling}, {"shadows", c.shadows}}},
      {"degradation", {{"fraction", c.degraded_fraction}, {"options", options}}},
      {"shapes",
       {{"source", c.shapes.source},
        {"classes", c.shapes.classes},
        {"models_per_class", c.shapes.models_per_class},
        {"test_fraction", c.shapes.test_fraction},
        {"val_fraction", c.shapes.val_fraction},
        {"views", c.shapes.views},
        {"elevation_deg", c.shapes.elevation_deg},
        {"size", c.shapes.size},
        {"hfov_deg", c.shapes.hfov_deg},
        {"train_trials", c.shapes.train_trials},
        {"val_trials", c.shapes.val_trials},
        {"test_trials", c.shapes.test_trials}}},
  };
}

}  // namespace mapsim
