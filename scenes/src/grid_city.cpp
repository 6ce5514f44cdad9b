#include "mapsim/scenes/grid_city.hpp"

#include <random>
#include <string>

#include "mapsim/common/error.hpp"
#include "mapsim/common/labels.hpp"
#include "mapsim/scenes/primitives.hpp"

namespace mapsim {

namespace {

class CityBuilder {
 public:
  CityBuilder(Scene& scene, uint64_t seed) : scene_(scene), rng_(seed) {}

  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  // A new object with its own instance id and a material of the given albedo.
  TriangleMesh& object(const std::string& name, const Vec3f& albedo) {
    scene_.materials.push_back(Material{name, albedo, nullptr});
    TriangleMesh& mesh = scene_.meshes.emplace_back();
    mesh.name = name;
    mesh.instance_id = next_instance_++;
    mesh.material = static_cast<uint32_t>(scene_.materials.size() - 1);
    return mesh;
  }

  Vec3f jitter(const Vec3f& base, float amount) {
    return (base + Vec3f(uniform(-amount, amount), uniform(-amount, amount), uniform(-amount, amount)))
        .cwiseMax(0.02f)
        .cwiseMin(0.95f);
  }

 private:
  Scene& scene_;
  std::mt19937_64 rng_;
  uint16_t next_instance_ = scene_.next_instance_id();
};

constexpr uint8_t kRoad = class_id(SemanticClass::kRoad);
constexpr uint8_t kSidewalk = class_id(SemanticClass::kSidewalk);
constexpr uint8_t kBuilding = class_id(SemanticClass::kBuilding);
constexpr uint8_t kVegetation = class_id(SemanticClass::kVegetation);
constexpr uint8_t kPole = class_id(SemanticClass::kPole);
constexpr uint8_t kPerson = class_id(SemanticClass::kPerson);

void add_vehicle(CityBuilder& city, const Vec3f& centre, float yaw, SemanticClass kind, int index) {
  struct Size {
    float length, width, height;
    const char* name;
  };
  const Size size = kind == SemanticClass::kCar   ? Size{4.4f, 1.8f, 1.5f, "car"}
                    : kind == SemanticClass::kBus ? Size{11.0f, 2.5f, 3.2f, "bus"}
                                                  : Size{8.0f, 2.4f, 3.6f, "truck"};
  TriangleMesh& mesh = city.object(std::string(size.name) + "_" + std::to_string(index),
                                   city.jitter(Vec3f(0.5f, 0.3f, 0.3f), 0.4f));
  const uint8_t id = class_id(kind);
  const Vec3f half(0.5f * size.length, 0.5f * size.width, 0.0f);
  add_box(mesh, centre - half + Vec3f(0, 0, 0.35f), centre + half + Vec3f(0, 0, 0.6f * size.height), id, yaw);
  // A cabin on top, narrower than the body.
  const Vec3f cabin(0.3f * size.length, 0.45f * size.width, 0.0f);
  add_box(mesh, centre - cabin + Vec3f(0, 0, 0.6f * size.height), centre + cabin + Vec3f(0, 0, size.height),
          id, yaw);
}

// Running numbers of the objects of each kind, for their names.
struct Counters {
  int vehicle = 0, person = 0, tree = 0, pole = 0, building = 0;
};

// Buildings on a 2 x 2 grid of lots of the block at `lo`, set back from the sidewalk edge.
void add_buildings(CityBuilder& city, const Vec3f& lo, const GridCityOptions& o, Counters& n) {
  const float lot = 0.5f * (o.block_size - 8.0f);
  for (int lx = 0; lx < 2; ++lx)
    for (int ly = 0; ly < 2; ++ly) {
      const Vec3f lot_lo = lo + Vec3f(4.0f + lx * lot, 4.0f + ly * lot, 0.15f);
      const float inset = city.uniform(1.0f, 4.0f);
      const float height = city.uniform(8.0f, 60.0f);
      TriangleMesh& mesh = city.object("building_" + std::to_string(n.building++),
                                       city.jitter(Vec3f(0.55f, 0.5f, 0.45f), 0.25f));
      add_box(mesh, lot_lo + Vec3f(inset, inset, 0), lot_lo + Vec3f(lot - inset, lot - inset, height),
              kBuilding);
      if (height > 30.0f)  // a setback storey
        add_box(mesh, lot_lo + Vec3f(2 * inset, 2 * inset, height),
                lot_lo + Vec3f(lot - 2 * inset, lot - 2 * inset, height + 0.3f * height), kBuilding);
    }
}

// Trees, street lights and people along the block's sidewalk edge facing -y.
void add_street_life(CityBuilder& city, const Vec3f& lo, const GridCityOptions& o, Counters& n) {
  for (int k = 0; k < 4; ++k) {
    const float x = lo.x() + (k + 0.5f) * o.block_size / 4.0f;
    const Vec3f base(x, lo.y() + 1.5f, 0.15f);
    TriangleMesh& t =
        city.object("tree_" + std::to_string(n.tree++), city.jitter(Vec3f(0.15f, 0.35f, 0.1f), 0.08f));
    add_cylinder(t, base, 0.2f, 3.0f, kVegetation, 8 * o.detail);
    add_sphere(t, base + Vec3f(0, 0, 4.0f), city.uniform(1.5f, 2.5f), kVegetation, 12 * o.detail,
               24 * o.detail);
    TriangleMesh& p = city.object("pole_" + std::to_string(n.pole++), Vec3f(0.3f, 0.3f, 0.32f));
    add_cylinder(p, base + Vec3f(2.5f, -0.8f, 0), 0.12f, 7.0f, kPole, 8 * o.detail);
    TriangleMesh& h =
        city.object("person_" + std::to_string(n.person++), city.jitter(Vec3f(0.4f, 0.3f, 0.3f), 0.3f));
    const Vec3f feet = base + Vec3f(city.uniform(-4.0f, -1.0f), city.uniform(-0.5f, 0.5f), 0);
    add_cylinder(h, feet, 0.22f, 1.45f, kPerson, 8 * o.detail);
    add_sphere(h, feet + Vec3f(0, 0, 1.6f), 0.14f, kPerson, 6 * o.detail, 12 * o.detail);
  }
}

// Vehicles in the lane south of the block.
void add_lane_vehicles(CityBuilder& city, const Vec3f& lo, const GridCityOptions& o, Counters& n) {
  const float lane_y = lo.y() - 0.3f * o.road_width;
  for (int k = 0; k < 3; ++k) {
    const int pick = city.integer(0, 5);
    const SemanticClass kind = pick < 4    ? SemanticClass::kCar
                               : pick == 4 ? SemanticClass::kBus
                                           : SemanticClass::kTruck;
    add_vehicle(city, Vec3f(lo.x() + (k + 0.5f) * o.block_size / 3.0f, lane_y, 0.0f),
                city.uniform(-0.1f, 0.1f), kind, n.vehicle++);
  }
}

}  // namespace

void add_grid_city(Scene& scene, const GridCityOptions& o) {
  if (o.blocks_x <= 0 || o.blocks_y <= 0) throw_error("grid_city: blocks_x and blocks_y must be positive");
  if (!(o.block_size > 10.0f) || !(o.road_width > 2.0f))
    throw_error("grid_city: block_size must exceed 10 m and road_width 2 m");
  if (o.detail < 1 || o.detail > 8) throw_error("grid_city: detail must be in 1..8");
  CityBuilder city(scene, o.seed);
  const float pitch = o.block_size + o.road_width;
  const float extent_x = o.blocks_x * pitch + o.road_width, extent_y = o.blocks_y * pitch + o.road_width;
  const Vec3f origin(-0.5f * extent_x, -0.5f * extent_y, 0.0f);

  // Road surface under the whole grid; blocks sit on top of it as raised sidewalks.
  add_quad(city.object("road", Vec3f(0.08f, 0.08f, 0.09f)), origin, origin + Vec3f(extent_x, 0, 0),
           origin + Vec3f(extent_x, extent_y, 0), origin + Vec3f(0, extent_y, 0), kRoad);
  Counters n;
  for (int bx = 0; bx < o.blocks_x; ++bx)
    for (int by = 0; by < o.blocks_y; ++by) {
      const Vec3f lo = origin + Vec3f(o.road_width + bx * pitch, o.road_width + by * pitch, 0.0f);
      const Vec3f hi = lo + Vec3f(o.block_size, o.block_size, 0.15f);
      add_box(
          city.object("sidewalk_" + std::to_string(bx) + "_" + std::to_string(by), Vec3f(0.45f, 0.43f, 0.4f)),
          lo, hi, kSidewalk);
      add_buildings(city, lo, o, n);
      add_street_life(city, lo, o, n);
      add_lane_vehicles(city, lo, o, n);
    }
}

}  // namespace mapsim

#include "generators.hpp"

namespace mapsim {

void generate_grid_city(ConfigMap& section, Scene& scene) {
  GridCityOptions o;
  section.get("seed", o.seed);
  section.get("blocks_x", o.blocks_x, 1, 64);
  section.get("blocks_y", o.blocks_y, 1, 64);
  section.get("block_size", o.block_size, 10.5f, 1000.0f);
  section.get("road_width", o.road_width, 2.5f, 100.0f);
  section.get("detail", o.detail, 1, 8);
  add_grid_city(scene, o);
}

}  // namespace mapsim
