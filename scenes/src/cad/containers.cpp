// Vessels and fixtures, mostly solids of revolution from random profiles; metres, z up, front -y.
#include <algorithm>
#include <cmath>

#include "cad/generators.hpp"

namespace mapsim::cad {

namespace {

// A (radius, height) profile drawn as a pen path.
class Profile {
 public:
  Profile& to(float r, float z) {
    points_.emplace_back(r, z);
    return *this;
  }
  // Eased in radius, linear in height: vertical tangents at both ends (a bottle's shoulder).
  Profile& ease_to(float r, float z, int samples = 8) {
    const Vec2f a = points_.back();
    for (int k = 1; k <= samples; ++k) {
      const float t = float(k) / float(samples), s = 0.5f - 0.5f * std::cos(float(kPi) * t);
      points_.emplace_back(a.x() + (r - a.x()) * s, a.y() + (z - a.y()) * t);
    }
    return *this;
  }
  const std::vector<Vec2f>& points() const { return points_; }

 private:
  std::vector<Vec2f> points_;
};

// A ring with a rectangular cross-section (a lampshade, a toilet seat), r_bottom to r_top across z0..z1.
std::vector<Vec2f> ring_profile(float r_bottom, float r_top, float z0, float z1, float thickness) {
  return {{r_bottom, z0}, {r_top, z1}, {r_top - thickness, z1}, {r_bottom - thickness, z0}, {r_bottom, z0}};
}

// A flower pot of top radius r and height h with a rim band and soil; returns the soil height.
float pot(CadBuilder& b, float r, float h) {
  const float bottom = b.uniform(0.6f, 0.85f) * r, rim = b.uniform(0.0f, 0.18f) * h;
  Profile wall;
  wall.to(bottom, 0);
  if (rim > 0.02f * h)
    wall.to(0.95f * r, h - rim).to(r, h - rim).to(r, h);
  else
    wall.to(r, h);
  const bool square = b.chance(0.25f);
  // Four segments turned by 45 degrees make a square pot with the same profile.
  const Affine3f xf = square ? Affine3f(rot_z(float(kPi / 4))) : Affine3f::Identity();
  const int segments = square ? 4 : 28;
  b.lathe(vessel_profile(wall.points(), 0.06f * r, 0.1f * h), segments, xf);
  const float soil = b.uniform(0.75f, 0.92f) * h;
  const float soil_r = radius_at(wall.points(), soil) - 0.06f * r;
  b.lathe(closed_profile(std::vector<Vec2f>{{soil_r, soil - 0.02f * h}, {soil_r, soil}}), segments, xf);
  if (!square && b.chance(0.3f)) {
    const Vec2f dish[] = {{0, 0},
                          {1.3f * bottom, 0},
                          {1.35f * bottom, 0.08f * h},
                          {1.25f * bottom, 0.08f * h},
                          {1.2f * bottom, 0.03f * h},
                          {0, 0.03f * h}};
    b.lathe(dish, 28, Affine3f(Eigen::Translation3f(0, 0, -0.03f * h)));
  }
  return soil;
}

// A leaf from `base` towards azimuth `az` at elevation `el`, drooping under its own weight.
void leaf(CadBuilder& b, const Vec3f& base, float az, float el, float length, float width, float droop) {
  const Vec3f out(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
  const Vec3f side(-std::sin(az), std::cos(az), 0);
  b.sheet(
      [&](float u, float v) {
        const float half = width * (std::pow(std::sin(float(kPi) * (0.08f + 0.9f * u)), 0.7f) + 0.04f);
        // A slight V across the blade, as real leaves fold along the midrib.
        const float fold = 0.15f * half * std::abs(2.0f * v - 1.0f);
        return base + length * u * out - droop * length * u * u * Vec3f::UnitZ() +
               (2.0f * v - 1.0f) * half * side + fold * Vec3f::UnitZ();
      },
      8, 2, 0.004f + 0.01f * width);
}

// A pipe rising from `base` by `rise` and arching forward (-y) by `reach`: a tap's spout.
void spout(CadBuilder& b, const Vec3f& base, float rise, float reach, float radius) {
  std::vector<Vec3f> path{base};
  for (int k = 0; k <= 6; ++k) {
    const float a = float(kPi) * float(k) / 6.0f;
    path.push_back(base + Vec3f(0, -0.5f * reach * (1 - std::cos(a)), rise + 0.5f * reach * std::sin(a)));
  }
  path.push_back(path.back() - Vec3f(0, 0, 0.3f * rise));
  b.tube(path, radius, 8);
}

}  // namespace

void make_bottle(CadBuilder& b) {
  const float r = b.uniform(0.03f, 0.05f), body = b.uniform(2.5f, 6.0f) * r;
  const float neck_r = b.uniform(0.25f, 0.45f) * r, shoulder = b.uniform(0.3f, 2.5f) * r,
              neck = b.uniform(0.6f, 3.5f) * r;
  Profile wall;
  wall.to(0.9f * r, 0).to(r, 0.08f * r);
  if (b.chance(0.25f))  // a bellied jug
    wall.ease_to(b.uniform(1.1f, 1.4f) * r, 0.5f * body, 6).ease_to(r, body, 6);
  else
    wall.to(r, body);
  const float top = body + shoulder + neck;
  wall.ease_to(neck_r, body + shoulder, 10).to(neck_r, top - 0.4f * neck_r);
  if (b.chance(0.5f))  // a screw cap
    wall.to(1.25f * neck_r, top - 0.4f * neck_r).to(1.25f * neck_r, top + 0.8f * neck_r);
  else
    wall.to(1.15f * neck_r, top - 0.3f * neck_r).to(1.15f * neck_r, top);
  b.lathe(closed_profile(wall.points()), b.chance(0.15f) ? b.integer(6, 8) : 32);
}

void make_bowl(CadBuilder& b) {
  const float r = b.uniform(0.07f, 0.15f), depth = b.uniform(0.3f, 0.6f) * r,
              base = b.uniform(0.3f, 0.55f) * r;
  const float e = b.uniform(0.7f, 1.4f), foot = b.chance(0.5f) ? b.uniform(0.05f, 0.12f) * r : 0.0f;
  Profile wall;
  if (foot > 0) wall.to(0.8f * base, 0).to(0.8f * base, foot);
  for (int k = 0; k <= 10; ++k) {
    const float a = 0.5f * float(kPi) * float(k) / 10.0f;
    wall.to(base + (r - base) * std::sin(a), foot + depth * std::pow(1.0f - std::cos(a) + 1e-6f, e));
  }
  if (b.chance(0.3f)) wall.to(1.08f * r, foot + depth + 0.03f * r);
  const float thickness = b.uniform(0.04f, 0.08f) * r;
  b.lathe(vessel_profile(wall.points(), thickness, 0.06f * r + foot), b.chance(0.15f) ? 8 : 36);
}

void make_cup(CadBuilder& b) {
  const int kind = b.integer(0, 2);  // mug, teacup, tumbler
  const float r = b.uniform(0.035f, 0.05f);
  const float h = kind == 1 ? b.uniform(1.0f, 1.4f) * r : b.uniform(1.8f, 3.0f) * r;
  const float bottom = kind == 0 ? b.uniform(0.85f, 1.0f) * r : b.uniform(0.55f, 0.75f) * r;
  Profile wall;
  wall.to(bottom, 0);
  if (kind == 1)
    wall.ease_to(r, h, 8);
  else
    wall.to(r, h);
  b.lathe(vessel_profile(wall.points(), 0.08f * r, 0.1f * r), 32);
  if (kind != 2 || b.chance(0.15f)) {
    // A C-shaped handle on +x whose ends sink into the wall.
    const float z0 = b.uniform(0.15f, 0.3f) * h, z1 = b.uniform(0.7f, 0.88f) * h,
                reach = b.uniform(0.35f, 0.7f) * r;
    const float wall_r = radius_at(wall.points(), 0.5f * (z0 + z1));
    std::vector<Vec3f> path;
    for (int k = 0; k <= 10; ++k) {
      const float a = float(kPi) * (float(k) / 10.0f - 0.5f);
      path.emplace_back(0.9f * wall_r + reach * std::cos(a), 0,
                        0.5f * (z0 + z1) - 0.5f * (z1 - z0) * std::sin(a));
    }
    b.tube(path, b.uniform(0.08f, 0.15f) * (z1 - z0), 8);
  }
  if (kind == 1 && b.chance(0.6f)) {
    const Vec2f saucer[] = {{0, -0.05f * r},      {1.8f * r, -0.05f * r}, {1.9f * r, 0.1f * r},
                            {1.7f * r, 0.1f * r}, {1.0f * r, 0.0f},       {0, 0.0f}};
    b.lathe(saucer, 36);
  }
}

void make_vase(CadBuilder& b) {
  const float h = 1.0f, r0 = b.uniform(0.12f, 0.3f);
  const float belly_z = b.uniform(0.2f, 0.55f), belly_r = b.uniform(0.2f, 0.45f);
  const float neck_z = b.uniform(0.7f, 0.9f), neck_r = b.uniform(0.06f, 0.2f);
  const Vec2f control[] = {
      {0.9f * r0, 0}, {r0, 0.03f}, {belly_r, belly_z}, {neck_r, neck_z}, {neck_r * b.uniform(1.0f, 1.9f), h}};
  const std::vector<Vec2f> wall = smooth_curve(control, 8);
  b.lathe(vessel_profile(wall, 0.02f, 0.05f), b.chance(0.15f) ? b.integer(6, 10) : 32);
  if (b.chance(0.2f)) {
    // Amphora handles from the neck down to the shoulder.
    const float z_top = 0.5f * (neck_z + h), z_low = 0.5f * (belly_z + neck_z);
    const float r_top = radius_at(wall, z_top), r_low = radius_at(wall, z_low);
    for (float s : {-1.0f, 1.0f}) {
      const Vec3f path[] = {{s * (r_top - 0.01f), 0, z_top},
                            {s * (r_top + 0.12f), 0, z_top},
                            {s * (std::max(r_top, r_low) + 0.1f), 0, 0.5f * (z_top + z_low)},
                            {s * (r_low - 0.01f), 0, z_low}};
      b.tube(path, 0.02f, 8);
    }
  }
}

void make_cone(CadBuilder& b) {
  const float r = b.uniform(0.12f, 0.2f), h = b.uniform(2.0f, 4.0f) * r;
  if (b.chance(0.35f)) {
    // A plain geometric cone, sometimes truncated.
    const float tip = b.chance(0.3f) ? b.uniform(0.05f, 0.3f) * r : 0.0f;
    b.lathe(closed_profile(std::vector<Vec2f>{{r, 0}, {tip, h}}), b.integer(24, 48));
    return;
  }
  // A traffic cone: a square base plate, a tapered body with reflective bands standing proud.
  const float plate = b.uniform(1.25f, 1.6f) * r, plate_t = b.uniform(0.03f, 0.08f) * h;
  b.box({-plate, -plate, 0}, {plate, plate, plate_t});
  const float top = b.uniform(0.1f, 0.22f) * r;
  b.lathe(closed_profile(std::vector<Vec2f>{{r, plate_t}, {top, h}, {0.8f * top, h + 0.02f * h}}), 28);
  const int bands = b.integer(0, 2);
  for (int i = 0; i < bands; ++i) {
    const float z0 = plate_t + (0.35f + 0.25f * float(i)) * (h - plate_t), z1 = z0 + 0.1f * h;
    const auto at = [&](float z) { return r + (top - r) * (z - plate_t) / (h - plate_t) + 0.006f; };
    b.lathe(closed_profile(std::vector<Vec2f>{{at(z0), z0}, {at(z1), z1}}), 28);
  }
}

void make_flower_pot(CadBuilder& b) {
  const float r = b.uniform(0.08f, 0.2f), h = b.uniform(1.0f, 1.8f) * r;
  const float soil = pot(b, r, h);
  if (b.chance(0.5f)) {
    // A few short stems with blossoms: a pot with flowers, not yet a plant.
    const int stems = b.integer(2, 7);
    for (int i = 0; i < stems; ++i) {
      const float a = b.uniform(0.0f, float(2 * kPi)), d = b.uniform(0.0f, 0.5f) * r;
      const Vec3f base(d * std::cos(a), d * std::sin(a), soil);
      const float dx = b.uniform(-0.3f, 0.3f) * r, dy = b.uniform(-0.3f, 0.3f) * r,
                  up = b.uniform(0.4f, 0.9f) * h;
      const Vec3f tip = base + Vec3f(dx, dy, up);
      const Vec3f path[] = {base, 0.5f * (base + tip) + Vec3f(0.05f * r, 0, 0), tip};
      b.tube(path, 0.02f * r, 5);
      b.sphere(tip, b.uniform(0.08f, 0.18f) * r, 5, 8);
    }
  }
}

void make_plant(CadBuilder& b) {
  const float r = b.uniform(0.1f, 0.18f), h = b.uniform(1.5f, 2.4f) * r;
  const float soil = pot(b, r, h);
  const Vec3f centre(0, 0, soil);
  const float golden = 2.39996f;
  switch (b.integer(0, 2)) {
    case 0: {  // rosette of long arching leaves
      const int n = b.integer(8, 22);
      const float len = b.uniform(2.0f, 4.5f) * r, wid = b.uniform(0.05f, 0.16f) * len;
      for (int i = 0; i < n; ++i) {
        const float dx = b.uniform(-0.2f, 0.2f) * r, dy = b.uniform(-0.2f, 0.2f) * r;
        const float el = b.uniform(0.5f, 1.4f), l = len * b.uniform(0.7f, 1.1f),
                    droop = b.uniform(0.1f, 0.6f);
        leaf(b, centre + Vec3f(dx, dy, 0), float(i) * golden, el, l, wid, droop);
      }
      break;
    }
    case 1: {  // bush: stems carrying leafy clumps
      const int n = b.integer(5, 12);
      const float spread = b.uniform(1.5f, 3.0f) * r;
      for (int i = 0; i < n; ++i) {
        const float a = float(i) * golden, lift = b.uniform(0.6f, 1.6f) * spread,
                    out = b.uniform(0.12f, 0.6f) * spread;
        const Vec3f clump = centre + Vec3f(out * std::cos(a), out * std::sin(a), lift);
        b.rod(centre, clump, 0.03f * r, 5);
        b.ellipsoid(clump, Vec3f::Constant(b.uniform(0.35f, 0.6f) * spread).cwiseProduct(Vec3f(1, 1, 0.8f)),
                    rot_z(a), 6, 10);
      }
      break;
    }
    default: {  // small tree or palm: a trunk with a crown of drooping fronds
      const float trunk = b.uniform(2.0f, 5.0f) * r;
      const float dx = b.uniform(-0.3f, 0.3f) * r, dy = b.uniform(-0.3f, 0.3f) * r,
                  bend = b.uniform(-0.3f, 0.3f) * r;
      const Vec3f top = centre + Vec3f(dx, dy, trunk);
      const Vec3f path[] = {centre, 0.5f * (centre + top) + Vec3f(bend, 0, 0), top};
      b.tube(path, b.uniform(0.05f, 0.12f) * r, 8);
      const int n = b.integer(6, 14);
      const float len = b.uniform(1.5f, 3.0f) * r;
      for (int i = 0; i < n; ++i) {
        const float el = b.uniform(-0.2f, 0.9f), wid = b.uniform(0.08f, 0.2f) * len,
                    droop = b.uniform(0.2f, 0.7f);
        leaf(b, top, float(i) * golden, el, len, wid, droop);
      }
    }
  }
}

void make_lamp(CadBuilder& b) {
  const int kind = b.integer(0, 2);  // floor lamp, table lamp, desk lamp with an arm
  const float base_r = (kind == 0 ? 1.4f : 1.0f) * b.uniform(0.1f, 0.2f), base_h = b.uniform(0.02f, 0.05f);
  const bool tripod = kind == 0 && b.chance(0.5f);
  if (tripod)
    b.rod({0, 0, 0}, {0, 0, base_h}, 0.03f, 8);
  else if (b.chance(0.5f))
    b.rod({0, 0, 0}, {0, 0, base_h}, base_r, 24);
  else
    b.lathe(closed_profile(Profile().to(base_r, 0).ease_to(0.3f * base_r, 2.0f * base_h, 5).points()), 24);
  if (kind == 2) {
    // Two arm segments with joints, then a cone shade pointing down and forward.
    const float a1 = b.uniform(0.1f, 0.6f), l1 = b.uniform(0.3f, 0.45f), l2 = b.uniform(0.3f, 0.45f);
    const float a2 = b.uniform(0.6f, 1.4f);
    const Vec3f j0(0, 0, base_h), j1 = j0 + l1 * Vec3f(0, -std::sin(a1), std::cos(a1));
    const Vec3f j2 = j1 + l2 * Vec3f(0, -std::sin(a2), std::cos(a2));
    b.rod(j0, j1, 0.012f, 8);
    b.rod(j1, j2, 0.012f, 8);
    b.sphere(j1, 0.02f, 5, 8);
    const float tilt = b.uniform(2.0f, 2.8f), shade_l = b.uniform(0.1f, 0.18f);
    const Vec3f dir(0, -std::sin(tilt), std::cos(tilt));
    b.tapered_rod(j2, j2 + shade_l * dir, 0.03f, b.uniform(0.06f, 0.1f), 20);
    return;
  }
  float top;
  if (kind == 0) {
    // Floor lamp: a stout pole, on a broad foot or three splayed legs, so it is not all shade.
    top = b.uniform(1.0f, 1.4f);
    b.rod({0, 0, base_h}, {0, 0, top}, b.uniform(0.012f, 0.022f), 8);
    if (tripod)
      for (int k = 0; k < 3; ++k) {
        const float a = float(2.0 * kPi * k / 3), reach = b.uniform(0.25f, 0.4f);
        b.rod({0, 0, b.uniform(0.35f, 0.5f) * top}, {reach * std::cos(a), reach * std::sin(a), 0}, 0.014f, 6);
      }
  } else {
    top = b.uniform(0.3f, 0.5f);
    const float body_r = b.uniform(0.3f, 0.7f) * base_r;
    const Vec2f control[] = {{0.6f * body_r, base_h},
                             {body_r * b.uniform(0.8f, 1.4f), base_h + b.uniform(0.2f, 0.5f) * top},
                             {0.3f * body_r, 0.85f * top},
                             {0.15f * body_r, top}};
    b.lathe(closed_profile(smooth_curve(control, 6)), 24);
  }
  // A drum or conical shade, open at both ends, around the bulb.
  const float scale = kind == 0 ? 1.3f : 1.0f;
  const float shade_h = scale * b.uniform(0.18f, 0.32f), r_low = scale * b.uniform(0.12f, 0.25f);
  const float r_high = r_low * b.uniform(0.55f, 1.0f), z0 = top - 0.6f * shade_h;
  b.lathe(ring_profile(r_low, r_high, z0, z0 + shade_h, 0.006f), 28);
  b.sphere({0, 0, top}, 0.035f, 6, 10);
}

void make_bathtub(CadBuilder& b) {
  const float len = b.uniform(1.4f, 1.8f), w = b.uniform(0.65f, 0.85f), h = b.uniform(0.45f, 0.62f);
  float rim_z = h;
  if (b.chance(0.4f)) {
    // Freestanding oval tub: a revolved vessel stretched along x, on four feet.
    const float feet = b.chance(0.6f) ? b.uniform(0.06f, 0.12f) : 0.0f;
    const float r = 0.5f * w;
    const std::vector<Vec2f> wall =
        Profile().to(0.75f * r, 0).ease_to(r, h - feet, 8).to(1.03f * r, h - feet).points();
    b.lathe(vessel_profile(wall, 0.05f, 0.08f), 36, scaled({0, 0, feet}, Vec3f(len / w, 1, 1)));
    if (feet > 0)
      for (int k = 0; k < 4; ++k)
        b.sphere({(k & 1 ? 0.32f : -0.32f) * len, (k & 2 ? 0.25f : -0.25f) * w, 0.5f * feet}, 0.6f * feet, 5,
                 8);
  } else {
    // Built-in tub: floor, four walls and a rim, with a front apron panel.
    const float t = b.uniform(0.05f, 0.1f), floor = 0.1f;
    b.box({-0.5f * len, -0.5f * w, 0}, {0.5f * len, 0.5f * w, floor});
    b.box({-0.5f * len, -0.5f * w, 0}, {0.5f * len, -0.5f * w + t, h});
    b.box({-0.5f * len, 0.5f * w - t, 0}, {0.5f * len, 0.5f * w, h});
    b.box({-0.5f * len, -0.5f * w, 0}, {-0.5f * len + t, 0.5f * w, h});
    b.box({0.5f * len - t, -0.5f * w, 0}, {0.5f * len, 0.5f * w, h});
    const float lip = b.uniform(0.0f, 0.04f);
    if (lip > 0.01f) {
      b.box({-0.5f * len - lip, -0.5f * w - lip, h}, {0.5f * len + lip, -0.5f * w + t, h + 0.02f});
      b.box({-0.5f * len - lip, 0.5f * w - t, h}, {0.5f * len + lip, 0.5f * w + lip, h + 0.02f});
      rim_z = h + 0.02f;
    }
    // A sloped backrest at the head end.
    b.box({-0.5f * len + t + 0.15f, 0, floor + 0.18f}, {0.3f, w - 2 * t, 0.02f}, rot_y(0.6f));
  }
  if (b.chance(0.7f)) {
    const Vec3f at(0.5f * len - 0.08f, 0, rim_z);
    Affine3f face_in(rot_z(float(-kPi / 2)));
    face_in.translation() = at;
    CadBuilder tap;
    spout(tap, Vec3f::Zero(), 0.12f, 0.12f, 0.015f);
    b.append(tap.mesh(), face_in);
  }
}

void make_sink(CadBuilder& b) {
  const float r = b.uniform(0.18f, 0.26f), stretch = b.uniform(1.1f, 1.5f), depth = b.uniform(0.12f, 0.2f);
  const std::vector<Vec2f> wall = Profile()
                                      .to(0.45f * r, 0)
                                      .ease_to(r, depth, 8)
                                      .to(1.08f * r, depth)
                                      .to(1.08f * r, depth + 0.02f)
                                      .points();
  const int kind = b.integer(0, 2);  // pedestal, vanity cabinet, wall-hung
  const float top = b.uniform(0.8f, 0.9f);
  const float basin_z = top - depth - 0.02f;
  b.lathe(vessel_profile(wall, 0.025f, 0.03f), 32, scaled({0, 0, basin_z}, Vec3f(stretch, 1, 1)));
  const float back_y = r + 0.04f;
  if (kind == 0) {
    const float pr = b.uniform(0.07f, 0.12f);
    b.lathe(closed_profile(Profile()
                               .to(1.6f * pr, 0)
                               .ease_to(pr, 0.3f * basin_z, 5)
                               .to(0.8f * pr, basin_z)
                               .ease_to(0.45f * r, basin_z + 0.02f, 3)
                               .points()),
            24);
  } else if (kind == 1) {
    const float w = std::max(b.uniform(0.6f, 1.2f), 2.4f * stretch * r), d = 2.0f * r + 0.12f;
    b.box({-0.5f * w, -0.5f * d, 0.08f}, {0.5f * w, back_y, basin_z + 0.02f});
    b.box({-0.5f * w + 0.03f, -0.5f * d + 0.02f, 0}, {0.5f * w - 0.03f, back_y, 0.08f});
    drawer_fronts(b, -0.5f * w, 0.5f * w, 0.08f, basin_z + 0.01f, -0.5f * d, 1, 2, b.chance(0.5f));
    b.box({-0.5f * w - 0.01f, -0.5f * d - 0.01f, basin_z + 0.02f},
          {0.5f * w + 0.01f, back_y, basin_z + 0.05f});
  } else {
    b.box({-stretch * r - 0.05f, back_y, basin_z - 0.1f}, {stretch * r + 0.05f, back_y + 0.03f, top + 0.25f});
  }
  // The tap stands behind the basin and arches over it; two handles beside it.
  const float rise = b.uniform(0.08f, 0.2f), reach = b.uniform(0.1f, 0.16f);
  spout(b, {0, r + 0.02f, top}, rise, reach, 0.012f);
  if (b.chance(0.6f))
    for (float s : {-1.0f, 1.0f})
      b.rod({s * 0.09f, r + 0.02f, top}, {s * 0.09f, r + 0.02f, top + 0.05f}, 0.018f, 8);
}

void make_toilet(CadBuilder& b) {
  const float rim_z = b.uniform(0.38f, 0.43f), r = b.uniform(0.17f, 0.21f), stretch = b.uniform(1.2f, 1.45f);
  const std::vector<Vec2f> wall =
      Profile().to(b.uniform(0.45f, 0.6f) * r, 0).to(0.55f * r, 0.35f * rim_z).ease_to(r, rim_z, 8).points();
  const Vec3f centre(0, -0.05f, 0);
  const Vec3f oval(1, stretch, 1);
  b.lathe(vessel_profile(wall, 0.04f, 0.55f * rim_z), 32, scaled(centre, oval));
  // Seat ring, then the lid either closed on it or standing up against the tank.
  b.lathe(ring_profile(r, r, rim_z, rim_z + 0.025f, 0.45f * r), 32, scaled(centre, oval));
  const bool tank = b.chance(0.85f);
  const float back = centre.y() + stretch * r;
  const float lid_t = 0.02f;
  const std::vector<Vec2f> lid = closed_profile(std::vector<Vec2f>{{r, 0}, {r, lid_t}});
  if (b.chance(0.5f)) {
    b.lathe(lid, 32, scaled(centre + Vec3f(0, 0, rim_z + 0.025f), oval));
  } else {
    Affine3f up = Affine3f::Identity();
    up.translation() = Vec3f(0, back - 0.02f, rim_z + 0.025f + stretch * r);
    up.linear() = rot_x(float(kPi / 2) + 0.15f);
    up.scale(oval);
    b.lathe(lid, 32, up);
  }
  const float tank_w = b.uniform(0.36f, 0.48f), tank_d = b.uniform(0.15f, 0.22f);
  if (tank) {
    const float tank_top = rim_z + b.uniform(0.3f, 0.42f);
    b.box({-0.5f * tank_w, back - 0.02f, rim_z - 0.05f}, {0.5f * tank_w, back + tank_d, tank_top});
    b.box({-0.5f * tank_w - 0.01f, back - 0.03f, tank_top},
          {0.5f * tank_w + 0.01f, back + tank_d + 0.01f, tank_top + 0.025f});
    b.rod({0.3f * tank_w, back - 0.02f, tank_top - 0.06f}, {0.3f * tank_w, back - 0.05f, tank_top - 0.06f},
          0.015f, 8);
  } else {
    b.box({-0.5f * tank_w, back - 0.02f, 0}, {0.5f * tank_w, back + 0.05f, rim_z});
  }
}

}  // namespace mapsim::cad
