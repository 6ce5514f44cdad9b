// Furniture: seats, tables and cabinets, in metres, standing on z = 0, front towards -y.
#include <cmath>

#include "cad/generators.hpp"

namespace mapsim::cad {

namespace {

LegStyle random_leg_style(CadBuilder& b) { return static_cast<LegStyle>(b.integer(0, 2)); }

// Open-fronted carcass of panels `t` thick over [-w/2, w/2] x [-d/2, d/2] x [z0, z1], with a back.
void carcass(CadBuilder& b, float w, float d, float z0, float z1, float t) {
  b.box({-0.5f * w, -0.5f * d, z0}, {0.5f * w, 0.5f * d, z0 + t});
  b.box({-0.5f * w, -0.5f * d, z1 - t}, {0.5f * w, 0.5f * d, z1});
  b.box({-0.5f * w, -0.5f * d, z0}, {-0.5f * w + t, 0.5f * d, z1});
  b.box({0.5f * w - t, -0.5f * d, z0}, {0.5f * w, 0.5f * d, z1});
  b.box({-0.5f * w, 0.5f * d - t, z0}, {0.5f * w, 0.5f * d, z1});
}

// What a cabinet stands on, `h` high: a recessed plinth, short legs or bun feet. Returns its height.
float cabinet_base(CadBuilder& b, float w, float d, float h) {
  switch (b.integer(0, 2)) {
    case 0:
      b.box({-0.5f * w + 0.02f, -0.5f * d + 0.03f, 0}, {0.5f * w - 0.02f, 0.5f * d - 0.01f, h});
      break;
    case 1: {
      const float thickness = b.uniform(0.03f, 0.06f), splay = b.uniform(0.0f, 0.02f);
      four_legs(b, {-0.5f * w, -0.5f * d}, {0.5f * w, 0.5f * d}, 0, h, thickness, random_leg_style(b), splay);
      break;
    }
    default:
      for (int k = 0; k < 4; ++k)
        b.ellipsoid(Vec3f((k & 1 ? 0.45f : -0.45f) * w, (k & 2 ? 0.4f : -0.4f) * d, 0.5f * h),
                    Vec3f(0.035f, 0.035f, 0.5f * h), Mat3f::Identity(), 5, 8);
  }
  return h;
}

// A top slab over [-w/2, w/2] x [-d/2, d/2] at z, overhanging by `over`.
void top_slab(CadBuilder& b, float w, float d, float z, float t, float over) {
  b.box({-0.5f * w - over, -0.5f * d - over, z}, {0.5f * w + over, 0.5f * d + over, z + t});
}

// A chair back rising from (x in [-w/2, w/2], y, z) along `up`: a panel, spindles or rails.
void seat_back(CadBuilder& b, float w, float y, float z, float height, float tilt, float post) {
  const Vec3f up(0, std::sin(tilt), std::cos(tilt));
  const Vec3f base(0, y, z);
  const int style = b.integer(0, 2);
  if (style == 0) {
    b.box(base + 0.5f * height * up, {w, b.uniform(0.02f, 0.06f), height}, rot_x(-tilt));
    return;
  }
  for (float side : {-1.0f, 1.0f}) {
    const Vec3f foot(side * (0.5f * w - 0.5f * post), y, z);
    b.beam(foot, foot + height * up, post);
  }
  const float rail = b.uniform(0.05f, 0.12f);
  b.box(base + (height - 0.5f * rail) * up, {w, 0.8f * post, rail}, rot_x(-tilt));
  const int n = b.integer(2, 5);
  for (int i = 0; i < n; ++i) {
    if (style == 1) {  // vertical spindles
      const float x = (float(i + 1) / float(n + 1) - 0.5f) * (w - post);
      b.beam(Vec3f(x, y, z), Vec3f(x, y, z) + (height - rail) * up, 0.6f * post);
    } else {  // horizontal rails
      const float f = float(i + 1) / float(n + 1) * (height - rail);
      b.box(base + f * up, {w - post, 0.6f * post, 0.5f * rail}, rot_x(-tilt));
    }
  }
}

}  // namespace

void make_chair(CadBuilder& b) {
  const float w = b.uniform(0.40f, 0.58f), d = b.uniform(0.40f, 0.55f);
  const float seat_z = b.uniform(0.40f, 0.50f), seat_t = b.uniform(0.025f, 0.08f);
  const float post = b.uniform(0.025f, 0.05f);
  const float back_h = b.uniform(0.35f, 0.65f) + seat_t, tilt = b.uniform(0.0f, 0.25f);
  b.box({-0.5f * w, -0.5f * d, seat_z - seat_t}, {0.5f * w, 0.5f * d, seat_z});
  seat_back(b, w, 0.5f * d - 0.5f * post, seat_z - seat_t, back_h, tilt, post);
  if (b.chance(0.2f)) {
    // Swivel office chair: a gas column on a five-star base with casters.
    b.rod({0, 0, 0.08f}, {0, 0, seat_z - seat_t}, b.uniform(0.02f, 0.035f));
    const int arms = b.integer(4, 5);
    const float reach = b.uniform(0.25f, 0.32f);
    for (int k = 0; k < arms; ++k) {
      const float a = float(2.0 * kPi * k / arms);
      const Vec3f tip(reach * std::cos(a), reach * std::sin(a), 0.05f);
      b.beam({0, 0, 0.08f}, tip, 0.035f);
      b.sphere(tip - Vec3f(0, 0, 0.025f), 0.025f, 5, 8);
    }
  } else {
    const float leg = b.uniform(0.025f, 0.05f);
    const float splay = b.chance(0.3f) ? b.uniform(0.01f, 0.05f) : 0.0f;
    four_legs(b, {-0.5f * w, -0.5f * d}, {0.5f * w, 0.5f * d}, 0, seat_z - seat_t, leg, random_leg_style(b),
              splay);
    if (splay == 0.0f && b.chance(0.4f)) {
      const float z = b.uniform(0.1f, 0.2f), x = 0.5f * w - 0.5f * leg, y = 0.5f * d - 0.5f * leg;
      for (float s : {-1.0f, 1.0f}) b.beam({s * x, -y, z}, {s * x, y, z}, 0.6f * leg);
      b.beam({-x, -y, z + 0.05f}, {x, -y, z + 0.05f}, 0.6f * leg);
    }
  }
  if (b.chance(0.3f)) {
    const float arm_z = seat_z + b.uniform(0.17f, 0.25f), x = 0.5f * w - 0.02f;
    for (float s : {-1.0f, 1.0f}) {
      b.box({s * x - 0.025f, -0.5f * d + 0.02f, arm_z - 0.03f}, {s * x + 0.025f, 0.5f * d, arm_z});
      b.beam({s * x, -0.5f * d + 0.05f, seat_z}, {s * x, -0.5f * d + 0.05f, arm_z - 0.03f}, 0.03f);
    }
  }
}

void make_stool(CadBuilder& b) {
  const float h = b.chance(0.4f) ? b.uniform(0.65f, 0.8f) : b.uniform(0.4f, 0.55f);
  const float r = b.uniform(0.14f, 0.22f), t = b.uniform(0.03f, 0.07f);
  const bool square = b.chance(0.25f);
  if (square)
    b.box({-r, -r, h - t}, {r, r, h});
  else
    b.rod({0, 0, h - t}, {0, 0, h}, r, 24);
  if (b.chance(0.3f)) {
    // Bar stool: one column on a disc, with a foot ring.
    b.rod({0, 0, 0}, {0, 0, 0.02f}, b.uniform(0.8f, 1.1f) * r, 24);
    b.rod({0, 0, 0.02f}, {0, 0, h - t}, b.uniform(0.02f, 0.04f));
    if (b.chance(0.6f)) {
      const float z = 0.4f * h, rr = b.uniform(0.8f, 1.0f) * r;
      std::vector<Vec3f> ring;
      for (int k = 0; k <= 16; ++k) {
        const float a = float(2.0 * kPi * k / 16);
        ring.emplace_back(rr * std::cos(a), rr * std::sin(a), z);
      }
      b.tube(ring, 0.012f);
      b.beam({-rr, 0, z}, {rr, 0, z}, 0.015f);
    }
    return;
  }
  const int legs = b.integer(3, 4);
  const float leg = b.uniform(0.025f, 0.04f), splay = b.uniform(0.0f, 0.12f), inset = 0.75f * r;
  std::vector<Vec3f> feet, tops;
  for (int k = 0; k < legs; ++k) {
    const float a = float(2.0 * kPi * (k + 0.5) / legs);
    const Vec3f dir(std::cos(a), std::sin(a), 0);
    tops.push_back(inset * dir + Vec3f(0, 0, h - t));
    feet.push_back((inset + splay) * dir);
    b.tapered_rod(feet.back(), tops.back(), 0.35f * leg, 0.5f * leg);
  }
  // Rungs between neighbouring legs at a third of the height.
  if (b.chance(0.7f)) {
    const float f = b.uniform(0.25f, 0.4f);
    for (int k = 0; k < legs; ++k) {
      const Vec3f a = feet[k] + f * (tops[k] - feet[k]);
      const Vec3f c = feet[(k + 1) % legs] + f * (tops[(k + 1) % legs] - feet[(k + 1) % legs]);
      b.rod(a, c, 0.3f * leg, 6);
    }
  }
}

void make_bench(CadBuilder& b) {
  const float len = b.uniform(1.0f, 2.0f), d = b.uniform(0.3f, 0.5f), h = b.uniform(0.4f, 0.5f);
  const float t = b.uniform(0.03f, 0.06f);
  if (b.chance(0.5f)) {
    b.box({-0.5f * len, -0.5f * d, h - t}, {0.5f * len, 0.5f * d, h});
  } else {
    const int slats = b.integer(3, 5);
    const float gap = 0.015f, sw = (d - gap * float(slats - 1)) / float(slats);
    for (int i = 0; i < slats; ++i) {
      const float y = -0.5f * d + float(i) * (sw + gap);
      b.box({-0.5f * len, y, h - t}, {0.5f * len, y + sw, h});
    }
  }
  const float inset = b.uniform(0.05f, 0.2f) * len;
  switch (b.integer(0, 2)) {
    case 0:  // two slab ends
      for (float s : {-1.0f, 1.0f})
        b.box({s * (0.5f * len - inset) - 0.025f, -0.45f * d, 0},
              {s * (0.5f * len - inset) + 0.025f, 0.45f * d, h - t});
      break;
    case 1: {
      const LegStyle style = random_leg_style(b);
      four_legs(b, {-0.5f * len + inset, -0.5f * d}, {0.5f * len - inset, 0.5f * d}, 0, h - t, 0.05f, style,
                b.uniform(0.0f, 0.04f));
      break;
    }
    default:  // A-frames
      for (float s : {-1.0f, 1.0f}) {
        const float x = s * (0.5f * len - inset);
        b.beam({x, -0.5f * d, 0}, {x, 0, h - t}, 0.05f);
        b.beam({x, 0.5f * d, 0}, {x, 0, h - t}, 0.05f);
      }
  }
  if (b.chance(0.4f)) {
    // Park-bench backrest: boards between two leaning posts.
    const float tilt = b.uniform(0.1f, 0.3f), back_h = b.uniform(0.3f, 0.45f);
    const Vec3f up(0, std::sin(tilt), std::cos(tilt));
    for (float s : {-1.0f, 1.0f}) {
      const Vec3f foot(s * (0.5f * len - inset), 0.5f * d - 0.03f, h - t);
      b.beam(foot, foot + back_h * up, 0.05f);
    }
    const int boards = b.integer(2, 4);
    for (int i = 0; i < boards; ++i)
      b.box(Vec3f(0, 0.5f * d, h) + (float(i + 1) / float(boards) * back_h - 0.04f) * up,
            {len, 0.025f, 0.07f}, rot_x(-tilt));
  }
}

void make_sofa(CadBuilder& b) {
  const int seats = b.integer(1, 3);
  const float seat_w = b.uniform(0.55f, 0.7f), arm_w = b.uniform(0.08f, 0.25f);
  const float len = float(seats) * seat_w, d = b.uniform(0.8f, 1.0f);
  const float leg_h = b.uniform(0.03f, 0.15f), seat_z = b.uniform(0.4f, 0.47f),
              cushion = b.uniform(0.1f, 0.18f);
  const float back_z = b.uniform(0.75f, 0.95f), back_t = b.uniform(0.15f, 0.25f);
  const bool arms = b.chance(0.85f);
  const float arm_z = b.uniform(0.55f, 0.7f);
  const float half = 0.5f * len + (arms ? arm_w : 0.0f);
  b.box({-half, -0.5f * d, leg_h}, {half, 0.5f * d, seat_z - cushion});
  b.box({-half, 0.5f * d - back_t, seat_z - cushion}, {half, 0.5f * d, back_z});
  for (int i = 0; i < seats; ++i) {
    const float x0 = -0.5f * len + float(i) * seat_w;
    b.box({x0 + 0.01f, -0.5f * d + 0.02f, seat_z - cushion},
          {x0 + seat_w - 0.01f, 0.5f * d - back_t, seat_z});
    if (b.chance(0.6f))
      b.box({x0 + 0.02f, 0.5f * d - back_t - 0.12f, seat_z},
            {x0 + seat_w - 0.02f, 0.5f * d - back_t, back_z - 0.05f});
  }
  if (arms) {
    const bool rolled = b.chance(0.4f);
    for (float s : {-1.0f, 1.0f}) {
      const float x0 = s * (0.5f * len), x1 = s * half;
      b.box({std::min(x0, x1), -0.5f * d, leg_h}, {std::max(x0, x1), 0.5f * d, arm_z});
      if (rolled)
        b.rod({0.5f * (x0 + x1), -0.5f * d, arm_z}, {0.5f * (x0 + x1), 0.5f * d, arm_z}, 0.5f * arm_w, 12);
    }
  }
  if (b.chance(0.2f)) {
    // Chaise: a seat section running forward at one end, making an L.
    const float x0 = b.chance(0.5f) ? -0.5f * len : 0.5f * len - seat_w, ext = b.uniform(0.5f, 0.8f);
    b.box({x0, -0.5f * d - ext, leg_h}, {x0 + seat_w, -0.5f * d, seat_z - cushion});
    b.box({x0 + 0.01f, -0.5f * d - ext + 0.02f, seat_z - cushion}, {x0 + seat_w - 0.01f, -0.5f * d, seat_z});
  }
  if (leg_h > 0.05f)
    four_legs(b, {-half, -0.5f * d}, {half, 0.5f * d}, 0, leg_h, 0.04f, random_leg_style(b), 0.0f);
}

void make_bed(CadBuilder& b) {
  const float w = b.uniform(0.9f, 1.9f), len = b.uniform(1.9f, 2.2f);
  const float frame_z = b.uniform(0.15f, 0.35f), frame_t = b.uniform(0.05f, 0.12f);
  const float mattress = b.uniform(0.15f, 0.3f), head_h = b.uniform(0.35f, 0.9f);
  // The head is at +y, the foot at -y.
  b.box({-0.5f * w, -0.5f * len, frame_z - frame_t}, {0.5f * w, 0.5f * len, frame_z});
  const float top = frame_z + mattress;
  b.box({-0.5f * w + 0.02f, -0.5f * len + 0.02f, frame_z}, {0.5f * w - 0.02f, 0.5f * len - 0.02f, top});
  const float board = b.uniform(0.03f, 0.08f);
  b.box({-0.5f * w, 0.5f * len, 0}, {0.5f * w, 0.5f * len + board, top + head_h});
  if (b.chance(0.5f))
    b.box({-0.5f * w, -0.5f * len - board, 0}, {0.5f * w, -0.5f * len, top + b.uniform(0.0f, 0.4f)});
  const bool posts = b.chance(0.2f);
  const float post_h = posts ? top + head_h + b.uniform(0.5f, 1.0f) : frame_z;
  const float post_t = b.uniform(0.05f, 0.09f);
  four_legs(b, {-0.5f * w, -0.5f * len}, {0.5f * w, 0.5f * len + board}, 0, post_h, post_t,
            random_leg_style(b), 0.0f);
  const int pillows = w > 1.3f ? 2 : b.integer(1, 2);
  for (int i = 0; i < pillows; ++i) {
    const float x = (float(i) + 0.5f) / float(pillows) * w - 0.5f * w;
    b.ellipsoid({x, 0.5f * len - 0.25f, top + 0.05f}, {0.4f * w / float(pillows), 0.17f, 0.07f});
  }
  if (b.chance(0.5f)) {
    // A duvet over the lower part, hanging a little over the sides.
    const float start = b.uniform(0.45f, 0.65f) * len;
    b.box({-0.5f * w - 0.03f, -0.5f * len - 0.03f, top - 0.1f},
          {0.5f * w + 0.03f, -0.5f * len + start, top + 0.04f});
  }
}

void make_table(CadBuilder& b) {
  const float h = b.chance(0.25f) ? b.uniform(0.35f, 0.5f) : b.uniform(0.68f, 0.8f);
  const float t = b.uniform(0.02f, 0.06f);
  if (b.chance(0.3f)) {
    const float r = b.uniform(0.35f, 0.65f);
    b.rod({0, 0, h - t}, {0, 0, h}, r, 32);
    if (b.chance(0.6f)) {
      b.rod({0, 0, 0}, {0, 0, h - t}, b.uniform(0.03f, 0.08f), 16);
      const int feet = b.integer(3, 4);
      const float reach = b.uniform(0.45f, 0.7f) * r;
      for (int k = 0; k < feet; ++k) {
        const float a = float(2.0 * kPi * k / feet);
        b.beam({0, 0, 0.03f}, {reach * std::cos(a), reach * std::sin(a), 0.03f}, 0.06f);
      }
    } else {
      const float s = 0.55f * r, leg = b.uniform(0.03f, 0.06f), splay = b.uniform(0.0f, 0.08f);
      four_legs(b, {-s, -s}, {s, s}, 0, h - t, leg, random_leg_style(b), splay);
    }
    return;
  }
  const float w = b.uniform(0.8f, 2.0f), d = b.uniform(0.5f, 1.0f) * std::min(w, 1.1f);
  b.box({-0.5f * w, -0.5f * d, h - t}, {0.5f * w, 0.5f * d, h});
  const float inset = b.uniform(0.0f, 0.1f), leg = b.uniform(0.04f, 0.09f);
  const Vec2f lo(-0.5f * w + inset, -0.5f * d + inset), hi(0.5f * w - inset, 0.5f * d - inset);
  if (b.chance(0.15f)) {
    // Trestle: two end frames joined by a stretcher.
    for (float s : {-1.0f, 1.0f}) {
      b.box({s * hi.x() - 0.5f * leg, lo.y() + 0.1f, 0.05f}, {s * hi.x() + 0.5f * leg, hi.y() - 0.1f, h - t});
      b.box({s * hi.x() - leg, lo.y(), 0}, {s * hi.x() + leg, hi.y(), 0.05f});
    }
    b.box({lo.x(), -0.03f, 0.25f * h}, {hi.x(), 0.03f, 0.25f * h + 0.08f});
    return;
  }
  const LegStyle style = random_leg_style(b);
  four_legs(b, lo, hi, 0, h - t, leg, style, b.chance(0.2f) ? b.uniform(0.01f, 0.05f) : 0.0f);
  if (b.chance(0.5f)) {
    const float apron = b.uniform(0.06f, 0.12f), a = 0.3f * leg;
    b.box({lo.x() + a, lo.y() + a, h - t - apron}, {hi.x() - a, lo.y() + a + 0.02f, h - t});
    b.box({lo.x() + a, hi.y() - a - 0.02f, h - t - apron}, {hi.x() - a, hi.y() - a, h - t});
    b.box({lo.x() + a, lo.y() + a, h - t - apron}, {lo.x() + a + 0.02f, hi.y() - a, h - t});
    b.box({hi.x() - a - 0.02f, lo.y() + a, h - t - apron}, {hi.x() - a, hi.y() - a, h - t});
  }
  if (h < 0.55f && b.chance(0.4f)) b.box({lo.x(), lo.y(), 0.1f}, {hi.x(), hi.y(), 0.12f});
}

void make_desk(CadBuilder& b) {
  const float w = b.uniform(1.0f, 1.8f), d = b.uniform(0.5f, 0.8f), h = b.uniform(0.72f, 0.78f);
  const float t = b.uniform(0.025f, 0.05f), ped_w = b.uniform(0.35f, 0.45f);
  b.box({-0.5f * w, -0.5f * d, h - t}, {0.5f * w, 0.5f * d, h});
  const int pedestals = b.integer(0, 2);
  const bool bars = b.chance(0.5f);
  // Pedestals sit at the right end first, then the left; open ends get a leg panel or two legs.
  for (int side = 0; side < 2; ++side) {
    const float s = side == 0 ? 1.0f : -1.0f;
    const float x_out = s * 0.5f * w, x_in = s * (0.5f * w - ped_w);
    if (side < pedestals) {
      b.box({std::min(x_out, x_in), -0.5f * d + 0.02f, 0}, {std::max(x_out, x_in), 0.5f * d, h - t});
      drawer_fronts(b, std::min(x_out, x_in), std::max(x_out, x_in), 0.05f, h - t - 0.01f, -0.5f * d + 0.02f,
                    b.integer(2, 4), 1, bars);
    } else if (b.chance(0.5f)) {
      b.box({x_out - s * 0.04f, -0.5f * d + 0.03f, 0}, {x_out, 0.5f * d - 0.03f, h - t});
    } else {
      const float x = x_out - s * 0.04f;
      b.beam({x, -0.5f * d + 0.05f, 0}, {x, -0.5f * d + 0.05f, h - t}, 0.05f);
      b.beam({x, 0.5f * d - 0.05f, 0}, {x, 0.5f * d - 0.05f, h - t}, 0.05f);
    }
  }
  if (b.chance(0.7f))
    b.box({-0.5f * w + 0.04f, 0.5f * d - 0.04f, 0.3f * h}, {0.5f * w - 0.04f, 0.5f * d - 0.02f, h - t});
  if (pedestals == 0 && b.chance(0.5f))
    drawer_fronts(b, -0.25f * w, 0.25f * w, h - t - 0.12f, h - t, -0.5f * d + 0.03f, 1, b.integer(1, 2),
                  bars);
  if (b.chance(0.25f)) {
    // Hutch: a shelf unit standing on the back of the top.
    const float hh = b.uniform(0.4f, 0.8f), hd = b.uniform(0.2f, 0.3f);
    CadBuilder hutch;
    carcass(hutch, w, hd, h, h + hh, 0.02f);
    hutch.box({-0.5f * w, -0.5f * hd, h + 0.5f * hh}, {0.5f * w, 0.5f * hd, h + 0.5f * hh + 0.02f});
    b.append(hutch.mesh(), Affine3f(Eigen::Translation3f(0, 0.5f * d - 0.5f * hd, 0)));
  }
}

void make_dresser(CadBuilder& b) {
  const float w = b.uniform(0.9f, 1.8f), h = b.uniform(0.7f, 1.2f), d = b.uniform(0.4f, 0.55f);
  const float base = cabinet_base(b, w - 0.04f, d - 0.04f, b.uniform(0.04f, 0.15f));
  const float top_t = b.uniform(0.02f, 0.04f);
  b.box({-0.5f * w + 0.02f, -0.5f * d + 0.02f, base}, {0.5f * w - 0.02f, 0.5f * d, h - top_t});
  top_slab(b, w - 0.04f, d - 0.02f, h - top_t, top_t, b.uniform(0.0f, 0.03f));
  const int cols = w > 1.2f ? b.integer(2, 3) : b.integer(1, 2), rows = b.integer(3, 5);
  drawer_fronts(b, -0.5f * w + 0.03f, 0.5f * w - 0.03f, base + 0.01f, h - top_t - 0.01f, -0.5f * d + 0.02f,
                rows, cols, b.chance(0.5f));
  if (b.chance(0.3f)) {
    // A framed mirror standing on the back of the top.
    const float mw = b.uniform(0.5f, 0.9f) * w, mh = b.uniform(0.5f, 0.9f), y = 0.5f * d - 0.03f;
    b.box({-0.5f * mw, y, h}, {0.5f * mw, y + 0.02f, h + mh});
    b.box({-0.5f * mw - 0.04f, y - 0.01f, h}, {-0.5f * mw, y + 0.03f, h + mh});
    b.box({0.5f * mw, y - 0.01f, h}, {0.5f * mw + 0.04f, y + 0.03f, h + mh});
    b.box({-0.5f * mw - 0.04f, y - 0.01f, h + mh}, {0.5f * mw + 0.04f, y + 0.03f, h + mh + 0.05f});
  }
}

void make_night_stand(CadBuilder& b) {
  const float w = b.uniform(0.4f, 0.6f), h = b.uniform(0.45f, 0.7f), d = b.uniform(0.35f, 0.5f);
  const float base = cabinet_base(b, w - 0.02f, d - 0.02f, b.uniform(0.03f, 0.2f));
  const float t = 0.02f, top_t = b.uniform(0.02f, 0.04f);
  const int drawers = b.integer(1, 3);
  const bool shelf = drawers < 3 && b.chance(0.5f);
  const float split = shelf ? base + b.uniform(0.4f, 0.6f) * (h - base) : base;
  if (shelf) carcass(b, w, d, base, split + t, t);
  b.box({-0.5f * w, -0.5f * d + 0.02f, split}, {0.5f * w, 0.5f * d, h - top_t});
  top_slab(b, w, d, h - top_t, top_t, b.uniform(0.0f, 0.03f));
  drawer_fronts(b, -0.5f * w + 0.01f, 0.5f * w - 0.01f, split + 0.01f, h - top_t - 0.005f, -0.5f * d + 0.02f,
                drawers, 1, b.chance(0.4f));
}

void make_tv_stand(CadBuilder& b) {
  const float w = b.uniform(1.1f, 2.2f), h = b.uniform(0.35f, 0.6f), d = b.uniform(0.35f, 0.5f);
  const float base = b.chance(0.5f) ? cabinet_base(b, w, d, b.uniform(0.03f, 0.15f)) : 0.0f;
  const float t = b.uniform(0.02f, 0.04f);
  carcass(b, w, d, base, h, t);
  const int cols = b.integer(2, 4);
  const float cw = (w - t) / float(cols);
  const bool bars = b.chance(0.5f);
  for (int c = 0; c < cols; ++c) {
    const float x0 = -0.5f * w + t + float(c) * cw, x1 = x0 + cw - t;
    if (c > 0) b.box({x0 - t, -0.5f * d, base}, {x0, 0.5f * d, h});
    // Each compartment: open with a shelf, a door, or drawers.
    switch (b.integer(0, 2)) {
      case 0:
        b.box({x0, -0.5f * d + 0.02f, 0.5f * (base + h)}, {x1, 0.5f * d, 0.5f * (base + h) + t});
        break;
      case 1:
        drawer_fronts(b, x0, x1, base + t, h - t, -0.5f * d, 1, 1, bars);
        break;
      default:
        drawer_fronts(b, x0, x1, base + t, h - t, -0.5f * d, 2, 1, bars);
    }
  }
  if (b.chance(0.3f)) top_slab(b, w, d, h, 0.02f, 0.03f);
}

void make_wardrobe(CadBuilder& b) {
  const float w = b.uniform(0.8f, 2.0f), h = b.uniform(1.8f, 2.3f), d = b.uniform(0.5f, 0.65f);
  const float base = cabinet_base(b, w - 0.04f, d - 0.04f, b.uniform(0.05f, 0.15f));
  b.box({-0.5f * w, -0.5f * d + 0.02f, base}, {0.5f * w, 0.5f * d, h});
  if (b.chance(0.6f))
    b.box({-0.5f * w - 0.03f, -0.5f * d - 0.01f, h}, {0.5f * w + 0.03f, 0.5f * d + 0.03f, h + 0.06f});
  float doors_z = base;
  if (b.chance(0.4f)) {
    doors_z = base + b.uniform(0.2f, 0.4f);
    drawer_fronts(b, -0.5f * w, 0.5f * w, base, doors_z, -0.5f * d + 0.02f, 1, b.integer(1, 2), true);
  }
  const int doors = w > 1.3f ? b.integer(2, 3) : b.integer(1, 2);
  const float dw = w / float(doors), gap = 0.006f, y = -0.5f * d + 0.02f;
  for (int i = 0; i < doors; ++i) {
    const float x0 = -0.5f * w + float(i) * dw + gap, x1 = x0 + dw - 2 * gap;
    b.box({x0, y - 0.02f, doors_z + gap}, {x1, y, h - gap});
    // A tall bar handle near the edge the door swings on.
    const float x = (i % 2 == 0) ? x1 - 0.05f : x0 + 0.05f, zc = doors_z + 0.5f * (h - doors_z);
    b.rod({x, y - 0.05f, zc - 0.15f}, {x, y - 0.05f, zc + 0.15f}, 0.01f, 6);
    b.rod({x, y - 0.02f, zc - 0.12f}, {x, y - 0.05f, zc - 0.12f}, 0.008f, 6);
    b.rod({x, y - 0.02f, zc + 0.12f}, {x, y - 0.05f, zc + 0.12f}, 0.008f, 6);
  }
}

void make_bookshelf(CadBuilder& b) {
  const float w = b.uniform(0.6f, 1.3f), h = b.uniform(0.9f, 2.2f), d = b.uniform(0.25f, 0.4f);
  const float t = b.uniform(0.018f, 0.035f), plinth = b.uniform(0.0f, 0.1f);
  carcass(b, w, d, 0, h, t);
  if (plinth > 0.02f) b.box({-0.5f * w + t, -0.5f * d, t}, {0.5f * w - t, -0.5f * d + t, plinth});
  const int shelves = std::max(2, int(h / b.uniform(0.28f, 0.4f)));
  const float pitch = (h - 2 * t - plinth) / float(shelves);
  const bool books = b.chance(0.75f);
  for (int s = 0; s < shelves; ++s) {
    const float z = t + plinth + float(s) * pitch;
    if (s > 0) b.box({-0.5f * w + t, -0.5f * d + 0.01f, z - t}, {0.5f * w - t, 0.5f * d - t, z});
    if (!books) continue;
    // A run of books of random widths and heights, with gaps, some shelves half full.
    const float fill = b.uniform(0.3f, 1.0f);
    float x = -0.5f * w + t + b.uniform(0.0f, 0.1f);
    while (x < -0.5f * w + t + fill * (w - 2 * t) - 0.05f) {
      const float bw = b.uniform(0.015f, 0.05f), bh = b.uniform(0.55f, 0.9f) * (pitch - t);
      b.box({x, -0.5f * d + b.uniform(0.02f, 0.08f), z}, {x + bw, 0.5f * d - t - 0.01f, z + bh});
      x += bw + (b.chance(0.1f) ? b.uniform(0.02f, 0.1f) : 0.002f);
    }
  }
}

}  // namespace mapsim::cad
