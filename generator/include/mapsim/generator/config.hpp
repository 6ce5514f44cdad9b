#pragma once
// What `mapsim generate` makes: the world, the edges flown, the swarm, its cameras, the simulation clock
// and the renderer's options. Defaults are written here; presets (ci, cpu, paper) change some of them, a
// YAML file (docs/dataset-format.md) overrides them key by key. Lengths in metres, angles in degrees,
// rates per second.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mapsim/common/math.hpp"
#include "mapsim/generator/degradation.hpp"

namespace mapsim {

// One drone of the swarm. The formation frame moves along the edge: `along` forward, `across` to the left.
struct AgentConfig {
  double along_m = 0;
  double across_m = 0;
  double yaw_deg = 0;       // heading relative to the edge direction at t = 0
  double yaw_rate_dps = 0;  // the camera sweeps at this rate, counter-clockwise seen from above
};

// The 3D-shape case (SPEC section 6): the MVCNN rig around each model, and trials of 3 triplets.
struct ShapesConfig {
  std::string source = "cad";        // "cad" (the procedural library) or a ModelNet40 folder
  std::vector<std::string> classes;  // empty: all 40
  int models_per_class = 100;        // cad source: models made per class (train + test), as the paper's
  double test_fraction = 0.2;        // cad source: the last models of a class are test
  // The last round(val_fraction * n) of a class's n train models are val models: validation (the best
  // checkpoint, the convergence check) then scores models that training never saw. 0: val trials draw
  // from the train models.
  double val_fraction = 0.1;
  int views = 12;  // cameras every 360/views degrees around the up axis
  double elevation_deg = 30;
  int size = 224;        // square images
  double hfov_deg = 50;  // wide enough for the unit sphere at the rig's distance
  int train_trials = 8000, val_trials = 1000, test_trials = 2000;
};

struct GenerateConfig {
  uint64_t seed = 2019;             // seeds the procedural city
  std::string case_name = "mrmps";  // srms, mrms or mrmps (SPEC section 6): agent names and formation

  // World: the road graph flown, and the scene rendered (empty: the procedural city around the graph).
  std::string graph = "reference";  // "reference", "grid" or a road graph JSON file
  int grid_nx = 3, grid_ny = 2;
  double grid_spacing_m = 80;
  std::string scene;
  int city_detail = 1;

  // Edges flown: those of `edge_split` ("all", "train", "val", "test"), or the graph indices listed,
  // then the first `max_edges` of them (0 = no limit).
  std::string edge_split = "all";
  std::vector<int> edge_indices;
  int max_edges = 0;

  // Swarm. Empty `agents`: the case's formation scaled by `formation_spacing_m`, its yaw rates.
  double altitude_m = 40;
  double speed_mps = 5;
  double formation_spacing_m = 10;
  std::vector<AgentConfig> agents;

  // Cameras (one per drone, looking forward, pitched down).
  double pitch_deg = 45;
  double hfov_deg = 90;
  int width = 512, height = 512;

  // Clock: the simulation steps at `step_hz`; a frame is captured every `capture_every` steps.
  double step_hz = 30;
  int capture_every = 30;
  int max_frames_per_edge = 0;  // 0 = the whole edge

  int supersampling = 1;
  bool shadows = true;

  // Which images are degraded (SPEC section 7), and how. srms: `degraded_fraction` of the target's
  // frames; mrms and mrmps: each agent with this probability, at most half of the swarm per frame (every
  // degraded agent needs a clean supporter); shapes: one view per triplet, always.
  double degraded_fraction = 0.5;
  DegradationMix degradation = {{{"gaussian_noise", 1.0}, {"occlusion", 1.0}}, {1.0, 1.0}};

  ShapesConfig shapes;
};

// The presets by name ("ci", "cpu", "paper"); throws mapsim::Error listing them for another name.
GenerateConfig preset_config(const std::string& name);
std::vector<std::string> preset_names();

// Overrides `config` with the keys of a YAML file; throws naming the file and key for an unknown key,
// a wrong type or a value out of range.
void apply_config_file(GenerateConfig& config, const std::filesystem::path& path);

// Fills the case's default formation when `agents` is empty; throws for a config that cannot be flown
// (an unknown case, a formation of the wrong size, a capture rate the clock cannot give).
void resolve_config(GenerateConfig& config);

// The resolved config as written into meta.json (every key, the same names as the YAML file).
nlohmann::json config_to_json(const GenerateConfig& config);

}  // namespace mapsim
