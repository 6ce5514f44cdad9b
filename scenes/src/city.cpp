#include "mapsim/scenes/city.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <unordered_map>

#include "generators.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/labels.hpp"
#include "mapsim/scenes/primitives.hpp"
#include "textures.hpp"

namespace mapsim {

namespace {

constexpr uint8_t kUnlabeled = class_id(SemanticClass::kUnlabeled);
constexpr uint8_t kPerson = class_id(SemanticClass::kPerson);
constexpr uint8_t kSidewalk = class_id(SemanticClass::kSidewalk);
constexpr uint8_t kRoad = class_id(SemanticClass::kRoad);
constexpr uint8_t kPole = class_id(SemanticClass::kPole);
constexpr uint8_t kBuilding = class_id(SemanticClass::kBuilding);
constexpr uint8_t kVegetation = class_id(SemanticClass::kVegetation);

constexpr float kKerb = 0.15f;  // sidewalk height above the road, metres

// ---- 2D geometry of the layout -------------------------------------------------------------------

double point_segment_distance(const Vec2d& p, const Vec2d& a, const Vec2d& b) {
  const Vec2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double cross(const Vec2d& a, const Vec2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double segment_segment_distance(const Vec2d& a, const Vec2d& b, const Vec2d& c, const Vec2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c),
               d4 = cross(d - c, b - c);
  if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

// An oriented rectangle: centre, unit axis u (v = u turned left), half extents along u and v.
struct Rect {
  Vec2d centre;
  Vec2d u;
  double half_u = 0, half_v = 0;

  Vec2d v() const { return {-u.y(), u.x()}; }
  std::array<Vec2d, 4> corners() const {  // counter-clockwise
    const Vec2d a = half_u * u, b = half_v * v();
    return {centre - a - b, centre + a - b, centre + a + b, centre - a + b};
  }
  bool contains(const Vec2d& p) const {
    const Vec2d d = p - centre;
    return std::abs(d.dot(u)) <= half_u && std::abs(d.dot(v())) <= half_v;
  }
  double radius() const { return std::hypot(half_u, half_v); }
  double yaw() const { return std::atan2(u.y(), u.x()); }
  Rect shrunk(double by_u, double by_v) const { return {centre, u, half_u - by_u, half_v - by_v}; }
};

double rect_segment_distance(const Rect& r, const Vec2d& a, const Vec2d& b) {
  if (r.contains(a) || r.contains(b)) return 0.0;
  const auto c = r.corners();
  double best = INFINITY;
  for (int i = 0; i < 4; ++i) best = std::min(best, segment_segment_distance(c[i], c[(i + 1) % 4], a, b));
  return best;
}

bool rects_overlap(const Rect& a, const Rect& b) {
  if ((a.centre - b.centre).norm() > a.radius() + b.radius()) return false;
  const auto ca = a.corners(), cb = b.corners();
  for (const Vec2d& axis : {a.u, a.v(), b.u, b.v()}) {
    double min_a = INFINITY, max_a = -INFINITY, min_b = INFINITY, max_b = -INFINITY;
    for (const auto& p : ca) min_a = std::min(min_a, p.dot(axis)), max_a = std::max(max_a, p.dot(axis));
    for (const auto& p : cb) min_b = std::min(min_b, p.dot(axis)), max_b = std::max(max_b, p.dot(axis));
    if (max_a < min_b || max_b < min_a) return false;
  }
  return true;
}

Vec3f lift(const Vec2d& p, float z) { return {static_cast<float>(p.x()), static_cast<float>(p.y()), z}; }

// Occupied footprints, hashed on a coarse grid so that overlap tests look only nearby.
class Footprints {
 public:
  bool overlaps(const Rect& r) const {
    for (const auto& key : cells(r))
      if (auto it = grid_.find(key); it != grid_.end())
        for (const int i : it->second)
          if (rects_overlap(r, rects_[i])) return true;
    return false;
  }
  void add(const Rect& r) {
    rects_.push_back(r);
    for (const auto& key : cells(r)) grid_[key].push_back(static_cast<int>(rects_.size() - 1));
  }

 private:
  static constexpr double kCell = 40.0;
  static std::vector<int64_t> cells(const Rect& r) {
    std::vector<int64_t> keys;
    const double rad = r.radius();
    const auto lo_x = static_cast<int64_t>(std::floor((r.centre.x() - rad) / kCell)),
               hi_x = static_cast<int64_t>(std::floor((r.centre.x() + rad) / kCell)),
               lo_y = static_cast<int64_t>(std::floor((r.centre.y() - rad) / kCell)),
               hi_y = static_cast<int64_t>(std::floor((r.centre.y() + rad) / kCell));
    for (int64_t x = lo_x; x <= hi_x; ++x)
      for (int64_t y = lo_y; y <= hi_y; ++y) keys.push_back(x * 1000003 + y);
    return keys;
  }
  std::vector<Rect> rects_;
  std::unordered_map<int64_t, std::vector<int>> grid_;
};

// ---- Mesh parts with texture coordinates ---------------------------------------------------------

void add_triangle(TriangleMesh& m, uint32_t a, uint32_t b, uint32_t c, uint8_t cls) {
  m.triangles.emplace_back(a, b, c);
  m.triangle_classes.push_back(cls);
}

uint32_t add_uv_vertex(TriangleMesh& m, const Vec3f& p, const Vec2f& uv) {
  if (m.uvs.size() != m.positions.size()) m.uvs.resize(m.positions.size(), Vec2f::Zero());
  m.positions.push_back(p);
  m.uvs.push_back(uv);
  return static_cast<uint32_t>(m.positions.size() - 1);
}

void add_uv_quad(TriangleMesh& m, const std::array<Vec3f, 4>& p, const std::array<Vec2f, 4>& uv,
                 uint8_t cls) {
  uint32_t i[4];
  for (int k = 0; k < 4; ++k) i[k] = add_uv_vertex(m, p[k], uv[k]);
  add_triangle(m, i[0], i[1], i[2], cls);
  add_triangle(m, i[0], i[2], i[3], cls);
}

// Walls of a vertical prism over `r` from z0 to z1, texture repeating every tile_u x tile_v metres;
// the flat top samples the texture at `roof_uv` (a plain wall texel).
void add_prism(TriangleMesh& m, const Rect& r, float z0, float z1, float tile_u, float tile_v, uint8_t cls,
               const Vec2f& roof_uv = Vec2f(0.01f, 0.99f)) {
  const auto c = r.corners();
  float along = 0.0f;
  for (int i = 0; i < 4; ++i) {
    const Vec2d a = c[i], b = c[(i + 1) % 4];
    const float len = static_cast<float>((b - a).norm());
    const float u0 = along / tile_u, u1 = (along + len) / tile_u;
    add_uv_quad(
        m, {lift(a, z0), lift(b, z0), lift(b, z1), lift(a, z1)},
        {Vec2f(u0, z0 / tile_v), Vec2f(u1, z0 / tile_v), Vec2f(u1, z1 / tile_v), Vec2f(u0, z1 / tile_v)},
        cls);
    along += len;
  }
  add_uv_quad(m, {lift(c[0], z1), lift(c[1], z1), lift(c[2], z1), lift(c[3], z1)},
              {roof_uv, roof_uv, roof_uv, roof_uv}, cls);
}

// A flat horizontal rectangle at height z, texture repeating every `tile` metres (world-aligned).
void add_flat(TriangleMesh& m, const Rect& r, float z, float tile, uint8_t cls) {
  const auto c = r.corners();
  std::array<Vec3f, 4> p;
  std::array<Vec2f, 4> uv;
  for (int k = 0; k < 4; ++k) {
    p[k] = lift(c[k], z);
    uv[k] = Vec2f(static_cast<float>(c[k].x() / tile), static_cast<float>(c[k].y() / tile));
  }
  add_uv_quad(m, p, uv, cls);
}

// A gable roof over `r`: the ridge runs along u at z0 + rise.
void add_gable_roof(TriangleMesh& m, const Rect& r, float z0, float rise, uint8_t cls) {
  const auto c = r.corners();
  const Vec2d ridge_a = r.centre - r.half_u * r.u, ridge_b = r.centre + r.half_u * r.u;
  const float slope = static_cast<float>(std::hypot(r.half_v, rise)) / 3.0f;  // texture courses every 3 m
  const float len = static_cast<float>(2 * r.half_u) / 3.0f;
  add_uv_quad(m, {lift(c[0], z0), lift(c[1], z0), lift(ridge_b, z0 + rise), lift(ridge_a, z0 + rise)},
              {Vec2f(0, 0), Vec2f(len, 0), Vec2f(len, slope), Vec2f(0, slope)}, cls);
  add_uv_quad(m, {lift(c[2], z0), lift(c[3], z0), lift(ridge_a, z0 + rise), lift(ridge_b, z0 + rise)},
              {Vec2f(0, 0), Vec2f(len, 0), Vec2f(len, slope), Vec2f(0, slope)}, cls);
  // Gable ends.
  for (const auto& [a, b, top] : {std::tuple{c[1], c[2], ridge_b}, std::tuple{c[3], c[0], ridge_a}}) {
    const uint32_t i0 = add_uv_vertex(m, lift(a, z0), Vec2f(0, 0)),
                   i1 = add_uv_vertex(m, lift(b, z0), Vec2f(1, 0)),
                   i2 = add_uv_vertex(m, lift(top, z0 + rise), Vec2f(0.5f, 1));
    add_triangle(m, i0, i1, i2, cls);
  }
}

// ---- The builder ---------------------------------------------------------------------------------

class CityBuilder {
 public:
  CityBuilder(Scene& scene, const RoadGraph& graph, const CityOptions& options)
      : scene_(scene),
        graph_(graph),
        o_(options),
        rng_(options.seed),
        next_instance_(scene.next_instance_id()) {
    asphalt_ = textures::noise(rng_, 0.12f);
    grass_ = textures::noise(rng_, 0.25f);
    paving_ = textures::paving(rng_);
    roof_ = textures::roof_tiles(rng_);
    for (int k = 0; k < 10; ++k) {
      const Vec3f wall = Vec3f(uniform(0.35f, 0.8f), uniform(0.3f, 0.7f), uniform(0.25f, 0.65f));
      const Vec3f glass = Vec3f(uniform(0.05f, 0.2f), uniform(0.1f, 0.25f), uniform(0.15f, 0.35f));
      facades_.push_back(textures::facade(rng_, wall, glass, 4, 4, uniform(0.4f, 0.85f)));
      shops_.push_back(textures::shop_front(rng_, wall, glass));
    }
  }

  CityStats build() {
    add_ground();
    for (const auto& e : graph_.edges) add_road(e);
    for (const auto& p : graph_.intersections()) add_intersection(p);
    for (const auto& e : graph_.edges)
      for (const int side : {-1, 1}) {
        add_sidewalk(e, side);
        add_lots(e, side);
        add_street_furniture(e, side);
        add_vehicles(e, side);
      }
    stats_.objects = next_instance_ - first_instance_;
    return stats_;
  }

 private:
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }
  double uniform_d(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  Vec3f vary(const Vec3f& c, float amount) {
    return (c + Vec3f(uniform(-amount, amount), uniform(-amount, amount), uniform(-amount, amount)))
        .cwiseMax(0.02f)
        .cwiseMin(0.95f);
  }

  uint16_t new_instance() {
    if (next_instance_ == UINT16_MAX)
      throw_error("city: more than {} objects (instance ids are 16-bit)", UINT16_MAX - 1);
    return next_instance_++;
  }

  // One part of object `instance` with its own material (an object may have several parts). The
  // reference is valid until the next part() call.
  TriangleMesh& part(uint16_t instance, const std::string& kind, const Vec3f& albedo,
                     const textures::Texture& texture = nullptr) {
    scene_.materials.push_back(Material{kind, albedo, texture});
    TriangleMesh& m = scene_.meshes.emplace_back();
    m.name = kind + "_" + std::to_string(instance);
    m.instance_id = instance;
    m.material = static_cast<uint32_t>(scene_.materials.size() - 1);
    return m;
  }

  double half_road(const RoadEdge& e) const { return 0.5 * road_width_m(e.region); }

  // Distance from a footprint to the nearest road corridor edge (kerb), over every edge of the graph.
  double clearance(const Rect& r) const {
    double best = INFINITY;
    for (const auto& f : graph_.edges)
      best = std::min(best, rect_segment_distance(r, f.from, f.to) - half_road(f));
    return best;
  }
  double clearance(const Vec2d& p) const {
    double best = INFINITY;
    for (const auto& f : graph_.edges)
      best = std::min(best, point_segment_distance(p, f.from, f.to) - half_road(f));
    return best;
  }

  void add_ground() {
    Vec2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    for (const auto& e : graph_.edges)
      for (const auto& p : {e.from, e.to}) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Vec2d margin(250, 250);
    const Rect ground{0.5 * (lo + hi), Vec2d(1, 0), 0.5 * (hi - lo).x() + margin.x(),
                      0.5 * (hi - lo).y() + margin.y()};
    add_flat(part(new_instance(), "ground", Vec3f(0.28f, 0.25f, 0.2f), grass_), ground, -0.02f, 11.0f,
             kUnlabeled);
  }

  void add_road(const RoadEdge& e) {
    const Vec2d d = (e.to - e.from).normalized();
    const double hw = half_road(e);
    const uint16_t id = new_instance();
    const Rect surface{0.5 * (e.from + e.to), d, 0.5 * e.length_m, hw};
    add_flat(part(id, "road", vary(Vec3f(0.09f, 0.09f, 0.1f), 0.02f), asphalt_), surface, 0.0f, 7.0f, kRoad);
    // Lane markings: dashed centre line and solid edge lines, between the intersections.
    TriangleMesh& paint = part(id, "road_marking", Vec3f(0.8f, 0.8f, 0.75f));
    const double trim = hw + o_.sidewalk_width_m;
    for (double t = trim; t + 3.0 < e.length_m - trim; t += 9.0)
      add_flat(paint, Rect{e.from + (t + 1.5) * d, d, 1.5, 0.08}, 0.02f, 1.0f, kRoad);
    if (e.length_m > 2 * trim)
      for (const int s : {-1, 1})
        add_flat(paint,
                 Rect{0.5 * (e.from + e.to) + s * (hw - 0.4) * Vec2d(-d.y(), d.x()), d,
                      0.5 * e.length_m - trim, 0.07},
                 0.02f, 1.0f, kRoad);
  }

  // A disc of asphalt over the junction, a little above the road quads so they do not fight.
  void add_intersection(const Vec2d& p) {
    double radius = 0;
    for (const int i : graph_.edges_at(p)) radius = std::max(radius, half_road(graph_.edges[i]));
    TriangleMesh& m = part(new_instance(), "intersection", Vec3f(0.09f, 0.09f, 0.1f), asphalt_);
    constexpr int kSides = 24;
    const uint32_t centre = add_uv_vertex(m, lift(p, 0.01f), (p / 7.0).cast<float>());
    for (int k = 0; k < kSides; ++k) {
      const double a = 2 * kPi * k / kSides;
      const Vec2d q = p + (radius + 0.5) * Vec2d(std::cos(a), std::sin(a));
      add_uv_vertex(m, lift(q, 0.01f), (q / 7.0).cast<float>());
    }
    for (int k = 0; k < kSides; ++k)
      add_triangle(m, centre, centre + 1 + k, centre + 1 + (k + 1) % kSides, kRoad);
    add_traffic_lights(p, radius);
  }

  void add_traffic_lights(const Vec2d& p, double radius) {
    const auto incident = graph_.edges_at(p);
    if (incident.size() < 3) return;
    for (const int i : incident) {
      const RoadEdge& e = graph_.edges[i];
      const Vec2d away = ((e.from - p).norm() < 0.01 ? (e.to - e.from) : (e.from - e.to)).normalized();
      const Vec2d right(away.y(), -away.x());
      const Vec2d base = p + (radius + 1.5) * away + (half_road(e) + 0.8) * right;
      if (clearance(base) < 0.3) continue;
      const uint16_t id = new_instance();
      TriangleMesh& m = part(id, "traffic_light", Vec3f(0.15f, 0.15f, 0.15f));
      add_cylinder(m, lift(base, kKerb), 0.1f, 5.0f, kPole, 8 * o_.detail);
      const Vec2d head = base - 0.4 * right;
      add_box(m, lift(head, 0.0f) + Vec3f(-0.2f, -0.2f, 4.2f), lift(head, 0.0f) + Vec3f(0.2f, 0.2f, 5.2f),
              kPole, static_cast<float>(std::atan2(away.y(), away.x())));
      ++stats_.poles;
    }
  }

  // Runs along the sidewalk strip that stay off every other road, sampled every metre.
  void add_sidewalk(const RoadEdge& e, int side) {
    const Vec2d d = (e.to - e.from).normalized(), n = side * Vec2d(-d.y(), d.x());
    const double hw = half_road(e), sw = o_.sidewalk_width_m;
    const auto free_at = [&](double t) {
      const Vec2d q = e.from + t * d + (hw + 0.5 * sw) * n;
      for (const auto& f : graph_.edges)
        if (f.index != e.index && point_segment_distance(q, f.from, f.to) < half_road(f) + 0.5 * sw)
          return false;
      return true;
    };
    double run_start = -1;
    for (double t = 0.0; t <= e.length_m + 0.5; t += 1.0) {
      const bool ok = t <= e.length_m && free_at(t);
      if (ok && run_start < 0) run_start = t;
      if (!ok && run_start >= 0) {
        const double run_end = t - 1.0;
        if (run_end - run_start >= 2.0) {
          const Rect strip{e.from + 0.5 * (run_start + run_end) * d + (hw + 0.5 * sw) * n, d,
                           0.5 * (run_end - run_start) + 0.5, 0.5 * sw};
          TriangleMesh& m = part(new_instance(), "sidewalk", vary(Vec3f(0.42f, 0.4f, 0.37f), 0.05f), paving_);
          add_prism(m, strip, 0.0f, kKerb, 2.0f, 2.0f, kSidewalk, Vec2f(0.3f, 0.3f));
          add_flat(m, strip, kKerb + 0.001f, 2.0f, kSidewalk);  // the paved top, tiled
        }
        run_start = -1;
      }
    }
  }

  // Lots in rows behind the sidewalk, each filled by its region's style.
  void add_lots(const RoadEdge& e, int side) {
    const Vec2d d = (e.to - e.from).normalized(), n = side * Vec2d(-d.y(), d.x());
    const double hw = half_road(e), sw = o_.sidewalk_width_m;
    struct Style {
      double frontage_lo, frontage_hi, depth_lo, depth_hi, setback;
      int rows;
    };
    const Style style = e.region == Region::kSkyscraper ? Style{26, 42, 26, 40, 3.0, 4}
                        : e.region == Region::kShopping ? Style{14, 24, 14, 22, 0.5, 3}
                                                        : Style{16, 22, 26, 32, 0.5, 2};
    for (int row = 0; row < style.rows; ++row) {
      double t = uniform_d(0, 6);
      double offset = hw + sw + style.setback + row * (style.depth_hi + 4.0);
      while (t < e.length_m) {
        const double frontage = uniform_d(style.frontage_lo, style.frontage_hi);
        const double depth = uniform_d(style.depth_lo, style.depth_hi);
        const Rect lot{e.from + (t + 0.5 * frontage) * d + (offset + 0.5 * depth) * n, d, 0.5 * frontage,
                       0.5 * depth};
        t += frontage + uniform_d(2.0, 6.0);
        if (clearance(lot) < sw + 0.25 || lots_.overlaps(lot)) continue;
        lots_.add(lot);
        if (e.region == Region::kSuburban)
          add_house(lot, n);
        else if (chance(o_.park_fraction))
          add_park(lot);
        else if (e.region == Region::kSkyscraper)
          add_tower(lot);
        else
          add_shop_block(lot);
      }
    }
  }

  void add_tower(const Rect& lot) {
    const uint16_t id = new_instance();
    const float height = uniform(40.0f, 200.0f);
    const auto& facade = facades_[integer(0, static_cast<int>(facades_.size()) - 1)];
    TriangleMesh& m = part(id, "tower", Vec3f::Ones(), facade);
    const float floor_h = uniform(3.2f, 4.0f), bay = uniform(2.5f, 4.0f);
    // Setbacks: up to three tiers, each narrower and a fraction of the height.
    Rect tier = lot.shrunk(1.5, 1.5);
    float z = 0.0f;
    const int tiers = height > 90.0f ? integer(2, 3) : integer(1, 2);
    for (int k = 0; k < tiers; ++k) {
      const float top = k == tiers - 1 ? height : z + height * uniform(0.45f, 0.65f) * (1.0f - z / height);
      add_prism(m, tier, z, top, 4 * bay, 4 * floor_h, kBuilding);
      z = top;
      tier = tier.shrunk(tier.half_u * uniform(0.12f, 0.25f), tier.half_v * uniform(0.12f, 0.25f));
    }
    // Rooftop plant.
    TriangleMesh& roof = part(id, "tower_roof", vary(Vec3f(0.35f, 0.35f, 0.36f), 0.05f));
    const Rect plant = tier.shrunk(tier.half_u * 0.4, tier.half_v * 0.4);
    add_box(roof, lift(plant.centre, z) - Vec3f(float(plant.half_u), float(plant.half_v), 0),
            lift(plant.centre, z) + Vec3f(float(plant.half_u), float(plant.half_v), 3.0f), kBuilding,
            static_cast<float>(plant.yaw()));
    ++stats_.buildings;
  }

  void add_shop_block(const Rect& lot) {
    const uint16_t id = new_instance();
    const float height = uniform(10.0f, 40.0f);
    const int pick = integer(0, static_cast<int>(facades_.size()) - 1);
    const Rect body = lot.shrunk(0.5, 0.5);
    TriangleMesh& upper = part(id, "shop_block", Vec3f::Ones(), facades_[pick]);
    add_prism(upper, body, 4.5f, height, 4 * uniform(2.8f, 3.6f), 4 * uniform(3.0f, 3.6f), kBuilding);
    TriangleMesh& front = part(id, "shop_front", Vec3f::Ones(), shops_[pick]);
    add_prism(front, body, 0.0f, 4.5f, uniform(6.0f, 10.0f), 4.5f, kBuilding, Vec2f(0.01f, 0.3f));
    // An awning over the shop fronts, sticking out on every side.
    TriangleMesh& awning = part(id, "awning", vary(Vec3f(0.5f, 0.15f, 0.1f), 0.3f));
    const Rect a = body.shrunk(-1.2, -1.2);
    add_box(awning, lift(a.centre, 3.6f) - Vec3f(float(a.half_u), float(a.half_v), 0),
            lift(a.centre, 3.6f) + Vec3f(float(a.half_u), float(a.half_v), 0.25f), kBuilding,
            static_cast<float>(a.yaw()));
    ++stats_.buildings;
  }

  void add_house(const Rect& lot, const Vec2d& away_from_road) {
    // Garden: lawn over the lot, the house towards the road, trees and a hedge behind.
    add_flat(part(new_instance(), "lawn", vary(Vec3f(0.18f, 0.32f, 0.1f), 0.04f), grass_), lot, 0.03f, 5.0f,
             kVegetation);
    const uint16_t id = new_instance();
    const double width = std::min(lot.half_u - 1.5, double(uniform(4.5f, 6.5f)));
    const double depth = uniform(4.0f, 5.5f);
    const Vec2d front = lot.centre - (lot.half_v - depth - uniform(3.0f, 5.0f)) * away_from_road;
    const Rect body{front, lot.u, width, depth};
    const int storeys = integer(1, 3);
    const float top = 3.0f * float(storeys);
    const auto& facade = facades_[integer(0, static_cast<int>(facades_.size()) - 1)];
    add_prism(part(id, "house", Vec3f::Ones(), facade), body, 0.0f, top, 4 * 2.8f, 4 * 3.0f, kBuilding);
    add_gable_roof(part(id, "house_roof", vary(Vec3f(0.4f, 0.15f, 0.1f), 0.12f), roof_),
                   body.shrunk(-0.4, -0.4), top, uniform(1.8f, 3.5f), kBuilding);
    ++stats_.buildings;
    const int trees = integer(1, 3);
    for (int k = 0; k < trees; ++k) {
      const Vec2d at = lot.centre + uniform_d(-0.7, 0.7) * lot.half_u * lot.u +
                       uniform_d(0.35, 0.8) * lot.half_v * away_from_road;
      add_tree(at, 0.03f);
    }
    if (chance(0.5)) {  // a hedge along the back of the garden
      const Rect hedge{lot.centre + (lot.half_v - 0.5) * away_from_road, lot.u, lot.half_u - 0.5, 0.4};
      TriangleMesh& h = part(new_instance(), "hedge", vary(Vec3f(0.1f, 0.25f, 0.06f), 0.04f));
      add_box(h, lift(hedge.centre, 0.0f) - Vec3f(float(hedge.half_u), float(hedge.half_v), 0),
              lift(hedge.centre, 0.0f) + Vec3f(float(hedge.half_u), float(hedge.half_v), 1.4f), kVegetation,
              static_cast<float>(hedge.yaw()));
    } else {  // a low fence (unlabeled, as in the reference)
      const Rect fence{lot.centre + (lot.half_v - 0.2) * away_from_road, lot.u, lot.half_u - 0.2, 0.05};
      TriangleMesh& f = part(new_instance(), "fence", vary(Vec3f(0.5f, 0.45f, 0.38f), 0.1f));
      add_box(f, lift(fence.centre, 0.0f) - Vec3f(float(fence.half_u), float(fence.half_v), 0),
              lift(fence.centre, 0.0f) + Vec3f(float(fence.half_u), float(fence.half_v), 1.0f), kUnlabeled,
              static_cast<float>(fence.yaw()));
    }
  }

  void add_park(const Rect& lot) {
    add_flat(part(new_instance(), "park_lawn", vary(Vec3f(0.16f, 0.3f, 0.09f), 0.04f), grass_), lot, 0.03f,
             5.0f, kVegetation);
    const int trees = static_cast<int>(lot.half_u * lot.half_v / 40.0) + 1;
    for (int k = 0; k < trees; ++k)
      add_tree(lot.centre + uniform_d(-0.8, 0.8) * lot.half_u * lot.u +
                   uniform_d(-0.8, 0.8) * lot.half_v * lot.v(),
               0.03f);
    const Vec2d bench = lot.centre + 0.3 * lot.half_u * lot.u;
    add_box(part(new_instance(), "bench", Vec3f(0.35f, 0.22f, 0.12f)),
            lift(bench, 0.0f) - Vec3f(0.9f, 0.25f, 0), lift(bench, 0.0f) + Vec3f(0.9f, 0.25f, 0.5f),
            kUnlabeled, static_cast<float>(lot.yaw()));
  }

  void add_tree(const Vec2d& at, float ground) {
    const uint16_t id = new_instance();
    const float height = uniform(4.0f, 9.0f), crown = uniform(1.5f, 3.2f);
    add_cylinder(part(id, "trunk", Vec3f(0.2f, 0.13f, 0.07f)), lift(at, ground), 0.15f + 0.02f * height,
                 height - crown, kVegetation, 6 * o_.detail);
    TriangleMesh& leaves = part(id, "crown", vary(Vec3f(0.1f, 0.26f, 0.06f), 0.05f), grass_);
    if (chance(0.3))  // a conifer
      add_cone(leaves, lift(at, ground + 0.4f * height), crown, 0.7f * height, kVegetation, 10 * o_.detail);
    else
      add_sphere(leaves, lift(at, ground + height - crown), crown, kVegetation, 6 * o_.detail,
                 10 * o_.detail);
    ++stats_.trees;
  }

  void add_person(const Vec2d& at, float yaw) {
    const uint16_t id = new_instance();
    const float s = uniform(0.9f, 1.1f);
    const Vec3f clothes = vary(Vec3f(0.3f, 0.25f, 0.3f), 0.25f);
    TriangleMesh& body = part(id, "person", clothes);
    const Vec3f base = lift(at, kKerb);
    const Vec2d side(-std::sin(yaw), std::cos(yaw));
    for (const int k : {-1, 1}) {  // legs
      const Vec3f leg = base + lift(0.11 * k * side, 0.0f);
      add_box(body, leg - Vec3f(0.07f, 0.07f, 0) * s, leg + Vec3f(0.07f, 0.07f, 0.85f * s), kPerson, yaw);
    }
    add_box(body, base - Vec3f(0.14f, 0.22f, -0.85f) * s, base + Vec3f(0.14f, 0.22f, 1.45f) * s, kPerson,
            yaw);
    for (const int k : {-1, 1}) {  // arms
      const Vec3f arm = base + lift(0.29 * s * k * side, 0.0f);
      add_box(body, arm - Vec3f(0.05f, 0.05f, -0.8f) * s, arm + Vec3f(0.05f, 0.05f, 1.42f) * s, kPerson, yaw);
    }
    add_sphere(part(id, "head", vary(Vec3f(0.6f, 0.42f, 0.3f), 0.2f)), base + Vec3f(0, 0, 1.6f * s),
               0.12f * s, kPerson, 5 * o_.detail, 8 * o_.detail);
    ++stats_.people;
  }

  void add_street_furniture(const RoadEdge& e, int side) {
    const Vec2d d = (e.to - e.from).normalized(), n = side * Vec2d(-d.y(), d.x());
    const double hw = half_road(e), sw = o_.sidewalk_width_m;
    const double trim = hw + sw + 2.0;
    const auto on_sidewalk = [&](double t, double offset, double room) {
      const Vec2d p = e.from + t * d + offset * n;
      return t > trim && t < e.length_m - trim && clearance(p) > room ? std::optional<Vec2d>(p)
                                                                      : std::nullopt;
    };
    for (double t = uniform_d(5, 25); t < e.length_m; t += uniform_d(25, 35))  // street lights at the kerb
      if (const auto p = on_sidewalk(t, hw + 0.5, 0.3)) {
        TriangleMesh& m = part(new_instance(), "street_light", Vec3f(0.25f, 0.25f, 0.27f));
        add_cylinder(m, lift(*p, kKerb), 0.1f, 7.5f, kPole, 8 * o_.detail);
        const Vec2d arm_end = *p - 1.6 * n;
        add_box(m, lift(0.5 * (*p + arm_end), 7.3f) - Vec3f(0.8f, 0.06f, 0),
                lift(0.5 * (*p + arm_end), 7.3f) + Vec3f(0.8f, 0.06f, 0.12f), kPole,
                static_cast<float>(std::atan2(n.y(), n.x())));
        ++stats_.poles;
      }
    if (e.region != Region::kSkyscraper || chance(0.3))
      for (double t = uniform_d(8, 18); t < e.length_m; t += uniform_d(12, 20))  // street trees
        if (const auto p = on_sidewalk(t, hw + 0.6 * sw, 1.0)) add_tree(*p, kKerb);
    const double rate = o_.people_per_100m * (e.region == Region::kShopping   ? 2.0
                                              : e.region == Region::kSuburban ? 0.3
                                                                              : 1.0);
    const int people = static_cast<int>(std::lround(rate * e.length_m / 100.0 * uniform_d(0.6, 1.4)));
    for (int k = 0; k < people; ++k)
      if (const auto p = on_sidewalk(uniform_d(0, e.length_m), hw + uniform_d(0.8, sw - 0.5), 0.5))
        add_person(*p, uniform(0.0f, 2.0f * float(kPi)));
  }

  void add_vehicle(const Vec2d& centre, const Vec2d& dir, SemanticClass kind) {
    const uint16_t id = new_instance();
    const uint8_t cls = class_id(kind);
    const float yaw = static_cast<float>(std::atan2(dir.y(), dir.x()));
    const Vec3f c = lift(centre, 0.0f);
    const Vec3f paint = kind == SemanticClass::kCar   ? vary(Vec3f(0.4f, 0.4f, 0.4f), 0.38f)
                        : kind == SemanticClass::kBus ? vary(Vec3f(0.7f, 0.55f, 0.1f), 0.2f)
                                                      : vary(Vec3f(0.6f, 0.6f, 0.62f), 0.3f);
    // Parts by index: creating the second part may move the first in scene_.meshes.
    part(id, class_name(kind), paint);
    const size_t body = scene_.meshes.size() - 1;
    part(id, std::string(class_name(kind)) + "_glass", Vec3f(0.03f, 0.04f, 0.05f));
    const size_t dark = scene_.meshes.size() - 1;
    const Vec2d side(-dir.y(), dir.x());
    const auto box = [&](size_t mesh, const Vec2d& offset, float hl, float hwid, float z0, float z1) {
      const Vec3f o = c + lift(offset, 0.0f);
      add_box(scene_.meshes[mesh], o - Vec3f(hl, hwid, -z0), o + Vec3f(hl, hwid, z1), cls, yaw);
    };
    if (kind == SemanticClass::kCar) {
      const float len = uniform(3.9f, 4.9f), width = uniform(1.7f, 1.95f), height = uniform(1.35f, 1.7f);
      box(body, Vec2d::Zero(), 0.5f * len, 0.5f * width, 0.3f, 0.45f * height + 0.3f);
      box(dark, -0.05 * len * dir, 0.28f * len, 0.45f * width, 0.45f * height + 0.3f, height);
      for (const double a : {-0.33, 0.33})
        for (const double b : {-0.5, 0.5})
          box(dark, a * len * dir + b * width * side, 0.33f, 0.12f, 0.0f, 0.66f);
    } else if (kind == SemanticClass::kBus) {
      const float len = uniform(10.5f, 12.5f);
      box(body, Vec2d::Zero(), 0.5f * len, 1.25f, 0.35f, 3.2f);
      box(dark, Vec2d::Zero(), 0.5f * len - 0.6f, 1.27f, 1.6f, 2.6f);  // window band
    } else {
      const float cargo = uniform(5.0f, 8.0f);
      box(body, -1.3 * dir, 0.5f * cargo, 1.2f, 0.5f, uniform(3.2f, 3.9f));
      box(dark, (0.5 * cargo - 0.2) * dir, 1.1f, 1.15f, 0.5f, 2.9f);  // cab
    }
    ++stats_.vehicles;
  }

  static const char* class_name(SemanticClass kind) { return kClassNames[class_id(kind)].data(); }

  void add_vehicles(const RoadEdge& e, int side) {
    const Vec2d d = (e.to - e.from).normalized(), n = side * Vec2d(-d.y(), d.x());
    const double hw = half_road(e);
    const double trim = hw + o_.sidewalk_width_m + 3.0;
    const double region_rate = e.region == Region::kShopping   ? 1.5
                               : e.region == Region::kSuburban ? 0.5
                                                               : 1.0;
    const Vec2d heading = side < 0 ? d : Vec2d(-d);  // drive on the right
    // Two rows per side: the driving lane at the middle of the half road and the parking row at the kerb.
    for (const double offset : {0.5 * hw, hw - 1.2}) {
      const bool parked = offset > 0.5 * hw;
      double t = trim + uniform_d(0, 10);
      while (t < e.length_m - trim) {
        const int pick = integer(0, 19);
        const SemanticClass kind = pick < 16   ? SemanticClass::kCar
                                   : pick < 18 ? SemanticClass::kBus
                                               : SemanticClass::kTruck;
        const double length = kind == SemanticClass::kCar ? 5.0 : 12.5;
        if (t + length > e.length_m - trim) break;
        const Vec2d centre = e.from + (t + 0.5 * length) * d + offset * n;
        // The reference graph has nearly overlapping roads: keep every road's centre line clear.
        const Rect footprint{centre, d, 0.5 * length, 1.3};
        const bool clear = std::all_of(graph_.edges.begin(), graph_.edges.end(), [&](const RoadEdge& f) {
          return f.index == e.index || rect_segment_distance(footprint, f.from, f.to) > 0.5;
        });
        if (clear && chance(std::min(0.9, o_.vehicles_per_100m * region_rate * (parked ? 0.12 : 0.08))))
          add_vehicle(centre, heading, parked && kind == SemanticClass::kBus ? SemanticClass::kCar : kind);
        t += length + uniform_d(1.0, 4.0);
      }
    }
  }

  Scene& scene_;
  const RoadGraph& graph_;
  CityOptions o_;
  std::mt19937_64 rng_;
  uint16_t next_instance_;
  const uint16_t first_instance_ = next_instance_;
  textures::Texture asphalt_, grass_, paving_, roof_;
  std::vector<textures::Texture> facades_, shops_;
  Footprints lots_;
  CityStats stats_;
};

}  // namespace

double road_width_m(Region region) {
  switch (region) {
    case Region::kSkyscraper:
      return 16.0;
    case Region::kShopping:
      return 14.0;
    case Region::kSuburban:
      return 10.0;
  }
  return 12.0;
}

CityStats add_city(Scene& scene, const RoadGraph& graph, const CityOptions& options) {
  if (options.detail < 1 || options.detail > 8)
    throw_error("city: detail {} is outside 1..8", options.detail);
  if (!(options.sidewalk_width_m >= 1.5 && options.sidewalk_width_m <= 20))
    throw_error("city: sidewalk_width_m {} is outside [1.5, 20]", options.sidewalk_width_m);
  return CityBuilder(scene, graph, options).build();
}

void generate_city(ConfigMap& section, Scene& scene) {
  CityOptions o;
  std::string graph = "reference";
  section.get("graph", graph);
  section.get("seed", o.seed);
  section.get("sidewalk_width_m", o.sidewalk_width_m, 1.5, 20.0);
  section.get("people_per_100m", o.people_per_100m, 0.0, 100.0);
  section.get("vehicles_per_100m", o.vehicles_per_100m, 0.0, 100.0);
  section.get("park_fraction", o.park_fraction, 0.0, 1.0);
  section.get("detail", o.detail, 1, 8);
  int grid_nx = 3, grid_ny = 3;
  double grid_spacing = 120.0;
  section.get("grid_nx", grid_nx, 2, 100);
  section.get("grid_ny", grid_ny, 2, 100);
  section.get("grid_spacing_m", grid_spacing, 20.0, 2000.0);
  const RoadGraph road_graph =
      graph == "reference" ? reference_road_graph()
      : graph == "grid"    ? grid_road_graph(grid_nx, grid_ny, grid_spacing)
                           : load_road_graph(std::filesystem::path(section.file()).parent_path() / graph);
  add_city(scene, road_graph, o);
}

}  // namespace mapsim
