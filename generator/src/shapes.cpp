// The 3D-shape case. Units: one per model (its views, rendered once), then one per trial. A trial's
// degraded views are rendered again from their model rather than read back from disk, so that a trial
// unit needs no other unit's files and any shard or rank can write it (the renders are deterministic).
#include "mapsim/generator/shapes.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <tuple>

#include "layout.hpp"
#include "mapsim/common/clock.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/generator/degradation.hpp"
#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/cad_library.hpp"
#include "mapsim/scenes/off_io.hpp"
#include "mapsim/version.hpp"
#include "output_folder.hpp"
#include "progress.hpp"
#include "random.hpp"
#include "ranks.hpp"

namespace mapsim {

namespace {

constexpr int kTriplets = 3;
constexpr int kViewsPerTriplet = 3;
constexpr int kAgents = kTriplets * kViewsPerTriplet;
constexpr std::array<const char*, 3> kSplits = {"train", "val", "test"};

// The random streams of a trial, each a function of (seed, trial) only: the draw, and one per agent for
// its degradation.
constexpr uint64_t kDrawStream = 0;
uint64_t agent_stream(int agent) { return static_cast<uint64_t>(agent) + 1; }

struct ShapeModel {
  std::string name;   // "<class>_<nnnn>" (the CAD library, as `mapsim shapes` names it) or the file's stem
  int class_id = 0;   // ModelNet40's
  std::string split;  // "train", "val" (held out of the train models) or "test"
  fs::path file;      // the .off file; empty for the CAD library
  int instance = 0;   // the CAD library's instance
};

std::string class_name(int id) { return std::string(modelnet40_classes()[static_cast<size_t>(id)]); }

// The class ids of `shapes.classes` (all 40 when empty), in ModelNet40's order.
std::vector<int> selected_classes(const ShapesConfig& s) {
  std::vector<int> ids(kNumCadClasses);
  std::iota(ids.begin(), ids.end(), 0);
  if (s.classes.empty()) return ids;
  ids.clear();
  for (const std::string& name : s.classes) {
    try {
      ids.push_back(modelnet40_class_id(name));
    } catch (const Error& e) {
      throw_error("shapes.classes: {}", e.what());
    }
  }
  std::sort(ids.begin(), ids.end());
  if (const auto twice = std::adjacent_find(ids.begin(), ids.end()); twice != ids.end())
    throw_error("shapes.classes: {} is listed twice", class_name(*twice));
  return ids;
}

// The split of write_cad_dataset, so that `mapsim shapes --per-class N --seed S` writes these very models.
std::vector<ShapeModel> cad_models(const GenerateConfig& c, const std::vector<int>& classes) {
  const ShapesConfig& s = c.shapes;
  const int n_test = static_cast<int>(std::lround(s.test_fraction * s.models_per_class));
  std::vector<ShapeModel> models;
  for (int id : classes)
    for (int i = 0; i < s.models_per_class; ++i)
      models.push_back({fmt::format("{}_{:04d}", class_name(id), i + 1),
                        id,
                        i < s.models_per_class - n_test ? "train" : "test",
                        {},
                        i});
  return models;
}

std::vector<ShapeModel> folder_models(const ShapesConfig& s, const std::vector<int>& classes) {
  const fs::path root = s.source;
  if (!fs::is_directory(root))
    throw_error(
        "shapes.source: {}: not a folder (give cad, or a ModelNet40 folder <class>/<train|test>/<name>.off)",
        s.source);
  const std::set<int> wanted(classes.begin(), classes.end());
  std::set<int> found;
  std::vector<ShapeModel> models;
  for (const ModelNetEntry& entry : scan_modelnet_folder(root)) {
    const auto known = std::find(modelnet40_classes().begin(), modelnet40_classes().end(), entry.class_name);
    if (known == modelnet40_classes().end()) {
      if (!s.classes.empty()) continue;  // a folder of its own among the selected classes
      throw_error(
          "shapes.source: {}: class folder '{}' is not a ModelNet40 class (select classes with "
          "shapes.classes)",
          s.source, entry.class_name);
    }
    const int id = static_cast<int>(known - modelnet40_classes().begin());
    if (!wanted.contains(id)) continue;
    found.insert(id);
    models.push_back({entry.path.stem().string(), id, entry.split, entry.path, 0});
  }
  for (int id : wanted)
    if (!s.classes.empty() && !found.contains(id))
      throw_error("shapes.classes: {} has no model in {}", class_name(id), s.source);
  if (models.empty()) throw_error("shapes.source: {}: no model of the selected classes", s.source);
  // Class by class, train before test: the order of the CAD library.
  std::sort(models.begin(), models.end(), [](const ShapeModel& a, const ShapeModel& b) {
    return std::tuple(a.class_id, a.split == "test", a.name) <
           std::tuple(b.class_id, b.split == "test", b.name);
  });
  for (size_t i = 1; i < models.size(); ++i)
    if (models[i].class_id == models[i - 1].class_id && models[i].name == models[i - 1].name)
      throw_error("shapes.source: {}: {} is in both train/ and test/ of {}", s.source, models[i].name,
                  class_name(models[i].class_id));
  return models;
}

// ModelNet40 has no val split: the last round(val_fraction * n) of each class's n train models (by name,
// as both sources order them) become val models.
void hold_out_val_models(std::vector<ShapeModel>& models, double val_fraction) {
  std::map<int, std::vector<ShapeModel*>> train;
  for (ShapeModel& m : models)
    if (m.split == "train") train[m.class_id].push_back(&m);
  for (auto& [id, members] : train) {
    const auto n = static_cast<size_t>(std::lround(val_fraction * static_cast<double>(members.size())));
    for (size_t i = members.size() - n; i < members.size(); ++i) members[i]->split = "val";
  }
}

// The models a split's trials draw from: its own, or for val without held-out models the train models.
std::string models_of(const std::vector<ShapeModel>& models, const std::string& split) {
  const bool held_out =
      std::any_of(models.begin(), models.end(), [](const ShapeModel& m) { return m.split == "val"; });
  return split == "val" && !held_out ? "train" : split;
}

// A split's models by class (classes without a model left out).
std::vector<std::vector<size_t>> split_pool(const std::vector<ShapeModel>& models, const std::string& split) {
  const std::string from = models_of(models, split);
  std::map<int, std::vector<size_t>> by_class;
  for (size_t i = 0; i < models.size(); ++i)
    if (models[i].split == from) by_class[models[i].class_id].push_back(i);
  std::vector<std::vector<size_t>> pool;
  for (auto& [id, members] : by_class) pool.push_back(std::move(members));
  return pool;
}

// The first k values of a Fisher-Yates shuffle of 0..n-1: k distinct values, every choice equally likely.
std::vector<size_t> draw_distinct(size_t n, size_t k, std::mt19937_64& rng) {
  MAPSIM_CHECK_LE(k, n);
  std::vector<size_t> values(n);
  std::iota(values.begin(), values.end(), size_t{0});
  for (size_t i = 0; i < k; ++i) std::swap(values[i], values[i + uniform_below(rng, n - i)]);
  values.resize(k);
  return values;
}

struct TrialAgent {
  size_t model = 0;  // into the models
  int view = 0;
  int group = 0;  // the triplet
  bool degraded = false;
  int link = 0;                 // the first of its supporters (SPEC's single link): its own index when clean
  std::vector<int> supporters;  // a degraded view's: both clean views of its model in its triplet
};

// Three distinct classes, a model of each, three distinct views of each model, one of them degraded;
// the nine views are dealt to the agents in a random order, so that an agent's index tells nothing of
// its group.
std::vector<TrialAgent> draw_trial(const std::vector<std::vector<size_t>>& pool, int views,
                                   std::mt19937_64& rng) {
  std::vector<TrialAgent> members;
  for (size_t group_class : draw_distinct(pool.size(), kTriplets, rng)) {
    const std::vector<size_t>& candidates = pool[group_class];
    const size_t model = candidates[uniform_below(rng, candidates.size())];
    const std::vector<size_t> chosen = draw_distinct(static_cast<size_t>(views), kViewsPerTriplet, rng);
    const size_t degraded = uniform_below(rng, kViewsPerTriplet);
    for (size_t j = 0; j < kViewsPerTriplet; ++j)
      members.push_back({model, static_cast<int>(chosen[j]),
                         static_cast<int>(members.size()) / kViewsPerTriplet, j == degraded, 0});
  }
  std::vector<TrialAgent> agents;
  for (size_t member : draw_distinct(kAgents, kAgents, rng)) agents.push_back(members[member]);
  for (int a = 0; a < kAgents; ++a) {
    TrialAgent& agent = agents[static_cast<size_t>(a)];
    agent.link = a;
    if (!agent.degraded) continue;
    for (int b = 0; b < kAgents; ++b)
      if (agents[static_cast<size_t>(b)].group == agent.group && !agents[static_cast<size_t>(b)].degraded)
        agent.supporters.push_back(b);
    MAPSIM_CHECK_EQ(agent.supporters.size(), size_t{kViewsPerTriplet - 1});
    agent.link = agent.supporters.front();
  }
  return agents;
}

// The model alone, scaled to the unit sphere, mid-grey so that the sun's shading shows its shape.
Scene model_scene(const ShapeModel& model, uint64_t seed) {
  Scene scene;
  scene.materials = {Material{"shape", Vec3f(0.5f, 0.5f, 0.5f), nullptr}};
  TriangleMesh& mesh = scene.meshes.emplace_back();
  mesh.name = model.name;
  if (model.file.empty()) {
    CadModel cad = make_cad_model(model.class_id, model.instance, seed);
    mesh.positions = std::move(cad.positions);
    mesh.triangles = std::move(cad.triangles);
  } else {
    OffMesh off = read_off(model.file);
    if (off.triangles.empty()) throw_error("{}: no face to render", model.file.string());
    mesh.positions = std::move(off.positions);
    mesh.triangles = std::move(off.triangles);
  }
  normalize_to_unit_sphere(mesh.positions);
  mesh.triangle_classes.assign(mesh.triangles.size(), 0);  // ModelNet classes are not street classes
  mesh.instance_id = 1;
  mesh.material = 0;
  return scene;
}

std::string view_file(const ShapeModel& model, int view, const char* name) {
  return fmt::format("views/{}/{}/{:02}_{}", class_name(model.class_id), model.name, view, name);
}

struct Trial {
  size_t index = 0;  // over all splits: the line of frames.jsonl
  int split = 0;     // into kSplits
};

struct Context {
  const GenerateConfig* config = nullptr;
  fs::path out;
  const std::vector<ShapeModel>* models = nullptr;
  std::array<std::vector<std::vector<size_t>>, kSplits.size()> pools;
  std::vector<Camera> rig;
  RenderOptions render_options;
};

void write_record(const fs::path& out, size_t unit, const nlohmann::json& record) {
  const fs::path path = out / DatasetLayout::unit_record(unit);
  fs::create_directories(path.parent_path());
  write_or_die_for_test(path, bytes_of(record.dump() + "\n"));
}

// Renders every view of a model and writes them, then the unit's record. Returns the seconds spent
// rendering.
double write_model_unit(const Context& ctx, size_t model_id, size_t unit) {
  const ShapeModel& model = (*ctx.models)[model_id];
  const Scene scene = model_scene(model, ctx.config->seed);
  const auto renderer = make_renderer("embree", scene);
  const auto start = Clock::now();
  std::vector<RenderOutput> outputs;
  for (const Camera& camera : ctx.rig) outputs.push_back(renderer->render(camera, ctx.render_options));
  const double render_s = seconds_since(start);

  struct FileJob {
    std::string path;
    std::function<std::vector<uint8_t>()> encode;
  };
  std::vector<FileJob> jobs;
  for (size_t v = 0; v < outputs.size(); ++v) {
    const RenderOutput& o = outputs[v];
    jobs.push_back({view_file(model, static_cast<int>(v), "rgb.png"), [&o] { return encode_png(o.rgb); }});
    jobs.push_back(
        {view_file(model, static_cast<int>(v), "depth.npy"), [&o] { return encode_npy(o.depth_planar); }});
  }
  fs::create_directories((ctx.out / jobs.front().path).parent_path());
  tbb::parallel_for(size_t{0}, jobs.size(),
                    [&](size_t i) { write_or_die_for_test(ctx.out / jobs[i].path, jobs[i].encode()); });
  write_record(ctx.out, unit, {{"model", model_id}});
  return render_s;
}

// Draws a trial, renders and degrades its three degraded views, writes them, then the unit's record (its
// line of frames.jsonl). Returns the seconds spent rendering.
double write_trial_unit(const Context& ctx, const Trial& trial, size_t unit) {
  const GenerateConfig& c = *ctx.config;
  const std::vector<ShapeModel>& models = *ctx.models;
  const std::string split = kSplits[static_cast<size_t>(trial.split)];
  std::mt19937_64 rng = seeded_rng(mix_seed(c.seed, trial.index, kDrawStream));
  const std::vector<TrialAgent> agents =
      draw_trial(ctx.pools[static_cast<size_t>(trial.split)], c.shapes.views, rng);

  double render_s = 0;
  nlohmann::json list = nlohmann::json::array();
  for (int a = 0; a < kAgents; ++a) {
    const TrialAgent& agent = agents[static_cast<size_t>(a)];
    const ShapeModel& model = models[agent.model];
    const std::string name = fmt::format("agent{}", a + 1);
    const std::string rgb = view_file(model, agent.view, "rgb.png");
    nlohmann::json entry = {{"index", a},
                            {"name", name},
                            {"rgb", rgb},
                            {"depth", view_file(model, agent.view, "depth.npy")},
                            {"class", class_name(model.class_id)},
                            {"class_id", model.class_id},
                            {"model", agent.model},
                            {"view", agent.view},
                            {"group", agent.group},
                            {"degraded", agent.degraded},
                            {"link", agent.link},
                            {"supporters", agent.supporters}};
    std::string noise_rgb = rgb;
    if (agent.degraded) {
      const Scene scene = model_scene(model, c.seed);
      const auto renderer = make_renderer("embree", scene);
      const auto start = Clock::now();
      const RenderOutput clean =
          renderer->render(ctx.rig[static_cast<size_t>(agent.view)], ctx.render_options);
      render_s += seconds_since(start);
      const uint64_t seed = mix_seed(c.seed, trial.index, agent_stream(a));
      const DegradationSpec& spec = c.degradation.pick(seed);
      noise_rgb = fmt::format("trials/{}/{:06}/{}_degraded.png", split, trial.index, name);
      fs::create_directories((ctx.out / noise_rgb).parent_path());
      write_or_die_for_test(ctx.out / noise_rgb,
                            encode_png(degrade(clean.rgb, clean.depth_planar, spec, seed)));
      entry["degradation"] = {{"name", spec.name}, {"severity", spec.severity}};
    }
    entry["noise"] = {{"rgb", noise_rgb}};
    list.push_back(entry);
  }
  write_record(ctx.out, unit, {{"trial", {{"index", trial.index}, {"split", split}, {"agents", list}}}});
  return render_s;
}

// meta.json's model list, each by its CAD instance or its file under shapes.source.
nlohmann::json model_list(const std::vector<ShapeModel>& models, const std::string& source) {
  nlohmann::json list = nlohmann::json::array();
  for (size_t id = 0; id < models.size(); ++id) {
    const ShapeModel& m = models[id];
    nlohmann::json entry = {{"id", id},
                            {"name", m.name},
                            {"class", class_name(m.class_id)},
                            {"class_id", m.class_id},
                            {"split", m.split}};
    if (m.file.empty()) {
      entry["cad_instance"] = m.instance;
    } else {
      entry["file"] = fs::relative(m.file, source).generic_string();
    }
    list.push_back(entry);
  }
  return list;
}

nlohmann::json make_meta(const GenerateConfig& c, const std::vector<ShapeModel>& models,
                         const Intrinsics& intrinsics, const std::vector<Pose>& rig, double distance,
                         const std::array<int, 3>& trials) {
  const ShapesConfig& s = c.shapes;
  std::set<int> class_ids;
  for (const ShapeModel& m : models) class_ids.insert(m.class_id);
  nlohmann::json classes = nlohmann::json::array(), agents = nlohmann::json::array(),
                 poses = nlohmann::json::array();
  for (int id : class_ids) classes.push_back({{"id", id}, {"name", class_name(id)}});
  for (int a = 0; a < kAgents; ++a) agents.push_back({{"index", a}, {"name", fmt::format("agent{}", a + 1)}});
  for (const Pose& pose : rig) poses.push_back(rows(pose.matrix()));
  nlohmann::json splits = nlohmann::json::object();
  for (size_t i = 0; i < kSplits.size(); ++i) {
    const std::string from = models_of(models, kSplits[i]);
    splits[kSplits[i]] = {{"trials", trials[i]},
                          {"models_from", from},
                          {"models", std::count_if(models.begin(), models.end(),
                                                   [&](const ShapeModel& m) { return m.split == from; })}};
  }
  return {
      {"format", kDatasetFormat},
      {"version", MAPSIM_VERSION},
      {"case", "shapes"},
      {"agents", agents},
      {"classes", classes},
      {"label_set", "ModelNet40 (class ids are ModelNet40's alphabetical indices)"},
      {"image_size", {{"width", intrinsics.width}, {"height", intrinsics.height}}},
      {"K", rows(intrinsics.K())},
      {"rig",
       {{"views", s.views},
        {"elevation_deg", s.elevation_deg},
        {"distance", distance},
        {"hfov_deg", s.hfov_deg},
        {"up", {0, 0, 1}},
        {"world_from_camera", poses}}},
      {"conventions",
       {{"world",
         "model units, right-handed, z up; each model's bounding-box centre at the origin, its "
         "farthest vertex at distance 1"},
        {"camera", "OpenCV: x right, y down, z forward; pixel centres at integer + 0.5"},
        {"pose", "world_from_camera, 4 x 4, rows"},
        {"depth", "planar (camera z), float32 model units, +inf where nothing is hit"}}},
      {"models", model_list(models, s.source)},
      {"splits", splits},
      {"trials", trials[0] + trials[1] + trials[2]},
      {"seed", c.seed},
      {"config", config_to_json(c)},
  };
}

// frames.jsonl from the trial records, in trial order; written last, as it marks the dataset complete.
void assemble_dataset(const fs::path& out, size_t first_trial_unit, size_t units) {
  std::string frames;
  for (size_t u = first_trial_unit; u < units; ++u) {
    const fs::path path = out / DatasetLayout::unit_record(u);
    const auto record = nlohmann::json::parse(read_text(path), nullptr, false);
    if (record.is_discarded() || !record.contains("trial"))
      throw_error("{}: not a trial record; remove it and run again to redo that trial", path.string());
    frames += record["trial"].dump() + "\n";
  }
  remove_stale_temporaries(out);
  write_text_atomic(out / DatasetLayout::kFrames, frames);
}

}  // namespace

std::vector<Pose> mvcnn_rig(int views, double elevation_deg, double distance) {
  MAPSIM_CHECK(views >= 1 && distance > 0 && std::abs(elevation_deg) < 90);
  const double elevation = elevation_deg * std::numbers::pi / 180;
  std::vector<Pose> poses;
  for (int k = 0; k < views; ++k) {
    const double azimuth = 2 * std::numbers::pi * k / views;
    const Vec3d eye = distance * Vec3d(std::cos(elevation) * std::cos(azimuth),
                                       std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
    poses.push_back(look_at(eye, Vec3d::Zero(), Vec3d::UnitZ()));
  }
  return poses;
}

double rig_distance(double hfov_deg) {
  MAPSIM_CHECK(hfov_deg > 0 && hfov_deg < 180);
  const double half_angle = std::atan(0.9 * std::tan(hfov_deg * std::numbers::pi / 360));
  return 1 / std::sin(half_angle);
}

namespace {

using Pools = std::array<std::vector<std::vector<size_t>>, kSplits.size()>;

// The models each split's trials draw from; a split whose trials cannot fill a triplet is refused.
Pools trial_pools(const std::vector<ShapeModel>& models, const std::array<int, 3>& trials) {
  Pools pools;
  for (size_t i = 0; i < kSplits.size(); ++i) {
    pools[i] = split_pool(models, kSplits[i]);
    if (trials[i] > 0 && pools[i].size() < kTriplets)
      throw_error(
          "shapes.{}_trials: {} trials, but the {} models cover {} class(es) and a trial needs {} (select "
          "more classes, or give every split models: shapes.models_per_class, shapes.test_fraction, "
          "shapes.val_fraction)",
          kSplits[i], trials[i], models_of(models, kSplits[i]), pools[i].size(), kTriplets);
  }
  return pools;
}

// This share's units: first the models' views, then the trials; those already recorded are skipped.
// Returns false when a stop request ended it early.
bool write_share(const Context& ctx, const std::vector<Trial>& trials, const Shard& shard, bool quiet,
                 const StopRequest& stop, RankWork& work) {
  const size_t models = ctx.models->size(), units = models + trials.size();
  const int views = ctx.config->shapes.views;
  std::vector<size_t> mine_models, mine_trials;
  for (size_t u = static_cast<size_t>(shard.index); u < units; u += static_cast<size_t>(shard.count))
    (u < models ? mine_models : mine_trials).push_back(u);
  const std::string label = shard.count > 1 ? fmt::format(" {}/{}", shard.index, shard.count) : "";
  bool stopped = false;
  const auto run = [&](const std::vector<size_t>& mine, size_t agents, size_t images, const std::string& what,
                       const std::function<double(size_t)>& write) {
    Progress progress(mine.size(), agents, quiet, what + label);
    if (!stopped) stopped = !write_units(mine, images, ctx.out, stop, progress, work, write);
    progress.finish();
  };
  run(mine_models, static_cast<size_t>(views), static_cast<size_t>(views), "shapes views",
      [&](size_t u) { return write_model_unit(ctx, u, u); });
  run(mine_trials, kAgents, kTriplets, "shapes trials",
      [&](size_t u) { return write_trial_unit(ctx, trials[u - models], u); });
  return !stopped;
}

}  // namespace

GenerateSummary generate_shapes_dataset(const GenerateConfig& config, const GenerateOptions& options) {
  const ShapesConfig& s = config.shapes;
  if (s.views < kViewsPerTriplet)
    throw_error("shapes.views: {}, a triplet needs {} distinct views", s.views, kViewsPerTriplet);
  const std::vector<int> classes = selected_classes(s);
  std::vector<ShapeModel> models =
      s.source == "cad" ? cad_models(config, classes) : folder_models(s, classes);
  hold_out_val_models(models, s.val_fraction);
  const std::array<int, 3> trials = {s.train_trials, s.val_trials, s.test_trials};
  Pools pools = trial_pools(models, trials);
  Intrinsics intrinsics = Intrinsics::from_hfov(s.size, s.size, s.hfov_deg);
  intrinsics.validate();
  const double distance = rig_distance(s.hfov_deg);
  const std::vector<Pose> rig = mvcnn_rig(s.views, s.elevation_deg, distance);

  std::vector<Trial> trial_list;
  for (int split = 0; split < static_cast<int>(kSplits.size()); ++split)
    for (int t = 0; t < trials[static_cast<size_t>(split)]; ++t)
      trial_list.push_back({trial_list.size(), split});
  const size_t units = models.size() + trial_list.size();
  const std::string meta_text = make_meta(config, models, intrinsics, rig, distance, trials).dump(2) + "\n";

  Ranks ranks;
  const auto [shard, resume] = start_run(ranks, options, meta_text, "units");
  write_meta(ranks, options.out, meta_text, resume);

  const int threads = worker_threads(options.threads, ranks);
  Context ctx{&config, options.out, &models, std::move(pools), {}, {}};
  for (const Pose& pose : rig) ctx.rig.push_back(Camera{intrinsics, pose});
  ctx.render_options.threads = threads;
  ctx.render_options.supersampling = config.supersampling;
  ctx.render_options.shadows = config.shadows;

  const bool quiet = options.quiet || (ranks.mpi() && ranks.rank() != 0);
  RankWork work;
  const auto loop_start = Clock::now();
  const StopRequest stop;
  // The whole loop on --threads workers (the renderer's tiles too, as generate's).
  bool stopped = false;
  tbb::task_arena(threads).execute(
      [&] { stopped = !write_share(ctx, trial_list, shard, quiet, stop, work); });
  work.loop_s = seconds_since(loop_start);
  ranks.barrier();
  if (ranks.max(stopped ? 1.0 : 0.0) > 0) throw_interrupted(options.out, units);

  GenerateSummary summary;
  summary.units = units;
  if (ranks.rank() == 0 && all_units_recorded(options.out, units)) {
    assemble_dataset(options.out, models.size(), units);
    summary.complete = true;
  }
  add_rank_work(summary, ranks, work);
  return summary;
}

}  // namespace mapsim
