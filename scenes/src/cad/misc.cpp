// Architecture (doors, stairs, curtains, mantels, tents), display cases, instruments and people; metres.
#include <algorithm>
#include <cmath>

#include "cad/generators.hpp"

namespace mapsim::cad {

namespace {

// The twelve edges of the box [lo, hi] as square bars `t` thick.
void box_edges(CadBuilder& b, const Vec3f& lo, const Vec3f& hi, float t) {
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < 4; ++k) {
      Vec3f a, c;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      a[axis] = lo[axis] - 0.5f * t;
      c[axis] = hi[axis] + 0.5f * t;
      a[u] = c[u] = (k & 1) ? hi[u] : lo[u];
      a[v] = c[v] = (k & 2) ? hi[v] : lo[v];
      b.beam(a, c, t);
    }
}

// A piano keyboard: the white-key bed from x0 to x1 at the front (y0 to y0 + depth), its top at z, and
// the black keys in their groups of two and three.
void piano_keys(CadBuilder& b, float x0, float x1, float y0, float depth, float z) {
  b.box({x0, y0, z - 0.04f}, {x1, y0 + depth, z});
  const int whites = 52;
  const float kw = (x1 - x0) / float(whites);
  for (int i = 0; i + 1 < whites; ++i) {
    // A0 is the first white key, so the pattern of sharps starts at A: A# then (C# D#) (F# G# A#)...
    const int n = (i + 5) % 7;  // 0 = C ... 6 = B
    if (n == 2 || n == 6) continue;
    const float x = x0 + float(i + 1) * kw;
    b.box({x - 0.3f * kw, y0 + 0.35f * depth, z}, {x + 0.3f * kw, y0 + depth, z + 0.012f});
  }
}

// A limb of two tapered segments from `root` along `upper` then `lower` (unit directions); returns its end.
Vec3f limb(CadBuilder& b, const Vec3f& root, const Vec3f& upper, float l1, const Vec3f& lower, float l2,
           float r0, float r1, float r2) {
  const Vec3f joint = root + l1 * upper, end = joint + l2 * lower;
  b.tapered_rod(root, joint, r0, r1, 10);
  b.sphere(joint, r1, 5, 10);
  b.tapered_rod(joint, end, r1, r2, 10);
  return end;
}

// The neck, then the headstock tilted back with its tuning pegs.
void guitar_neck(CadBuilder& b, float body, const Vec3f& front, bool electric) {
  const float neck = b.uniform(0.75f, 0.95f) * body, nw = b.uniform(0.045f, 0.056f);
  const float neck_y = front.y() + (electric ? -0.01f : 0.012f);
  b.box({-0.5f * nw, neck_y - 0.012f, body - 0.03f}, {0.5f * nw, neck_y + 0.012f, body + neck});
  const float tilt = b.uniform(0.05f, 0.25f), head_l = b.uniform(0.14f, 0.2f),
              head_w = b.uniform(0.065f, 0.09f);
  const Vec3f up(0, std::sin(tilt), std::cos(tilt));
  const Vec3f head_base(0, neck_y, body + neck);
  b.box(head_base + 0.5f * head_l * up, {head_w, 0.016f, head_l}, rot_x(-tilt));
  const bool one_side = electric && b.chance(0.6f);
  for (int i = 0; i < (one_side ? 6 : 3); ++i) {
    const Vec3f at =
        head_base + (0.25f + 0.22f * float(one_side ? i / 2 : i) + (one_side ? 0.11f * float(i % 2) : 0.0f)) *
                        head_l * up;
    for (float s : {-1.0f, 1.0f}) {
      if (one_side && s < 0) continue;
      b.rod(at + Vec3f(s * 0.5f * head_w, 0, 0), at + Vec3f(s * (0.5f * head_w + 0.025f), 0, 0), 0.006f, 6);
    }
  }
}

// A ridge tent: a gable extruded along its length, poles at both ends.
void ridge_tent(CadBuilder& b) {
  const float len = b.uniform(1.8f, 3.0f), w = b.uniform(1.4f, 2.2f), h = b.uniform(1.0f, 1.6f);
  const float wall = b.chance(0.4f) ? b.uniform(0.15f, 0.4f) : 0.0f;
  std::vector<Vec2f> gable{{-0.5f * w, 0}, {0.5f * w, 0}};
  if (wall > 0) gable.emplace_back(0.5f * w, wall);
  gable.emplace_back(0, h);
  if (wall > 0) gable.emplace_back(-0.5f * w, wall);
  b.extrude(gable, len, frame({0, 0.5f * len, 0}, Vec3f::UnitX(), Vec3f::UnitZ(), -Vec3f::UnitY()));
  for (float s : {-1.0f, 1.0f})
    b.rod({0, s * (0.5f * len + 0.02f), 0}, {0, s * (0.5f * len + 0.02f), h + 0.15f}, 0.015f, 6);
  if (b.chance(0.5f)) {
    // The door flap folded open to one side of the front gable.
    const Vec2f flap[] = {{0, 0}, {0.3f * w, 0}, {0, 0.85f * h}};
    Affine3f open = Affine3f(rot_z(b.uniform(0.5f, 1.3f))) *
                    frame(Vec3f::Zero(), Vec3f::UnitX(), Vec3f::UnitZ(), -Vec3f::UnitY());
    open.translation() = Vec3f(0, -0.5f * len - 0.01f, 0);
    b.extrude(flap, 0.01f, open);
  }
  if (b.chance(0.4f))
    for (float s : {-1.0f, 1.0f})
      b.rod({0, s * (0.5f * len + 0.02f), h + 0.1f}, {0, s * (0.5f * len + 0.8f), 0}, 0.005f, 4);
}

// A pyramid tent: a lathed cone of a few sides round a centre pole.
void pyramid_tent(CadBuilder& b, float r, float h) {
  const float wall = b.chance(0.4f) ? b.uniform(0.2f, 0.5f) : 0.0f;
  const int sides = b.integer(4, 8);
  std::vector<Vec2f> profile{{0, 0}, {r, 0}};
  if (wall > 0) profile.emplace_back(r, wall);
  profile.emplace_back(0.03f, h);
  profile.emplace_back(0, h);
  b.lathe(profile, sides);
  b.rod({0, 0, 0}, {0, 0, h + 0.25f}, 0.02f, 6);
}

// A dome: a faceted half-ellipsoid with its poles crossing over it.
void dome_tent(CadBuilder& b, float r, float h) {
  const int facets = b.integer(6, 10);
  std::vector<Vec2f> profile{{0, 0}};
  for (int k = 0; k <= 6; ++k) {
    const float a = 0.5f * float(kPi) * float(k) / 6.0f;
    profile.emplace_back(k == 6 ? 0.0f : r * std::cos(a), h * std::sin(a));
  }
  b.lathe(profile, facets);
  const int poles = b.integer(2, 3);
  for (int p = 0; p < poles; ++p) {
    std::vector<Vec3f> arc;
    for (int k = 0; k <= 12; ++k) {
      const float a = float(kPi) * float(k) / 12.0f;
      arc.push_back(rot_z(float(kPi) * float(p) / float(poles)) *
                    Vec3f(1.02f * r * std::cos(a), 0, 1.02f * h * std::sin(a)));
    }
    b.tube(arc, 0.015f, 6);
  }
  if (b.chance(0.5f)) {
    // A vestibule: a lower half dome over the front door.
    std::vector<Vec2f> porch{{0, 0}};
    for (int k = 0; k <= 4; ++k) {
      const float a = 0.5f * float(kPi) * float(k) / 4.0f;
      porch.emplace_back(k == 4 ? 0.0f : 0.45f * r * std::cos(a), 0.6f * h * std::sin(a));
    }
    b.lathe(porch, facets, scaled({0, -0.85f * r, 0}, Vec3f(1.2f, 1, 1)));
  }
}

}  // namespace

