#include "mapsim/scenes/scene_file.hpp"

#include <fmt/ranges.h>

#include <algorithm>

#include "generators.hpp"
#include "mapsim/common/config.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/common/labels.hpp"
#include "mapsim/renderer/mesh_loader.hpp"
#include "mapsim/scenes/grid_city.hpp"

namespace mapsim {

namespace fs = std::filesystem;

namespace {

constexpr struct {
  const char* name;
  SceneGenerator generate;
} kGenerators[] = {
    {"grid_city", generate_grid_city},
    {"city", generate_city},
    {"cad_model", generate_cad_model},
};

bool is_gltf(const fs::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".glb" || ext == ".gltf";
}

Vec3f read_vec3(ConfigMap& map, const std::string& key, const Vec3f& fallback) {
  std::array<double, 3> v{fallback.x(), fallback.y(), fallback.z()};
  map.get(key, v);
  if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
    map.fail(key, "must be finite");
  return Vec3f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

Vec3f read_colour(ConfigMap& map, const std::string& key, const Vec3f& fallback) {
  const Vec3f c = read_vec3(map, key, fallback);
  if ((c.array() < 0.0f).any() || (c.array() > 1.0f).any())
    map.fail(key, "colour components must be in [0, 1]");
  return c;
}

uint8_t read_class(ConfigMap& map, const std::string& key, uint8_t fallback) {
  if (!map.has(key)) return fallback;
  const auto name = map.require<std::string>(key);
  const auto id = class_id_from_name(name);
  if (!id) map.fail(key, fmt::format("unknown class '{}' (known: {})", name, fmt::join(kClassNames, ", ")));
  return *id;
}

void read_sun_and_sky(ConfigMap& root, Scene& scene) {
  ConfigMap sun = root.map("sun");
  const Vec3f direction = read_vec3(sun, "direction", scene.sun.direction_to_sun);
  if (direction.norm() < 1e-6f) sun.fail("direction", "must not be zero");
  scene.sun.direction_to_sun = direction.normalized();
  scene.sun.color = read_colour(sun, "color", scene.sun.color);
  sun.get("intensity", scene.sun.intensity, 0.0f, 100.0f);
  sun.finish();
  ConfigMap sky = root.map("sky");
  scene.sky.zenith_color = read_colour(sky, "zenith", scene.sky.zenith_color);
  scene.sky.horizon_color = read_colour(sky, "horizon", scene.sky.horizon_color);
  scene.sky.ground_color = read_colour(sky, "ground", scene.sky.ground_color);
  sky.get("intensity", scene.sky.intensity, 0.0f, 100.0f);
  sky.finish();
}

void read_mesh_entry(ConfigMap& entry, const fs::path& scene_dir, Scene& scene) {
  const fs::path path = scene_dir / entry.require<std::string>("path");
  MeshLoadOptions options;
  options.default_class = read_class(entry, "class", 0);
  for (ConfigMap& rule : entry.list_of_maps("label_rules")) {
    const auto pattern = rule.require<std::string>("match");
    const uint8_t id = read_class(rule, "class", 0);
    if (!rule.has("class")) rule.fail("class", "is required");
    try {
      options.label_rules.push_back(LabelRule::make(pattern, id));
    } catch (const Error& e) {
      rule.fail("match", e.what());
    }
    rule.finish();
  }
  entry.get("unit_scale", options.unit_scale, 1e-6, 1e6);
  // glTF is +y up by its specification; everything else defaults to MAPSim's +z.
  std::string up = is_gltf(path) ? "y" : "z";
  entry.get("up", up);
  if (up != "z" && up != "y") entry.fail("up", fmt::format("'{}' is not z or y", up));
  options.up = up == "y" ? UpAxis::kY : UpAxis::kZ;
  const Vec3f translate = read_vec3(entry, "translate", Vec3f::Zero());
  const Vec3f rotate_deg = read_vec3(entry, "rotate_deg", Vec3f::Zero());
  double scale = 1.0;
  entry.get("scale", scale, 1e-6, 1e6);
  entry.finish();
  // world_from_file = T * Rz * Ry * Rx * S (rotations about the world axes, x first).
  Pose world_from_file = Pose::Identity();
  world_from_file.translate(translate.cast<double>());
  world_from_file.rotate(Eigen::AngleAxisd(deg_to_rad(rotate_deg.z()), Vec3d::UnitZ()) *
                         Eigen::AngleAxisd(deg_to_rad(rotate_deg.y()), Vec3d::UnitY()) *
                         Eigen::AngleAxisd(deg_to_rad(rotate_deg.x()), Vec3d::UnitX()));
  options.world_from_file = world_from_file;
  options.unit_scale *= scale;
  load_mesh_file(path, options, scene);
}

}  // namespace

SceneGenerator find_scene_generator(const ConfigMap& section, const std::string& name) {
  std::vector<std::string> names;
  for (const auto& g : kGenerators) {
    if (name == g.name) return g.generate;
    names.emplace_back(g.name);
  }
  section.fail("type", fmt::format("unknown scene generator '{}' (known: {})", name, fmt::join(names, ", ")));
}

Scene load_scene(const fs::path& path, std::optional<UpAxis> mesh_up) {
  const std::string ext = lower_extension(path);
  Scene scene;
  if (ext != ".yaml" && ext != ".yml") {
    MeshLoadOptions options;
    options.up = mesh_up.value_or(is_gltf(path) ? UpAxis::kY : UpAxis::kZ);
    load_mesh_file(path, options, scene);
    return scene;
  }
  if (mesh_up)
    throw_error("{}: the up axis of a scene file's meshes is each entry's `up:` key, not a flag",
                path.string());
  ConfigMap root = ConfigMap::load_file(path);
  read_sun_and_sky(root, scene);
  for (ConfigMap& section : root.list_of_maps("generate")) {
    const auto type = section.require<std::string>("type");
    find_scene_generator(section, type)(section, scene);
    section.finish();
  }
  for (ConfigMap& entry : root.list_of_maps("meshes")) read_mesh_entry(entry, path.parent_path(), scene);
  root.finish();
  if (scene.meshes.empty())
    throw_error("{}: the scene has no geometry (no generate: or meshes: entries)", path.string());
  return scene;
}

Scene default_scene() {
  Scene scene;
  add_grid_city(scene, GridCityOptions{});
  return scene;
}

}  // namespace mapsim
