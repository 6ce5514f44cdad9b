// Vehicles: airplanes (nose towards +x) and cars (front towards +x), in metres.
#include <cmath>

#include "cad/generators.hpp"

namespace mapsim::cad {

namespace {

// Lathe frame whose axis (local z) runs along world +x.
Affine3f along_x(const Vec3f& origin) {
  return frame(origin, Vec3f::UnitY(), Vec3f::UnitZ(), Vec3f::UnitX());
}

// A pair of mirrored lifting surfaces (wings, tailplane): planform in (x back from the root leading
// edge, y out along the span), `thick` deep, raised by `dihedral` radians.
void wing_pair(CadBuilder& b, const Vec3f& root_le, float root_chord, float tip_chord, float span,
               float sweep, float thick, float dihedral) {
  const Vec2f outline[] = {{0, 0}, {-root_chord, 0}, {-sweep - tip_chord, span}, {-sweep, span}};
  Affine3f right(rot_x(dihedral));
  right.translation() = root_le;
  right = right * Eigen::Translation3f(0, 0, -0.5f * thick);
  Affine3f left = scaled(Vec3f::Zero(), {1, -1, 1}) * right;
  b.extrude(outline, thick, right);
  b.extrude(outline, thick, left);
}

// An engine pod along x: intake at the front, exhaust cone at the back.
void nacelle(CadBuilder& b, const Vec3f& front, float r, float len) {
  const Vec2f profile[] = {{0, 0},          {0.5f * r, 0},    {0.9f * r, 0.25f * len},
                           {r, 0.6f * len}, {0.85f * r, len}, {0, len}};
  b.lathe(profile, 16, along_x(front - Vec3f(len, 0, 0)));
}

// What the engines of an airplane are placed by.
struct AirplaneShape {
  float len, r, tail, span, sweep, wing_x, wing_z, dihedral;
  bool delta;
};

// Engines: under the wings, on the rear fuselage, or a propeller at the nose.
void airplane_engines(CadBuilder& b, const AirplaneShape& a) {
  const auto [len, r, tail, span, sweep, wing_x, wing_z, dihedral, delta] = a;
  const int engines = delta ? 0 : 2 * b.integer(0, 2);
  const float er = b.uniform(0.5f, 0.8f) * r, el = b.uniform(3.0f, 5.0f) * er;
  if (engines > 0 && b.chance(0.25f)) {
    for (float s : {-1.0f, 1.0f}) nacelle(b, {tail + 0.02f, s * (r + er), 0.6f * r}, er, el);
  } else {
    for (int i = 0; i < engines; ++i) {
      const float f = engines == 2 ? 0.35f : (i < 2 ? 0.3f : 0.6f);
      const float s = i % 2 == 0 ? 1.0f : -1.0f;
      const float y = s * f * span, x = wing_x - sweep * f + 0.35f * el;
      const float z = wing_z + f * span * std::sin(dihedral) - 1.4f * er;
      nacelle(b, {x, y, z}, er, el);
      b.box({x - 0.4f * el, y, z + 0.5f * er + 0.25f * er}, {0.3f * el, 0.01f, 0.9f * er}, Mat3f::Identity());
    }
  }
  if (engines == 0 && !delta && b.chance(0.7f)) {
    const int blades = b.integer(2, 4);
    const float prop = b.uniform(2.0f, 3.0f) * r;
    for (int k = 0; k < blades; ++k)
      b.box({len + 0.01f, 0, 0}, {0.01f, 0.15f * prop, 2.0f * prop},
            rot_x(float(kPi) * float(k) / float(blades)));
  }
}

}  // namespace

void make_airplane(CadBuilder& b) {
  const float len = 1.0f, r = b.uniform(0.035f, 0.065f);
  const float tail = b.uniform(0.2f, 0.35f), nose = b.uniform(0.06f, 0.15f);
  // Fuselage profile from the tail (x = 0) to the nose (x = len).
  std::vector<Vec2f> profile{{0, 0}};
  for (int k = 0; k <= 6; ++k) {
    const float t = float(k) / 6.0f;
    profile.emplace_back(r * (0.2f + 0.8f * std::sin(0.5f * float(kPi) * t)), tail * t);
  }
  for (int k = 1; k < 8; ++k) {
    const float a = 0.5f * float(kPi) * float(k) / 8.0f;
    profile.emplace_back(r * std::cos(a), len - nose + nose * std::sin(a));
  }
  profile.emplace_back(0.0f, len);
  b.lathe(profile, 20, along_x(Vec3f::Zero()));

  const bool delta = b.chance(0.15f);
  const float root = delta ? b.uniform(0.35f, 0.5f) : b.uniform(0.12f, 0.22f);
  const float tip = delta ? b.uniform(0.02f, 0.05f) : root * b.uniform(0.25f, 0.6f);
  const float span = delta ? b.uniform(0.22f, 0.32f) : b.uniform(0.35f, 0.6f);
  const float sweep = delta ? root - tip : b.uniform(0.0f, 0.6f) * span;
  const float wing_x = delta ? b.uniform(0.5f, 0.6f) : b.uniform(0.5f, 0.65f);
  const float wing_z = r * (b.integer(0, 2) - 1) * 0.6f;
  const float thick = b.uniform(0.012f, 0.025f), dihedral = b.uniform(-0.05f, 0.12f);
  wing_pair(b, {wing_x, 0, wing_z}, root, tip, span, sweep, thick, dihedral);

  // Fin on top of the tail, and a tailplane either at its root or on its top (T-tail).
  const float fin_root = b.uniform(0.1f, 0.18f), fin_h = b.uniform(0.1f, 0.2f),
              fin_sweep = b.uniform(0.03f, 0.12f);
  const float fin_x = b.uniform(0.12f, 0.2f);
  const Vec2f fin[] = {{fin_x, 0},
                       {fin_x - fin_root, 0},
                       {fin_x - fin_sweep - 0.6f * fin_root, fin_h},
                       {fin_x - fin_sweep, fin_h}};
  b.extrude(fin, 0.012f, frame({0, -0.006f, 0.5f * r}, Vec3f::UnitX(), Vec3f::UnitZ(), Vec3f::UnitY()));
  if (!delta) {
    const bool t_tail = b.chance(0.25f);
    const float stab_root = b.uniform(0.5f, 0.8f) * fin_root, stab_span = b.uniform(0.12f, 0.2f);
    const Vec3f stab_le =
        t_tail ? Vec3f(fin_x - fin_sweep, 0, 0.5f * r + fin_h) : Vec3f(fin_x - 0.02f, 0, 0.2f * r);
    wing_pair(b, stab_le, stab_root, 0.5f * stab_root, stab_span, 0.5f * stab_span * sweep / span + 0.02f,
              0.01f, 0);
  }

  airplane_engines(b, {len, r, tail, span, sweep, wing_x, wing_z, dihedral, delta});
}

void make_car(CadBuilder& b) {
  const int kind = b.integer(0, 3);  // sedan, hatchback, SUV, pickup
  const float len = b.uniform(3.8f, 5.0f), w = b.uniform(1.65f, 2.0f);
  const float clearance = kind >= 2 ? b.uniform(0.2f, 0.3f) : b.uniform(0.12f, 0.2f);
  const float belt = clearance + (kind >= 2 ? b.uniform(0.6f, 0.8f) : b.uniform(0.45f, 0.6f));
  const float roof = belt + b.uniform(0.4f, 0.55f);
  const float hood = (kind == 1 ? b.uniform(0.18f, 0.24f) : b.uniform(0.22f, 0.3f)) * len;
  const float rear = kind == 0   ? b.uniform(0.15f, 0.22f) * len
                     : kind == 3 ? b.uniform(0.3f, 0.4f) * len
                                 : 0.03f * len;
  const float screen = b.uniform(0.12f, 0.2f) * len,
              back_glass = (kind == 0 ? b.uniform(0.1f, 0.16f) : b.uniform(0.02f, 0.06f)) * len;
  // Side profiles in (x along the car, z up), extruded across its width.
  const float nose = b.uniform(0.03f, 0.08f) * len;
  const Vec2f body[] = {{0.02f * len, clearance}, {len - 0.02f * len, clearance},
                        {len, clearance + 0.12f}, {len, belt - 0.12f},
                        {len - nose, belt},       {0.03f * len, belt + (kind == 0 ? 0.04f : 0.0f)},
                        {0, belt - 0.1f},         {0, clearance + 0.1f}};
  const Affine3f across = frame({0, 0.5f * w, 0}, Vec3f::UnitX(), Vec3f::UnitZ(), -Vec3f::UnitY());
  b.extrude(body, w, across);
  const float cabin_w = b.uniform(0.84f, 0.92f) * w;
  const float cabin_front = len - hood, cabin_back = rear;
  const Vec2f cabin[] = {
      {cabin_back, belt}, {cabin_front, belt}, {cabin_front - screen, roof}, {cabin_back + back_glass, roof}};
  b.extrude(cabin, cabin_w, frame({0, 0.5f * cabin_w, 0}, Vec3f::UnitX(), Vec3f::UnitZ(), -Vec3f::UnitY()));
  if (kind == 3) {
    // A pickup's open bed: side walls and a tailgate above the belt behind the cab.
    for (float s : {-1.0f, 1.0f})
      b.box({0.02f * len, s * 0.5f * w - 0.04f, belt},
            {cabin_back, s * 0.5f * w + (s > 0 ? 0.0f : 0.04f), belt + 0.12f});
    b.box({0, -0.5f * w, belt}, {0.04f, 0.5f * w, belt + 0.12f});
  }
  // Wheels: axles at a random wheelbase, tyres standing slightly proud of the body.
  const float wheel_r = b.uniform(0.3f, kind >= 2 ? 0.42f : 0.36f), tyre = b.uniform(0.18f, 0.26f);
  const float front_axle = len - b.uniform(0.15f, 0.22f) * len, rear_axle = b.uniform(0.16f, 0.24f) * len;
  for (float x : {front_axle, rear_axle})
    for (float s : {-1.0f, 1.0f}) {
      const Vec3f outer(x, s * (0.5f * w + 0.02f), wheel_r), inner(x, s * (0.5f * w + 0.02f - tyre), wheel_r);
      b.rod(inner, outer, wheel_r, 18);
      b.rod(outer, outer + Vec3f(0, s * 0.01f, 0), 0.6f * wheel_r, 12);
    }
  // Mirrors, and sometimes a spoiler on the boot lid.
  for (float s : {-1.0f, 1.0f})
    b.box({cabin_front - 0.1f, s * (0.5f * w + 0.08f), belt + 0.1f}, {0.12f, 0.14f, 0.1f}, Mat3f::Identity());
  if (kind == 0 && b.chance(0.3f))
    b.box({0.06f * len, -0.45f * w, belt + 0.08f}, {0.1f * len, 0.45f * w, belt + 0.11f});
}

}  // namespace mapsim::cad