void make_person(CadBuilder& b) {
  const float h = b.uniform(1.55f, 1.9f);
  const float hip_z = b.uniform(0.5f, 0.54f) * h, shoulder_z = b.uniform(0.8f, 0.83f) * h;
  const float shoulders = b.uniform(0.2f, 0.26f) * h, hips = b.uniform(0.15f, 0.2f) * h,
              depth = b.uniform(0.1f, 0.13f) * h;
  b.tapered_box({0, 0, hip_z - 0.05f * h}, {hips, depth}, {shoulders, 1.1f * depth},
                shoulder_z - hip_z + 0.05f * h);
  if (b.chance(0.4f)) b.ellipsoid({0, 0, hip_z - 0.02f * h}, {0.55f * hips, 0.55f * depth, 0.07f * h});
  b.rod({0, 0, shoulder_z}, {0, 0, shoulder_z + 0.05f * h}, 0.025f * h, 8);
  const float head = b.uniform(0.055f, 0.065f) * h;
  b.ellipsoid({0, 0, shoulder_z + 0.045f * h + head}, {0.85f * head, 0.95f * head, head});
  const Vec3f down(0, 0, -1);
  const float walk = b.chance(0.5f) ? b.uniform(0.1f, 0.45f) : 0.0f;
  for (float s : {-1.0f, 1.0f}) {
    // Arm: raised sideways by `spread`, swung forward (towards -y) by `swing`, bent at the elbow.
    const float spread = b.chance(0.2f) ? b.uniform(0.8f, 2.6f) : b.uniform(0.05f, 0.4f);
    const float swing = -s * walk + b.uniform(-0.2f, 0.3f), elbow = b.uniform(0.0f, 1.5f);
    const float upper_l = b.uniform(0.17f, 0.19f) * h, fore_l = b.uniform(0.14f, 0.16f) * h;
    const Vec3f upper = rot_x(-swing) * rot_y(-s * spread) * down,
                lower = rot_x(-swing - elbow) * rot_y(-s * spread) * down;
    const Vec3f hand = limb(b, {s * 0.5f * shoulders, 0, shoulder_z - 0.03f * h}, upper, upper_l, lower,
                            fore_l, 0.035f * h, 0.028f * h, 0.022f * h);
    b.sphere(hand, 0.03f * h, 5, 8);
    // Leg: swung opposite to its arm when walking, the knee bending the shin back.
    const float leg_swing = s * walk, knee = b.uniform(0.0f, 0.3f) + (leg_swing < 0 ? -leg_swing : 0.0f);
    const float stance = b.uniform(0.0f, 0.12f);
    const Vec3f thigh = rot_x(-leg_swing) * rot_y(-s * stance) * down;
    const Vec3f shin = rot_x(-leg_swing + knee) * rot_y(-s * stance) * down;
    const Vec3f ankle = limb(b, {s * 0.28f * hips, 0, hip_z}, thigh, 0.245f * h, shin, 0.24f * h, 0.06f * h,
                             0.045f * h, 0.033f * h);
    b.box(ankle + Vec3f(0, -0.04f * h, -0.015f * h), {0.055f * h, 0.14f * h, 0.04f * h}, Mat3f::Identity());
  }
}

