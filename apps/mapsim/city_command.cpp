// mapsim city: builds the procedural city around a road graph and writes it as a labelled mesh.
#include <sys/resource.h>

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "mapsim/common/clock.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/renderer/mesh_writer.hpp"
#include "mapsim/scenes/city.hpp"
#include "run_cli.hpp"

namespace mapsim::cli {

namespace {

struct CityFlags {
  std::string graph;         // empty: the reference graph
  std::vector<double> grid;  // nx, ny, spacing
  uint64_t seed = CityOptions{}.seed;
  std::string out;
  bool stats = false;
};

void run_city(const CityFlags& f) {
  check_can_create_dir(
      std::filesystem::path(f.out).parent_path().empty() ? "." : std::filesystem::path(f.out).parent_path());
  if (!f.graph.empty() && !f.grid.empty()) throw_error("--graph and --grid: give one of them");
  RoadGraph graph;
  if (!f.grid.empty()) {
    if (f.grid.size() != 3) throw_error("--grid: expected NX,NY,SPACING_M, got {} value(s)", f.grid.size());
    graph = grid_road_graph(static_cast<int>(f.grid[0]), static_cast<int>(f.grid[1]), f.grid[2]);
  } else {
    graph = f.graph.empty() ? reference_road_graph() : load_road_graph(f.graph);
  }
  const auto start = Clock::now();
  Scene scene;
  CityOptions options;
  options.seed = f.seed;
  const CityStats stats = add_city(scene, graph, options);
  const double build_s = seconds_since(start);
  write_scene_mesh(f.out, scene);
  const double total_s = seconds_since(start);
  if (f.stats) {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf(
        "city: %zu edges, %zu objects (%zu buildings, %zu vehicles, %zu people, %zu trees, %zu poles)\n",
        graph.edges.size(), stats.objects, stats.buildings, stats.vehicles, stats.people, stats.trees,
        stats.poles);
    std::printf("city: %zu triangles, built in %.3f s, written in %.3f s, peak memory %.1f MiB\n",
                scene.triangle_count(), build_s, total_s - build_s, usage.ru_maxrss / 1024.0);
  }
  std::printf("wrote %s\n", f.out.c_str());
}

}  // namespace

void add_city_command(CLI::App& app) {
  auto flags = std::make_shared<CityFlags>();
  CLI::App* cmd = app.add_subcommand(
      "city", "Build the procedural city around a road graph and write it as a labelled mesh");
  cmd->add_option("--graph", flags->graph, "Road graph JSON (default: the reference AirSim-MAP graph)");
  cmd->add_option("--grid", flags->grid, "Use a grid graph instead: NX,NY,SPACING_M")->delimiter(',');
  cmd->add_option("--seed", flags->seed, "Seed; the same seed gives the same city")->capture_default_str();
  cmd->add_option("--out", flags->out, "Output mesh: .glb (glTF, +y up, textured) or .obj (z up)")
      ->required();
  cmd->add_flag("--stats", flags->stats, "Print object and triangle counts, seconds and peak memory");
  set_examples(cmd, {"mapsim city --out city.glb --stats"});
  cmd->callback([flags] { run_city(*flags); });
}

}  // namespace mapsim::cli
