#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include <charconv>
#include <cmath>
#include <functional>
#include <set>

#include "layout.hpp"
#include "mapsim/common/clock.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/common/labels.hpp"
#include "mapsim/generator/airsim_images.hpp"
#include "mapsim/generator/cases.hpp"
#include "mapsim/generator/dataset.hpp"
#include "mapsim/generator/flight.hpp"
#include "mapsim/generator/overlap.hpp"
#include "mapsim/generator/shapes.hpp"
#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/city.hpp"
#include "mapsim/scenes/scene_file.hpp"
#include "mapsim/version.hpp"
#include "output_folder.hpp"
#include "progress.hpp"
#include "random.hpp"
#include "ranks.hpp"

namespace mapsim {

namespace {

struct Unit {
  size_t edge = 0;  // into the selected edges
  int frame = 0;
};

RoadGraph load_graph(const GenerateConfig& c) {
  if (c.graph == "reference") return reference_road_graph();
  if (c.graph == "grid") return grid_road_graph(c.grid_nx, c.grid_ny, c.grid_spacing_m);
  return load_road_graph(c.graph);
}

std::vector<RoadEdge> select_edges(const RoadGraph& graph, const GenerateConfig& c) {
  std::vector<RoadEdge> candidates;
  for (int index : c.edge_indices) {
    if (index >= static_cast<int>(graph.edges.size()))
      throw_error("edges.indices: {} is not an edge of the graph (0..{})", index, graph.edges.size() - 1);
    candidates.push_back(graph.edges[static_cast<size_t>(index)]);
  }
  if (c.edge_indices.empty()) candidates = graph.edges;
  std::vector<RoadEdge> edges;
  for (const RoadEdge& e : candidates)
    if (c.edge_split == "all" || e.split == c.edge_split) edges.push_back(e);
  if (c.max_edges > 0 && edges.size() > static_cast<size_t>(c.max_edges))
    edges.resize(static_cast<size_t>(c.max_edges));
  if (edges.empty()) throw_error("edges: no edge of the graph is selected (split {})", c.edge_split);
  std::set<std::string> folders;
  for (const RoadEdge& e : edges)
    if (!folders.insert(e.folder).second)
      throw_error("edges: two selected edges share the folder name {}", e.folder);
  return edges;
}

Scene build_scene(const GenerateConfig& c, const RoadGraph& graph) {
  if (!c.scene.empty()) return load_scene(c.scene);
  Scene scene;
  CityOptions options;
  options.seed = c.seed;
  options.detail = c.city_detail;
  add_city(scene, graph, options);
  return scene;
}

nlohmann::json make_meta(const GenerateConfig& c, const SwarmCase& swarm, const Intrinsics& intrinsics,
                         const std::vector<RoadEdge>& edges, size_t units, const DatasetLayout& layout) {
  nlohmann::json classes = nlohmann::json::array(), agents = nlohmann::json::array(),
                 edge_list = nlohmann::json::array();
  for (int id = 0; id < kNumClasses; ++id) {
    const Rgb8& colour = kClassPalette[static_cast<size_t>(id)];
    classes.push_back({{"id", id}, {"name", kClassNames[static_cast<size_t>(id)]}, {"color", colour}});
  }
  for (size_t a = 0; a < swarm.info().cameras.size(); ++a)
    agents.push_back({{"index", a}, {"name", swarm.info().cameras[a]}});
  for (const RoadEdge& e : edges)
    edge_list.push_back({{"index", e.index},
                         {"folder", e.folder},
                         {"split", e.split},
                         {"region", region_name(e.region)},
                         {"from", {e.from.x(), e.from.y()}},
                         {"to", {e.to.x(), e.to.y()}},
                         {"length_m", e.length_m},
                         {"frames", frames_on_edge(e, c)}});
  return {
      {"format", kDatasetFormat},
      {"version", MAPSIM_VERSION},
      {"case", c.case_name},
      {"agents", agents},
      {"classes", classes},
      {"image_size", {{"width", intrinsics.width}, {"height", intrinsics.height}}},
      {"K", rows(intrinsics.K())},
      {"conventions",
       {{"world", "metres, right-handed, z up (x east, y north), ground z = 0"},
        {"body", "x forward, y left, z up"},
        {"camera", "OpenCV: x right, y down, z forward; pixel centres at integer + 0.5"},
        {"pose", "world_from_camera, 4 x 4, rows"},
        {"depth", "planar (camera z), float32 metres, +inf where nothing is hit"},
        {"airsim_pose",
         "timestamp (ns of simulated time since the edge's start), x, y, z, qx, qy, qz, qw of "
         "world_from_camera in these world and camera frames"}}},
      {"seed", c.seed},
      {"config", config_to_json(c)},
      {"edges", edge_list},
      {"frames", units},
      {"airsim_roots",
       {layout.airsim_root(DatasetLayout::Root::kClean), layout.airsim_root(DatasetLayout::Root::kNoise)}},
  };
}

std::string pose_text(const CapturedFrame& capture, const Pose& world_from_camera) {
  Eigen::Quaterniond q(world_from_camera.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one of the two equal quaternions, always the same
  const Vec3d t = world_from_camera.translation();
  const auto timestamp_ns = static_cast<int64_t>(std::llround(capture.time_s * 1e9));
  return fmt::format("{}\n{}\n{}\n{}\n{}\n{}\n{}\n{}\n", timestamp_ns, t.x(), t.y(), t.z(), q.x(), q.y(),
                     q.z(), q.w());
}

struct UnitContext {
  fs::path out;
  DatasetLayout layout;
  const SwarmCase* swarm = nullptr;
  const GenerateConfig* config = nullptr;
  const Renderer* renderer = nullptr;
  Intrinsics intrinsics;
  RenderOptions render_options;
};

// The random streams of a unit, each a function of (seed, unit) only: the plan, and one per agent for
// its degradation.
constexpr uint64_t kPlanStream = 0;
uint64_t agent_stream(size_t agent) { return agent + 1; }

// Renders every agent's camera of the frame; returns the seconds spent rendering.
double render_agents(const UnitContext& ctx, const CapturedFrame& capture, std::vector<Camera>& cameras,
                     std::vector<RenderOutput>& outputs) {
  double render_s = 0;
  for (const Pose& world_from_camera : capture.world_from_camera) {
    const auto start = Clock::now();
    cameras.push_back(Camera{ctx.intrinsics, world_from_camera});
    outputs.push_back(ctx.renderer->render(cameras.back(), ctx.render_options));
    render_s += seconds_since(start);
  }
  return render_s;
}

// The degraded RGB of each agent the plan degrades, and the degradation drawn for it (null elsewhere).
struct Degraded {
  std::vector<Image<Rgb8>> rgb;
  std::vector<const DegradationSpec*> specs;
};

Degraded degrade_agents(const GenerateConfig& config, const CommunicationPlan& plan,
                        const std::vector<RenderOutput>& outputs, size_t unit) {
  const size_t n = outputs.size();
  Degraded d{std::vector<Image<Rgb8>>(n), std::vector<const DegradationSpec*>(n, nullptr)};
  // Each agent's own seed: the images are the same in any order, so agents are degraded in parallel.
  tbb::parallel_for(size_t{0}, n, [&](size_t a) {
    if (!plan.degraded[a]) return;
    const uint64_t seed = mix_seed(config.seed, unit, agent_stream(a));
    d.specs[a] = &config.degradation.pick(seed);
    d.rgb[a] = degrade(outputs[a].rgb, outputs[a].depth_planar, *d.specs[a], seed);
  });
  return d;
}

// One encode per image, written to every path that holds it: an agent's own clean files, and the
// noise-root files of every agent that holds its view.
struct FileJob {
  std::vector<std::string> paths;
  std::function<std::vector<uint8_t>()> encode;
};

// What write_unit knows of the frame, for the per-agent steps.
struct UnitFrame {
  const UnitContext& ctx;
  const RoadEdge& edge;
  const CapturedFrame& capture;
  std::string frame;
  const CommunicationPlan& plan;
  const std::vector<RenderOutput>& outputs;
  const Degraded& degraded;
  std::vector<int> best;

  std::string airsim(size_t agent, const char* modality, const char* ext, DatasetLayout::Root root) const {
    return ctx.layout.airsim_file(modality, edge.folder, ctx.swarm->info().cameras[agent], frame, ext, root);
  }
  std::string native(size_t agent, const char* name) const {
    return DatasetLayout::native_file(edge.folder, ctx.swarm->info().cameras[agent], frame, name);
  }
  // The clean file of agent a at `modality`, and its copies in the noise root (a degraded holder's RGB
  // is its own degraded view instead).
  std::vector<std::string> holders(size_t a, const char* modality, const char* ext, bool rgb) const {
    std::vector<std::string> paths = {airsim(a, modality, ext, DatasetLayout::Root::kClean)};
    for (size_t b = 0; b < outputs.size(); ++b)
      if (plan.holds[b] == static_cast<int>(a) && !(rgb && plan.degraded[b]))
        paths.push_back(airsim(b, modality, ext, DatasetLayout::Root::kNoise));
    return paths;
  }
};

// Agent a's entry in frames.jsonl.
nlohmann::json agent_entry(const UnitFrame& u, size_t a) {
  using Root = DatasetLayout::Root;
  nlohmann::json agent = {{"index", a},
                          {"name", u.ctx.swarm->info().cameras[a]},
                          {"rgb", u.airsim(a, "scene", "png", Root::kClean)},
                          {"depth", u.native(a, "depth.npy")},
                          {"labels", u.native(a, "labels.png")},
                          {"instances", u.native(a, "instances.png")},
                          {"segmentation", u.airsim(a, "segmentation_decoded", "png", Root::kClean)},
                          {"depth_encoded", u.airsim(a, "depth_encoded", "png", Root::kClean)},
                          {"pose", u.airsim(a, "pose", "txt", Root::kClean)},
                          {"noise",
                           {{"rgb", u.airsim(a, "scene", "png", Root::kNoise)},
                            {"segmentation", u.airsim(a, "segmentation_decoded", "png", Root::kNoise)},
                            {"depth_encoded", u.airsim(a, "depth_encoded", "png", Root::kNoise)},
                            {"pose", u.airsim(a, "pose", "txt", Root::kNoise)}}},
                          {"world_from_camera", rows(u.capture.world_from_camera[a].matrix())},
                          {"world_from_body", rows(u.capture.world_from_body[a].matrix())},
                          {"degraded", static_cast<bool>(u.plan.degraded[a])},
                          {"link", u.plan.link[a]},
                          {"holds", static_cast<size_t>(u.plan.holds[a])},
                          {"best_supporter", u.best[a]}};
  if (u.plan.degraded[a]) {
    agent["degradation"] = {{"name", u.degraded.specs[a]->name}, {"severity", u.degraded.specs[a]->severity}};
    agent["rgb_degraded"] = u.native(a, "rgb_degraded.png");
  }
  return agent;
}

// Agent a's files, in the order write_unit has always listed them.
void add_agent_jobs(const UnitFrame& u, size_t a, std::vector<FileJob>& jobs) {
  const RenderOutput& o = u.outputs[a];
  if (u.plan.degraded[a])
    jobs.push_back(
        {{u.airsim(a, "scene", "png", DatasetLayout::Root::kNoise), u.native(a, "rgb_degraded.png")},
         [&rgb = u.degraded.rgb[a]] { return encode_png(rgb); }});
  jobs.push_back({u.holders(a, "scene", "png", true), [&o] { return encode_png(o.rgb); }});
  jobs.push_back(
      {u.holders(a, "segmentation_decoded", "png", false), [&o] { return encode_label_rgb_png(o.labels); }});
  jobs.push_back(
      {u.holders(a, "depth_encoded", "png", false), [&o] { return encode_depth_rgba_png(o.depth_planar); }});
  jobs.push_back({u.holders(a, "pose", "txt", false),
                  [&capture = u.capture, world_from_camera = u.capture.world_from_camera[a]] {
                    return bytes_of(pose_text(capture, world_from_camera));
                  }});
  jobs.push_back({{u.native(a, "depth.npy")}, [&o] { return encode_npy(o.depth_planar); }});
  jobs.push_back({{u.native(a, "labels.png")}, [&o] { return encode_png(o.labels); }});
  jobs.push_back({{u.native(a, "instances.png")}, [&o] { return encode_png(o.instances); }});
}

// Encodes the jobs in parallel and writes each to all its paths.
void write_jobs(const UnitContext& ctx, const std::vector<FileJob>& jobs) {
  std::set<fs::path> folders;
  for (const FileJob& job : jobs)
    for (const std::string& path : job.paths) folders.insert((ctx.out / path).parent_path());
  for (const fs::path& folder : folders) fs::create_directories(folder);
  tbb::parallel_for(size_t{0}, jobs.size(), [&](size_t i) {
    const std::vector<uint8_t> bytes = jobs[i].encode();
    for (const std::string& path : jobs[i].paths) write_or_die_for_test(ctx.out / path, bytes);
  });
}

// The unit's record: its line of frames.jsonl and of both label files, written last.
void write_record(const UnitFrame& u, size_t unit, const Eigen::MatrixXd& overlap, nlohmann::json agents) {
  using Root = DatasetLayout::Root;
  const SwarmCase& swarm = *u.ctx.swarm;
  nlohmann::json line = {{"index", unit},
                         {"edge", u.edge.folder},
                         {"edge_index", u.edge.index},
                         {"split", u.edge.split},
                         {"region", region_name(u.edge.region)},
                         {"frame", u.frame},
                         {"step", u.capture.step},
                         {"time_s", u.capture.time_s},
                         {"agents", std::move(agents)},
                         {"overlap", rows(overlap)},
                         {"best_supporter", u.best}};
  if (const nlohmann::json label = swarm.frame_label(u.plan); !label.is_null()) line.update(label);
  const auto label_path = [&](Root root) {
    return fmt::format("{}/{}/{}/{}", u.ctx.layout.label_prefix(root), u.edge.folder, swarm.info().cameras[0],
                       u.frame);
  };
  const size_t n = u.outputs.size();
  const nlohmann::json record = {
      {"frame", line},
      {"label_line", swarm.label_line(unit, CommunicationPlan::clean(n), u.best, label_path(Root::kClean))},
      {"noise_label_line", swarm.label_line(unit, u.plan, u.best, label_path(Root::kNoise))}};
  const fs::path record_path = u.ctx.out / DatasetLayout::unit_record(unit);
  fs::create_directories(record_path.parent_path());
  write_or_die_for_test(record_path, bytes_of(record.dump() + "\n"));
}

// Renders every agent of one unit, draws who is degraded and who holds whose view, and writes both
// roots' files, then its record. Returns the seconds spent rendering.
double write_unit(const UnitContext& ctx, const RoadEdge& edge, const CapturedFrame& capture, size_t unit) {
  std::vector<Camera> cameras;
  std::vector<RenderOutput> outputs;
  const double render_s = render_agents(ctx, capture, cameras, outputs);
  const size_t n = outputs.size();

  std::mt19937_64 plan_rng = seeded_rng(mix_seed(ctx.config->seed, unit, kPlanStream));
  const CommunicationPlan plan = ctx.swarm->plan(n, ctx.config->degraded_fraction, plan_rng);
  std::vector<const Image<float>*> depths;
  for (const RenderOutput& o : outputs) depths.push_back(&o.depth_planar);
  Degraded degraded;
  Eigen::MatrixXd overlap;
  tbb::parallel_invoke([&] { degraded = degrade_agents(*ctx.config, plan, outputs, unit); },
                       [&] { overlap = view_overlap(cameras, depths); });
  const UnitFrame u{ctx,  edge,    capture,  DatasetLayout::frame_id(capture.frame),
                    plan, outputs, degraded, best_supporters(overlap)};

  std::vector<FileJob> jobs;
  nlohmann::json agents = nlohmann::json::array();
  for (size_t a = 0; a < n; ++a) {
    agents.push_back(agent_entry(u, a));
    add_agent_jobs(u, a, jobs);
  }
  write_jobs(ctx, jobs);
  write_record(u, unit, overlap, std::move(agents));
  return render_s;
}

// frames.jsonl and the label file, in unit order; frames.jsonl last, as it marks the dataset complete.
void assemble_dataset(const fs::path& out, const DatasetLayout& layout, const SwarmCase& swarm,
                      size_t units) {
  std::string frames, labels, noise_labels;
  for (size_t u = 0; u < units; ++u) {
    const fs::path path = out / DatasetLayout::unit_record(u);
    const auto record = nlohmann::json::parse(read_text(path), nullptr, false);
    if (record.is_discarded() || !record.contains("frame") || !record.contains("label_line") ||
        !record.contains("noise_label_line"))
      throw_error("{}: not a unit record; remove it and run again to redo that frame", path.string());
    frames += record["frame"].dump() + "\n";
    labels += record["label_line"].get<std::string>() + "\n";
    noise_labels += record["noise_label_line"].get<std::string>() + "\n";
  }
  remove_stale_temporaries(out);
  write_text_atomic(out / layout.airsim_root(DatasetLayout::Root::kClean) / swarm.info().label_file, labels);
  write_text_atomic(out / layout.airsim_root(DatasetLayout::Root::kNoise) / swarm.info().label_file,
                    noise_labels);
  write_text_atomic(out / DatasetLayout::kFrames, frames);
}

// This share's frames, skipping those already recorded; returns false when a stop request ended it early.
bool write_share(const UnitContext& ctx, const std::vector<RoadEdge>& edges, const std::vector<Unit>& units,
                 const Shard& shard, bool quiet, const StopRequest& stop, RankWork& work) {
  std::vector<size_t> mine;
  for (size_t u = static_cast<size_t>(shard.index); u < units.size(); u += static_cast<size_t>(shard.count))
    mine.push_back(u);
  const std::string label =
      shard.count > 1 ? fmt::format("generate {}/{}", shard.index, shard.count) : "generate";
  const size_t agents = ctx.swarm->info().cameras.size();
  Progress progress(mine.size(), agents, quiet, label);
  const bool complete = write_units(mine, agents, ctx.out, stop, progress, work, [&](size_t u) {
    const RoadEdge& edge = edges[units[u].edge];
    return write_unit(ctx, edge, capture_frame(edge, *ctx.config, units[u].frame), u);
  });
  progress.finish();
  return complete;
}

}  // namespace

Shard parse_shard(const std::string& spec) {
  Shard shard;
  const size_t slash = spec.find('/');
  const auto number = [&](std::string_view text, int& value) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size() && !text.empty();
  };
  if (slash == std::string::npos || !number(std::string_view(spec).substr(0, slash), shard.index) ||
      !number(std::string_view(spec).substr(slash + 1), shard.count))
    throw_error("--shard {}: expected I/K, e.g. 0/4", spec);
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
    throw_error("--shard {}: I must be in 0..K-1 and K at least 1", spec);
  return shard;
}

GenerateSummary generate_dataset(GenerateConfig config, const GenerateOptions& options) {
  if (case_info(config.case_name).task == Task::kClassification)
    return generate_shapes_dataset(config, options);
  resolve_config(config);
  const SwarmCase& swarm = swarm_case(config.case_name);
  Intrinsics intrinsics = Intrinsics::from_hfov(config.width, config.height, config.hfov_deg);
  intrinsics.validate();
  if (!config.scene.empty() && !fs::exists(config.scene))
    throw_error("world.scene: {}: no such file", config.scene);
  const RoadGraph graph = load_graph(config);
  const std::vector<RoadEdge> edges = select_edges(graph, config);
  std::vector<Unit> units;
  for (size_t e = 0; e < edges.size(); ++e)
    for (int f = 0; f < frames_on_edge(edges[e], config); ++f) units.push_back({e, f});
  const DatasetLayout layout{config.case_name};
  const std::string meta_text =
      make_meta(config, swarm, intrinsics, edges, units.size(), layout).dump(2) + "\n";

  Ranks ranks;
  const auto [shard, resume] = start_run(ranks, options, meta_text, "frames");
  // The scene before meta.json, so that a scene that fails to build leaves the folder as it was.
  const auto scene_start = Clock::now();
  const Scene scene = build_scene(config, graph);
  const auto renderer = make_renderer("embree", scene);
  const double scene_s = seconds_since(scene_start);
  write_meta(ranks, options.out, meta_text, resume);

  const int threads = worker_threads(options.threads, ranks);
  UnitContext ctx{options.out, layout, &swarm, &config, renderer.get(), intrinsics, {}};
  ctx.render_options.threads = threads;
  ctx.render_options.supersampling = config.supersampling;
  ctx.render_options.shadows = config.shadows;

  RankWork work;
  const auto loop_start = Clock::now();
  const StopRequest stop;
  const bool quiet = options.quiet || (ranks.mpi() && ranks.rank() != 0);
  // The whole loop on --threads workers: the renderer, the degradations and the encoders share them,
  // and the renderer's tiles run in this arena instead of one of their own a frame.
  bool stopped = false;
  tbb::task_arena(threads).execute(
      [&] { stopped = !write_share(ctx, edges, units, shard, quiet, stop, work); });
  work.loop_s = seconds_since(loop_start);
  ranks.barrier();
  if (ranks.max(stopped ? 1.0 : 0.0) > 0) throw_interrupted(options.out, units.size());

  GenerateSummary summary;
  summary.units = units.size();
  if (ranks.rank() == 0 && all_units_recorded(options.out, units.size())) {
    assemble_dataset(options.out, layout, swarm, units.size());
    summary.complete = true;
  }
  summary.scene_s = ranks.max(scene_s);
  add_rank_work(summary, ranks, work);
  return summary;
}

}  // namespace mapsim