void make_guitar(CadBuilder& b) {
  const bool electric = b.chance(0.35f);
  const float r1 = b.uniform(0.17f, 0.21f),
              r2 = r1 * (electric ? b.uniform(0.6f, 0.75f) : b.uniform(0.7f, 0.85f));
  const float body = 2 * (r1 + r2) - b.uniform(0.25f, 0.5f) * (r1 + r2);
  const float c1 = r1, c2 = body - r2, blend = b.uniform(3.0f, 6.0f);
  const float cutaway = electric || b.chance(0.3f) ? b.uniform(0.3f, 0.6f) : 0.0f;
  // Body outline: two bouts blended into a waist (a p-norm of two circles), optionally cut away on the
  // treble side near the neck. Drawn in (x across, z up).
  const auto half_width = [&](float s) {
    const float w1 = std::sqrt(std::max(0.0f, r1 * r1 - (s - c1) * (s - c1)));
    const float w2 = std::sqrt(std::max(0.0f, r2 * r2 - (s - c2) * (s - c2)));
    return std::pow(std::pow(w1, blend) + std::pow(w2, blend), 1.0f / blend);
  };
  std::vector<Vec2f> outline;
  const int n = 28;
  for (int k = 1; k < n; ++k) {
    const float s = body * float(k) / float(n);
    const float cut = s > c2 ? 1.0f - cutaway * (s - c2) / r2 : 1.0f;
    outline.emplace_back(half_width(s) * cut, s);
  }
  for (int k = n - 1; k >= 1; --k) {
    const float s = body * float(k) / float(n);
    outline.emplace_back(-half_width(s), s);
  }
  const float depth = electric ? b.uniform(0.035f, 0.05f) : b.uniform(0.08f, 0.12f);
  const Vec3f front(0, -0.5f * depth, 0);
  const Affine3f facing_front = frame(front, Vec3f::UnitX(), Vec3f::UnitZ(), -Vec3f::UnitY());
  b.extrude(outline, depth, frame({0, 0.5f * depth, 0}, Vec3f::UnitX(), Vec3f::UnitZ(), -Vec3f::UnitY()));
  if (electric) {
    const int pickups = b.integer(1, 3);
    for (int i = 0; i < pickups; ++i)
      b.box(front + Vec3f(0, -0.004f, c1 + 0.05f + 0.06f * float(i)), {0.08f, 0.008f, 0.03f},
            Mat3f::Identity());
    const int knobs = b.integer(2, 4);
    for (int i = 0; i < knobs; ++i)
      b.rod(front + Vec3f(0.5f * r1, 0, 0.5f * c1 + 0.04f * float(i)),
            front + Vec3f(0.5f * r1, -0.012f, 0.5f * c1 + 0.04f * float(i)), 0.01f, 10);
  } else {
    const float hole = b.uniform(0.04f, 0.05f);
    const Vec2f rosette[] = {
        {hole + 0.015f, 0}, {hole + 0.015f, 0.003f}, {hole, 0.003f}, {hole, 0}, {hole + 0.015f, 0}};
    b.lathe(rosette, 24, facing_front * Eigen::Translation3f(0, c2 - 0.2f * r2, 0));
  }
  b.box(front + Vec3f(0, -0.006f, c1 - 0.35f * r1), {0.14f, 0.012f, 0.025f}, Mat3f::Identity());
  guitar_neck(b, body, front, electric);
}

