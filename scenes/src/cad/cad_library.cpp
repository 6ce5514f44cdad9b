// The class registry (ModelNet40's order) and the normalisation every model goes through.
#include "mapsim/scenes/cad_library.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "cad/generators.hpp"
#include "mapsim/common/error.hpp"

namespace mapsim {

namespace {

struct CadClass {
  std::string_view name;
  cad::CadGenerator make;
};

// The one list of classes: ids are positions in it, so it must stay in ModelNet40's order.
constexpr std::array<CadClass, kNumCadClasses> kRegistry = {{
    {"airplane", cad::make_airplane},
    {"bathtub", cad::make_bathtub},
    {"bed", cad::make_bed},
    {"bench", cad::make_bench},
    {"bookshelf", cad::make_bookshelf},
    {"bottle", cad::make_bottle},
    {"bowl", cad::make_bowl},
    {"car", cad::make_car},
    {"chair", cad::make_chair},
    {"cone", cad::make_cone},
    {"cup", cad::make_cup},
    {"curtain", cad::make_curtain},
    {"desk", cad::make_desk},
    {"door", cad::make_door},
    {"dresser", cad::make_dresser},
    {"flower_pot", cad::make_flower_pot},
    {"glass_box", cad::make_glass_box},
    {"guitar", cad::make_guitar},
    {"keyboard", cad::make_keyboard},
    {"lamp", cad::make_lamp},
    {"laptop", cad::make_laptop},
    {"mantel", cad::make_mantel},
    {"monitor", cad::make_monitor},
    {"night_stand", cad::make_night_stand},
    {"person", cad::make_person},
    {"piano", cad::make_piano},
    {"plant", cad::make_plant},
    {"radio", cad::make_radio},
    {"range_hood", cad::make_range_hood},
    {"sink", cad::make_sink},
    {"sofa", cad::make_sofa},
    {"stairs", cad::make_stairs},
    {"stool", cad::make_stool},
    {"table", cad::make_table},
    {"tent", cad::make_tent},
    {"toilet", cad::make_toilet},
    {"tv_stand", cad::make_tv_stand},
    {"vase", cad::make_vase},
    {"wardrobe", cad::make_wardrobe},
    {"xbox", cad::make_xbox},
}};

// Stream seed for one model, so that models are independent of each other and of generation order.
uint64_t mix(uint64_t a, uint64_t b) {
  cad::Rng rng(a ^ (b * 0xD1B54A32D192ED03ull + 0x8CB92BA72F3D8DD7ull));
  return rng.next();
}

// Drops triangles of area <= min_area and the vertices no triangle uses any more; true if any went.
bool drop_degenerate(CadModel& model, float min_area) {
  std::vector<Vec3u> kept;
  kept.reserve(model.triangles.size());
  for (const Vec3u& t : model.triangles) {
    const Vec3f &a = model.positions[t[0]], &b = model.positions[t[1]], &c = model.positions[t[2]];
    if (0.5f * (b - a).cross(c - a).norm() > min_area) kept.push_back(t);
  }
  std::vector<uint32_t> remap(model.positions.size(), UINT32_MAX);
  std::vector<Vec3f> used;
  for (Vec3u& t : kept)
    for (int k = 0; k < 3; ++k) {
      uint32_t& slot = remap[t[k]];
      if (slot == UINT32_MAX) {
        slot = static_cast<uint32_t>(used.size());
        used.push_back(model.positions[t[k]]);
      }
      t[k] = slot;
    }
  const bool dropped = kept.size() < model.triangles.size();
  model.positions = std::move(used);
  model.triangles = std::move(kept);
  return dropped;
}

}  // namespace

const std::array<std::string_view, kNumCadClasses>& modelnet40_classes() {
  static const std::array<std::string_view, kNumCadClasses> names = [] {
    std::array<std::string_view, kNumCadClasses> out;
    for (size_t i = 0; i < out.size(); ++i) out[i] = kRegistry[i].name;
    return out;
  }();
  return names;
}

int modelnet40_class_id(std::string_view name) {
  const auto& names = modelnet40_classes();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw_error("unknown ModelNet40 class '{}' (known: {})", name, fmt::join(names, ", "));
  return static_cast<int>(it - names.begin());
}

void normalize_to_unit_sphere(std::vector<Vec3f>& positions) {
  if (positions.empty()) return;
  Vec3f lo = positions.front(), hi = lo;
  for (const Vec3f& p : positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3f centre = 0.5f * (lo + hi);
  float radius = 0;
  for (const Vec3f& p : positions) radius = std::max(radius, (p - centre).norm());
  if (!(radius > 0)) return;
  for (Vec3f& p : positions) p = (p - centre) / radius;
}

CadModel make_cad_model(int class_id, int instance, uint64_t seed) {
  MAPSIM_CHECK(class_id >= 0 && class_id < kNumCadClasses);
  MAPSIM_CHECK_GE(instance, 0);
  cad::CadBuilder builder(mix(mix(seed, static_cast<uint64_t>(class_id)), static_cast<uint64_t>(instance)));
  kRegistry[class_id].make(builder);
  TriangleMesh mesh = builder.take();
  CadModel model{std::string(kRegistry[class_id].name), class_id, std::move(mesh.positions),
                 std::move(mesh.triangles)};
  // Degeneracy is judged at the final scale; dropping vertices can move the box, so repeat until a
  // pass over the normalised model drops nothing.
  do {
    normalize_to_unit_sphere(model.positions);
  } while (drop_degenerate(model, 1e-9f));
  MAPSIM_CHECK(!model.triangles.empty());
  for (const Vec3f& p : model.positions) MAPSIM_CHECK(p.allFinite());
  return model;
}

}  // namespace mapsim