void make_piano(CadBuilder& b) {
  const float key_z = b.uniform(0.68f, 0.74f), key_d = b.uniform(0.14f, 0.18f);
  if (b.chance(0.5f)) {
    // Upright: a tall case behind the keyboard, legs under the key bed, three pedals.
    const float w = b.uniform(1.4f, 1.6f), h = b.uniform(1.0f, 1.35f), d = b.uniform(0.5f, 0.65f);
    b.box({-0.5f * w, 0, 0}, {0.5f * w, d - 0.2f, h});
    b.box({-0.5f * w - 0.01f, -0.01f, h}, {0.5f * w + 0.01f, d - 0.19f, h + 0.03f});
    b.box({-0.5f * w, -key_d - 0.02f, key_z - 0.1f}, {0.5f * w, 0, key_z - 0.04f});
    piano_keys(b, -0.5f * w + 0.07f, 0.5f * w - 0.07f, -key_d, key_d, key_z);
    for (float s : {-1.0f, 1.0f}) {
      b.box({s * (0.5f * w - 0.035f), -0.5f * key_d, key_z - 0.05f}, {0.07f, key_d + 0.04f, 0.08f},
            Mat3f::Identity());
      b.beam({s * (0.5f * w - 0.05f), -key_d, 0}, {s * (0.5f * w - 0.05f), -key_d, key_z - 0.1f}, 0.05f);
      b.box({s * (0.5f * w - 0.05f) - 0.03f, -key_d - 0.02f, 0},
            {s * (0.5f * w - 0.05f) + 0.03f, d - 0.2f, 0.05f});
    }
    b.box({-0.35f * w, -0.02f, key_z + 0.05f}, {0.7f * w, 0.015f, 0.25f}, rot_x(-0.2f));
    for (int i = -1; i <= 1; ++i)
      b.box({0.06f * float(i) - 0.015f, -0.12f, 0.05f}, {0.06f * float(i) + 0.015f, 0, 0.07f});
    return;
  }
  // Grand: the case outline (straight bass side at -x, the bentside curving in to the tail).
  const float w = b.uniform(1.4f, 1.55f), len = b.uniform(1.5f, 2.7f), case_z = b.uniform(0.55f, 0.62f);
  const float case_h = b.uniform(0.25f, 0.35f);
  const Vec2f bentside[] = {{0.5f * w, 0.22f * len},
                            {b.uniform(0.1f, 0.3f) * w, 0.55f * len},
                            {-b.uniform(0.05f, 0.2f) * w, 0.82f * len},
                            {-0.35f * w, len}};
  std::vector<Vec2f> outline{{-0.5f * w, 0}, {0.5f * w, 0}};
  for (const Vec2f& p : smooth_curve(bentside, 5)) outline.push_back(p);
  outline.emplace_back(-0.5f * w, 0.96f * len);
  b.extrude(outline, case_h, frame({0, 0, case_z}, Vec3f::UnitX(), Vec3f::UnitY(), Vec3f::UnitZ()));
  // The lid hinges along the straight side and is propped open on a stick.
  const float open = b.chance(0.25f) ? 0.0f : b.uniform(0.25f, 0.7f);
  std::vector<Vec2f> lid = outline;
  for (Vec2f& p : lid) p.x() += 0.5f * w;
  Affine3f hinge(rot_y(-open));
  hinge.translation() = Vec3f(-0.5f * w, 0, case_z + case_h);
  b.extrude(lid, 0.02f, hinge);
  if (open > 0)
    b.rod({0.3f * w, 0.4f * len, case_z + case_h},
          {0.3f * w, 0.4f * len, case_z + case_h + 0.8f * w * std::sin(open)}, 0.01f, 6);
  for (const Vec2f& leg : {Vec2f(-0.42f * w, 0.08f), Vec2f(0.42f * w, 0.08f), Vec2f(-0.25f * w, 0.85f * len)})
    b.tapered_rod({leg.x(), leg.y(), 0}, {leg.x(), leg.y(), case_z}, 0.035f, 0.06f, 12);
  b.box({-0.5f * w, -key_d - 0.02f, case_z}, {0.5f * w, 0, key_z - 0.04f});
  piano_keys(b, -0.5f * w + 0.05f, 0.5f * w - 0.05f, -key_d, key_d, key_z);
  b.rod({0, 0.2f, 0.05f}, {0, 0.2f, case_z}, 0.02f, 8);
  b.box({-0.12f, 0.1f, 0}, {0.12f, 0.3f, 0.05f});
}

void make_curtain(CadBuilder& b) {
  const float w = b.uniform(1.2f, 2.5f), h = b.uniform(1.5f, 2.6f);
  const int panels = b.integer(1, 2);
  // A rod with finials, then each panel hanging from it in folds.
  b.rod({-0.5f * w - 0.08f, 0, h + 0.05f}, {0.5f * w + 0.08f, 0, h + 0.05f}, 0.015f, 10);
  for (float s : {-1.0f, 1.0f}) b.sphere({s * (0.5f * w + 0.1f), 0, h + 0.05f}, 0.03f, 6, 10);
  const float cover = panels == 1 ? b.uniform(0.6f, 1.0f) : b.uniform(0.2f, 0.5f);
  for (int p = 0; p < panels; ++p) {
    const float pw = cover * w, x0 = (panels == 1) ? -0.5f * w : (p == 0 ? -0.5f * w : 0.5f * w - pw);
    const int folds = std::max(3, int(pw / b.uniform(0.1f, 0.2f)));
    const float amp = b.uniform(0.03f, 0.07f), drop = h * b.uniform(0.85f, 1.0f),
                phase = b.uniform(0.0f, 6.28f);
    // A tie-back gathers the panel towards its outer edge around 60% of the drop.
    const bool tied = panels == 2 && b.chance(0.4f);
    const float outer = p == 0 ? 0.0f : 1.0f;
    b.sheet(
        [&](float u, float v) {
          float uu = u;
          if (tied) uu = outer + (u - outer) * (1.0f - 0.6f * std::exp(-12.0f * (v - 0.6f) * (v - 0.6f)));
          const float y = amp * std::sin(2.0f * float(kPi) * float(folds) * u + phase) * (0.7f + 0.3f * v);
          return Vec3f(x0 + pw * uu, y, h - drop * v);
        },
        folds * 6, 8, 0.01f);
  }
  if (b.chance(0.25f)) {
    const float vh = b.uniform(0.15f, 0.3f);
    b.sheet(
        [&](float u, float v) {
          return Vec3f(-0.5f * w + w * u, -0.08f + 0.03f * std::sin(40.0f * u), h + 0.1f - vh * v);
        },
        60, 2, 0.01f);
  }
}

void make_door(CadBuilder& b) {
  const int leaves = b.chance(0.15f) ? 2 : 1;
  const float lw = b.uniform(0.75f, 0.95f), h = b.uniform(1.95f, 2.2f), t = b.uniform(0.035f, 0.05f);
  const float jamb = b.uniform(0.05f, 0.1f), jd = b.uniform(0.1f, 0.16f), w = float(leaves) * lw;
  b.box({-0.5f * w - jamb, -0.5f * jd, 0}, {-0.5f * w, 0.5f * jd, h});
  b.box({0.5f * w, -0.5f * jd, 0}, {0.5f * w + jamb, 0.5f * jd, h});
  b.box({-0.5f * w - jamb, -0.5f * jd, h}, {0.5f * w + jamb, 0.5f * jd, h + jamb});
  // One leaf in its own frame (hinge edge on the z axis, x across), raised panels on both faces.
  CadBuilder leaf;
  leaf.box({0, -0.5f * t, 0}, {lw - 0.005f, 0.5f * t, h - 0.005f});
  const int rows = b.integer(1, 3), cols = b.integer(1, 2);
  const float m = b.uniform(0.08f, 0.14f), pw = (lw - m * float(cols + 1)) / float(cols),
              ph = (h - m * float(rows + 1)) / float(rows);
  if (b.chance(0.8f))
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c)
        for (float s : {-1.0f, 1.0f}) {
          const float x = m + float(c) * (pw + m), z = m + float(r) * (ph + m);
          leaf.box({x, s * 0.5f * t, z}, {x + pw, s * (0.5f * t + 0.008f), z + ph});
        }
  const float hz = b.uniform(0.9f, 1.05f);
  const bool lever = b.chance(0.5f);
  for (float s : {-1.0f, 1.0f}) {
    const Vec3f at(lw - 0.07f, s * 0.5f * t, hz);
    leaf.rod(at, at + Vec3f(0, s * 0.05f, 0), 0.008f, 8);
    if (lever)
      leaf.rod(at + Vec3f(0, s * 0.05f, 0), at + Vec3f(-0.12f, s * 0.05f, 0), 0.009f, 8);
    else
      leaf.sphere(at + Vec3f(0, s * 0.06f, 0), 0.025f, 6, 10);
  }
  const float ajar = b.chance(0.6f) ? 0.0f : b.uniform(0.2f, 0.8f);
  Affine3f hinge(rot_z(-ajar));
  hinge.translation() = Vec3f(-0.5f * w, 0, 0);
  b.append(leaf.mesh(), hinge);
  if (leaves == 2) b.append(leaf.mesh(), scaled(Vec3f::Zero(), {-1, 1, 1}) * hinge);
}

void make_stairs(CadBuilder& b) {
  const int steps = b.integer(3, 14);
  const float rise = b.uniform(0.15f, 0.2f), run = b.uniform(0.24f, 0.32f), w = b.uniform(0.8f, 1.5f);
  const float total_h = float(steps) * rise, total_l = float(steps) * run;
  const int kind = b.chance(0.15f) ? 2 : b.integer(0, 1);  // solid, open treads on stringers, spiral
  if (kind == 2) {
    const float r = 0.5f * w + 0.3f, turn = b.uniform(0.35f, 0.6f);
    b.rod({0, 0, 0}, {0, 0, total_h + 0.9f}, 0.06f, 12);
    for (int i = 0; i < steps; ++i) {
      const float a = turn * float(i);
      b.box(rot_z(a) * Vec3f(0.5f * r, 0, rise * float(i + 1) - 0.02f),
            {r, 1.8f * r * std::sin(0.5f * turn), 0.04f}, rot_z(a));
      const Vec3f post = rot_z(a) * Vec3f(r - 0.03f, 0, rise * float(i + 1));
      b.rod(post, post + Vec3f(0, 0, 0.9f), 0.012f, 6);
    }
    std::vector<Vec3f> rail;
    for (int i = 0; i < steps; ++i)
      rail.push_back(rot_z(turn * float(i)) * Vec3f(r - 0.03f, 0, rise * float(i + 1) + 0.9f));
    b.tube(rail, 0.025f, 8);
    return;
  }
  const float y0 = -0.5f * total_l;
  if (kind == 0) {
    // Solid flight: the saw-tooth side profile in (y, z), extruded across the width.
    std::vector<Vec2f> profile{{0, 0}};
    for (int i = 0; i < steps; ++i) {
      profile.emplace_back(float(i) * run, float(i + 1) * rise);
      profile.emplace_back(float(i + 1) * run, float(i + 1) * rise);
    }
    profile.emplace_back(total_l, 0);
    b.extrude(profile, w, frame({-0.5f * w, y0, 0}, Vec3f::UnitY(), Vec3f::UnitZ(), Vec3f::UnitX()));
  } else {
    const float slope = std::atan2(run, rise), len = std::hypot(total_l, total_h);
    for (float s : {-1.0f, 1.0f})
      b.box({s * 0.5f * w, y0 + 0.5f * total_l, 0.5f * total_h - 0.05f}, {0.05f, 0.25f, len}, rot_x(-slope));
    for (int i = 0; i < steps; ++i)
      b.box({-0.5f * w, y0 + float(i) * run, float(i + 1) * rise - 0.04f},
            {0.5f * w, y0 + float(i + 1) * run + 0.02f, float(i + 1) * rise});
  }
  // Railings: posts at every few steps and a handrail through their tops.
  const int sides = b.integer(0, 2);
  for (int side = 0; side < sides; ++side) {
    const float x = (side == 0 ? 1.0f : -1.0f) * (0.5f * w - 0.04f);
    const int every = b.integer(1, 3);
    std::vector<Vec3f> rail;
    for (int i = 0; i < steps; i += every) {
      const Vec3f foot(x, y0 + (float(i) + 0.5f) * run, float(i + 1) * rise);
      b.rod(foot, foot + Vec3f(0, 0, 0.9f), 0.015f, 6);
      rail.push_back(foot + Vec3f(0, 0, 0.9f));
    }
    if (rail.size() >= 2) b.tube(rail, 0.025f, 8);
  }
}

void make_tent(CadBuilder& b) {
  const int kind = b.integer(0, 2);  // ridge tent, pyramid, dome
  if (kind == 0) return ridge_tent(b);
  const float r = b.uniform(0.9f, 1.6f), h = b.uniform(0.9f, 1.8f);
  if (kind == 1) return pyramid_tent(b, r, h);
  dome_tent(b, r, h);
}

void make_mantel(CadBuilder& b) {
  const float w = b.uniform(1.2f, 2.0f), h = b.uniform(1.0f, 1.35f), d = b.uniform(0.2f, 0.35f);
  const float ow = b.uniform(0.5f, 0.7f) * w, oh = b.uniform(0.55f, 0.72f) * h,
              shelf_t = b.uniform(0.04f, 0.08f);
  // Pilasters, frieze and the shelf, with the firebox recessed into the wall behind.
  for (float s : {-1.0f, 1.0f}) {
    b.box({s * 0.5f * ow, -0.5f * d, 0}, {s * 0.5f * w, 0.5f * d, h - shelf_t});
    if (b.chance(0.3f)) {
      const float x = s * 0.25f * (w + ow);
      b.lathe(
          closed_profile(std::vector<Vec2f>{{0.06f, 0}, {0.05f, 0.05f}, {0.045f, oh - 0.05f}, {0.06f, oh}}),
          16, Affine3f(Eigen::Translation3f(x, -0.5f * d - 0.05f, 0)));
    }
  }
  b.box({-0.5f * ow, -0.5f * d, oh}, {0.5f * ow, 0.5f * d, h - shelf_t});
  const float over = b.uniform(0.03f, 0.12f);
  b.box({-0.5f * w - over, -0.5f * d - over, h - shelf_t}, {0.5f * w + over, 0.5f * d, h});
  const float recess = b.uniform(0.25f, 0.4f), back = 0.5f * d + recess;
  b.box({-0.5f * ow, back - 0.04f, 0}, {0.5f * ow, back, oh});
  b.box({-0.5f * ow, 0.5f * d, oh - 0.04f}, {0.5f * ow, back, oh});
  for (float s : {-1.0f, 1.0f})
    b.box({s * 0.5f * ow - 0.02f, 0.5f * d, 0}, {s * 0.5f * ow + 0.02f, back, oh});
  if (b.chance(0.7f)) {
    const float hearth_d = b.uniform(0.3f, 0.5f), hearth_h = b.uniform(0.03f, 0.06f);
    b.box({-0.55f * w, -0.5f * d - hearth_d, 0}, {0.55f * w, 0.5f * d, hearth_h});
  }
  if (b.chance(0.4f))  // logs in the grate
    for (int i = 0; i < 3; ++i)
      b.rod({-0.3f * ow, 0.5f * d + 0.1f + 0.05f * float(i), 0.06f + 0.04f * float(i % 2)},
            {0.3f * ow, 0.5f * d + 0.1f + 0.05f * float(i), 0.06f + 0.04f * float(i % 2)}, 0.04f, 8);
  if (b.chance(0.4f))  // candlesticks on the shelf
    for (float s : {-1.0f, 1.0f})
      b.rod({s * 0.35f * w, 0, h}, {s * 0.35f * w, 0, h + b.uniform(0.15f, 0.3f)}, 0.025f, 8);
  if (b.chance(0.2f)) b.box({-0.4f * ow, 0.3f * d, h}, {0.4f * ow, 0.5f * d, h + b.uniform(0.4f, 0.7f)});
}

void make_glass_box(CadBuilder& b) {
  const float w = b.uniform(0.4f, 1.2f), d = b.uniform(0.3f, 0.7f), h = b.uniform(0.3f, 1.2f);
  float z0 = 0;
  switch (b.integer(0, 2)) {
    case 0:
      z0 = b.uniform(0.1f, 0.8f);
      b.box({-0.5f * w, -0.5f * d, 0}, {0.5f * w, 0.5f * d, z0});
      break;
    case 1:
      z0 = b.uniform(0.4f, 0.8f);
      four_legs(b, {-0.5f * w, -0.5f * d}, {0.5f * w, 0.5f * d}, 0, z0, 0.04f, LegStyle::kSquare);
      b.box({-0.5f * w, -0.5f * d, z0 - 0.03f}, {0.5f * w, 0.5f * d, z0});
      break;
    default:
      break;  // an aquarium-like case standing on the floor
  }
  // A framed case. An opaque renderer would show glass as a plain box, so half the cases leave the
  // panes out (clear glass) and show what is inside; the others have a glass front and back only.
  const float g = 0.006f;
  const Vec3f lo(-0.5f * w, -0.5f * d, z0), hi(0.5f * w, 0.5f * d, z0 + h);
  box_edges(b, lo, hi, b.uniform(0.012f, 0.03f));
  b.box(lo, {hi.x(), hi.y(), lo.z() + g});
  if (b.chance(0.5f)) {
    b.box(lo, {hi.x(), lo.y() + g, hi.z()});
    b.box({lo.x(), hi.y() - g, lo.z()}, hi);
  }
  const int shelves = b.integer(0, 3);
  for (int i = 0; i < shelves; ++i) {
    const float z = z0 + h * float(i + 1) / float(shelves + 1);
    b.box({lo.x() + g, lo.y() + g, z}, {hi.x() - g, hi.y() - g, z + g});
  }
  const int items = b.integer(1, 5);
  for (int i = 0; i < items; ++i) {
    const float s = b.uniform(0.04f, 0.12f) * std::min(w, h);
    const float x = b.uniform(-0.35f, 0.35f) * w, y = b.uniform(-0.3f, 0.3f) * d;
    const Vec3f at(x, y, z0 + g);
    if (b.chance(0.5f))
      b.sphere(at + Vec3f(0, 0, s), s, 6, 10);
    else
      b.box(at - Vec3f(s, s, 0), at + Vec3f(s, s, 2 * s));
  }
}

}  // namespace mapsim::cad
