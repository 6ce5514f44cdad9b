// Devices and appliances: keyboards, laptops, screens, radios, consoles, cooker hoods; metres.
#include <cmath>

#include "cad/generators.hpp"

namespace mapsim::cad {

namespace {

// Key caps in a grid on a plane at height z, from (x0, y0) towards +x (columns) and +y (rows); the
// front row may merge its middle half into a space bar.
void key_grid(CadBuilder& b, float x0, float y0, float z, int rows, int cols, float pitch, float cap_h,
              bool space_bar) {
  const float gap = 0.12f * pitch;
  const int bar_from = cols / 4, bar_to = cols - cols / 4;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      float xa = x0 + float(c) * pitch + gap, xb = xa + pitch - 2 * gap;
      if (space_bar && r == 0 && c >= bar_from && c < bar_to) {
        if (c != bar_from) continue;
        xb = x0 + float(bar_to) * pitch - gap;
      }
      const float ya = y0 + float(r) * pitch + gap;
      b.box({xa, ya, z}, {xb, ya + pitch - 2 * gap, z + cap_h});
    }
}

// The local frame turning a part built along +z so that its z runs along +y (towards the back).
Affine3f z_to_back(const Vec3f& origin) {
  Affine3f xf(rot_x(float(-kPi / 2)));
  xf.translation() = origin;
  return xf;
}

}  // namespace

void make_keyboard(CadBuilder& b) {
  const float pitch = b.uniform(0.017f, 0.02f), margin = b.uniform(0.008f, 0.025f);
  const int rows = b.integer(5, 6), cols = b.integer(13, 15);
  const bool numpad = b.chance(0.5f);
  const float keys_w = pitch * float(cols + (numpad ? 5 : 0)), keys_d = pitch * float(rows);
  const float w = keys_w + 2 * margin, d = keys_d + 2 * margin + b.uniform(0.0f, 0.02f);
  const float t = b.uniform(0.012f, 0.025f), cap = b.uniform(0.005f, 0.01f);
  b.box({-0.5f * w, -0.5f * d, 0}, {0.5f * w, 0.5f * d, t});
  const float x0 = -0.5f * w + margin, y0 = -0.5f * d + margin;
  key_grid(b, x0, y0, t, rows, cols, pitch, cap, true);
  if (numpad) key_grid(b, x0 + pitch * float(cols + 1), y0, t, rows - 1, 4, pitch, cap, false);
  if (b.chance(0.25f)) b.box({-0.5f * w, -0.5f * d - 0.07f, 0}, {0.5f * w, -0.5f * d, 0.7f * t});
}

void make_laptop(CadBuilder& b) {
  const float w = b.uniform(0.3f, 0.4f), d = w * b.uniform(0.65f, 0.72f), t = b.uniform(0.012f, 0.025f);
  b.box({-0.5f * w, -0.5f * d, 0}, {0.5f * w, 0.5f * d, t});
  const int cols = b.integer(12, 14);
  const float pitch = 0.9f * w / float(cols);
  key_grid(b, -0.5f * pitch * float(cols), 0.5f * d - 0.02f - 5 * pitch, t, 5, cols, pitch, 0.002f, true);
  const float pad_w = b.uniform(0.25f, 0.35f) * w;
  b.box({-0.5f * pad_w, -0.5f * d + 0.015f, t}, {0.5f * pad_w, 0.5f * d - 0.03f - 5 * pitch, t + 0.001f});
  // The lid is built closed-shut in its own frame (x across, y from the hinge, screen face at z = 0),
  // then swung open about the hinge at the back edge.
  const float lt = b.uniform(0.005f, 0.012f), bezel = b.uniform(0.008f, 0.02f);
  CadBuilder lid;
  lid.box({-0.5f * w, 0, 0}, {0.5f * w, d, lt});
  lid.box({-0.5f * w + bezel, bezel, -0.0015f}, {0.5f * w - bezel, d - bezel, 0});
  const float open = b.uniform(float(deg_to_rad(95)), float(deg_to_rad(135)));
  Affine3f hinge(rot_x(-open) * rot_z(float(kPi)));
  hinge.translation() = Vec3f(0, 0.5f * d, t);
  b.append(lid.mesh(), hinge);
}

void make_monitor(CadBuilder& b) {
  static constexpr float kAspects[] = {16.0f / 9.0f, 16.0f / 10.0f, 4.0f / 3.0f, 21.0f / 9.0f};
  const float w = b.uniform(0.4f, 0.75f), h = w / kAspects[b.integer(0, 3)];
  const bool crt = b.chance(0.15f);
  const float t = crt ? b.uniform(0.04f, 0.06f) : b.uniform(0.012f, 0.035f), lift = b.uniform(0.06f, 0.2f);
  const float zc = lift + 0.5f * h, bezel = b.uniform(0.008f, 0.03f);
  b.box({-0.5f * w, -0.5f * t, lift}, {0.5f * w, 0.5f * t, lift + h});
  b.box({-0.5f * w + bezel, -0.5f * t - 0.002f, lift + bezel},
        {0.5f * w - bezel, -0.5f * t, lift + h - bezel});
  if (crt) {
    // The tube's tapered back.
    CadBuilder tube;
    tube.tapered_box(Vec3f::Zero(), {0.95f * w, 0.95f * h}, {0.5f * w, 0.45f * h}, b.uniform(0.5f, 0.8f) * w);
    b.append(tube.mesh(), z_to_back({0, 0.5f * t, zc}));
  } else if (b.chance(0.7f)) {
    b.box({-0.3f * w, 0.5f * t, zc - 0.3f * h},
          {0.3f * w, 0.5f * t + b.uniform(0.01f, 0.03f), zc + 0.25f * h});
  }
  const float back = 0.5f * t + (crt ? 0.0f : 0.02f);
  const float base_d = b.uniform(0.15f, 0.25f), base_y = back;
  // Neck from the base up to the back of the panel, then the foot.
  b.beam({0, base_y, 0.01f}, {0, back, zc - 0.1f * h}, b.uniform(0.025f, 0.05f));
  switch (b.integer(0, 2)) {
    case 0:
      b.lathe(closed_profile(std::vector<Vec2f>{{0.5f * base_d, 0}, {0.48f * base_d, 0.015f}}), 32,
              scaled({0, base_y - 0.2f * base_d, 0}, {b.uniform(1.0f, 1.8f), 1, 1}));
      break;
    case 1:
      b.box({-0.4f * base_d, base_y - 0.7f * base_d, 0}, {0.4f * base_d, base_y + 0.3f * base_d, 0.015f});
      break;
    default:
      for (float s : {-1.0f, 1.0f})
        b.beam({0, base_y, 0.01f}, {s * 0.35f * w, base_y - 0.6f * base_d, 0.01f}, 0.02f);
  }
}

void make_radio(CadBuilder& b) {
  const float w = b.uniform(0.2f, 0.45f), h = w * b.uniform(0.35f, 0.7f), d = b.uniform(0.06f, 0.14f);
  if (b.chance(0.5f)) {
    b.extrude(rounded_rect(w, h, b.uniform(0.1f, 0.3f) * h), d,
              frame({0, -0.5f * d, 0.5f * h}, Vec3f::UnitX(), Vec3f::UnitZ(), Vec3f::UnitY()));
  } else {
    b.box({-0.5f * w, -0.5f * d, 0}, {0.5f * w, 0.5f * d, h});
  }
  const float y = -0.5f * d;
  // Speaker cones on the front: a rim, then the cone, then the dust cap, each standing out further.
  const int speakers = w > 0.3f ? 2 : b.integer(1, 2);
  const float sr = std::min(0.4f * h, 0.45f * w / float(speakers));
  for (int i = 0; i < speakers; ++i) {
    const float x = speakers == 1 ? -0.2f * w : (i == 0 ? -0.28f : 0.28f) * w;
    const Vec3f c(x, y, 0.45f * h);
    b.rod(c, c - Vec3f(0, 0.004f, 0), sr, 24);
    b.rod(c, c - Vec3f(0, 0.01f, 0), 0.6f * sr, 20);
    b.sphere(c - Vec3f(0, 0.01f, 0), 0.2f * sr, 5, 10);
  }
  const float dx = speakers == 1 ? 0.2f * w : 0.0f;
  b.box({dx - 0.12f * w, y - 0.003f, 0.75f * h}, {dx + 0.12f * w, y, 0.9f * h});
  const int knobs = b.integer(2, 4);
  for (int i = 0; i < knobs; ++i) {
    const float x = dx + (float(i) - 0.5f * float(knobs - 1)) * 0.08f * w;
    b.rod({x, y, 0.6f * h}, {x, y - 0.015f, 0.6f * h}, 0.015f, 12);
  }
  if (b.chance(0.5f)) {
    const float a = b.uniform(-0.6f, 0.6f);
    b.rod({0.45f * w, 0.3f * d, 0.95f * h},
          Vec3f(0.45f * w, 0.3f * d, 0.95f * h) +
              b.uniform(0.5f, 1.1f) * w * Vec3f(std::sin(a), 0, std::cos(a)),
          0.004f, 6);
  }
  if (b.chance(0.5f)) {
    const float lift = b.uniform(0.05f, 0.12f) * w;
    std::vector<Vec3f> handle;
    for (int k = 0; k <= 8; ++k) {
      const float a = float(kPi) * float(k) / 8.0f;
      handle.emplace_back(-0.35f * w * std::cos(a), 0, h - 0.01f + lift * std::sin(a));
    }
    b.tube(handle, 0.012f, 8);
  }
}

void make_xbox(CadBuilder& b) {
  const int kind = b.integer(0, 2);  // original (box with an X badge), 360 (flared side panels), slim slab
  const float w = b.uniform(0.26f, 0.32f), h = b.uniform(0.06f, 0.1f), d = b.uniform(0.22f, 0.3f);
  CadBuilder c;
  c.box({-0.5f * w, -0.5f * d, 0}, {0.5f * w, 0.5f * d, h});
  if (kind == 0) {
    // The round badge on top with an X across it.
    const float r = b.uniform(0.15f, 0.25f) * w;
    c.rod({0, -0.1f * d, h}, {0, -0.1f * d, h + 0.01f}, r, 24);
    for (float s : {-1.0f, 1.0f})
      c.box({0, -0.1f * d, h + 0.012f}, {1.6f * r, 0.25f * r, 0.006f}, rot_z(s * 0.785f));
    for (int k = 0; k < 4; ++k)
      c.box({(-0.3f + 0.2f * float(k)) * w - 0.012f, -0.5f * d - 0.004f, 0.2f * h},
            {(-0.3f + 0.2f * float(k)) * w + 0.012f, -0.5f * d, 0.45f * h});
  } else if (kind == 1) {
    for (float s : {-1.0f, 1.0f})
      c.extrude(rounded_rect(1.05f * d, 1.12f * h, 0.3f * h), 0.012f,
                frame({s * 0.5f * w, 0, 0.5f * h}, Vec3f::UnitY(), Vec3f::UnitZ(), s * Vec3f::UnitX()));
    c.lathe(std::vector<Vec2f>{{0.025f, 0}, {0.025f, 0.004f}, {0.015f, 0.004f}, {0.015f, 0}, {0.025f, 0}}, 20,
            z_to_back({0.3f * w, -0.5f * d, 0.5f * h}) * Affine3f(rot_x(float(kPi))));
  } else {
    // Vent ribs over the back of the top.
    const int ribs = b.integer(8, 16);
    for (int k = 0; k < ribs; ++k) {
      const float y = float(k) / float(ribs) * 0.5f * d;
      c.box({-0.45f * w, y, h}, {0.05f * w, y + 0.25f * d / float(ribs), h + 0.004f});
    }
  }
  // Disc slot and power button on the front.
  c.box({-0.35f * w, -0.5f * d - 0.003f, 0.6f * h}, {0.15f * w, -0.5f * d, 0.68f * h});
  c.rod({0.35f * w, -0.5f * d, 0.6f * h}, {0.35f * w, -0.5f * d - 0.004f, 0.6f * h}, 0.01f, 12);
  if (b.chance(0.3f)) {
    // Standing on its side on two feet.
    Affine3f stand(rot_y(float(kPi / 2)));
    stand.translation() = Vec3f(0, 0, 0.5f * w + 0.012f);
    b.append(c.mesh(), stand);
    for (float s : {-1.0f, 1.0f})
      b.box({-0.7f * h, s * 0.3f * d - 0.02f, 0}, {0.7f * h, s * 0.3f * d + 0.02f, 0.012f});
  } else {
    b.append(c.mesh());
  }
  if (b.chance(0.3f)) {
    // A controller lying in front: body, two grips, two sticks.
    const Vec3f at(b.uniform(-0.3f, 0.3f) * w, -0.5f * d - 0.12f, 0.025f);
    b.ellipsoid(at, {0.06f, 0.04f, 0.02f});
    for (float s : {-1.0f, 1.0f}) {
      b.ellipsoid(at + Vec3f(s * 0.05f, -0.035f, -0.003f), {0.022f, 0.04f, 0.018f}, rot_z(s * 0.4f), 6, 10);
      b.rod(at + Vec3f(s * 0.025f, 0.005f, 0.015f), at + Vec3f(s * 0.025f, 0.005f, 0.03f), 0.008f, 8);
    }
  }
}

void make_range_hood(CadBuilder& b) {
  const float w = b.uniform(0.6f, 0.9f), d = b.uniform(0.45f, 0.55f), slab = b.uniform(0.03f, 0.08f);
  const bool island = b.chance(0.25f);
  const float cw = b.uniform(0.25f, 0.4f) * w, cd = b.uniform(0.25f, 0.45f) * d;
  const float chimney_y = island ? 0.0f : 0.5f * d - 0.5f * cd;
  float top = slab;
  b.box({-0.5f * w, -0.5f * d, 0}, {0.5f * w, 0.5f * d, slab});
  switch (b.integer(0, 2)) {
    case 0: {  // pyramid canopy
      const float ch = b.uniform(0.12f, 0.3f);
      b.tapered_box({0, 0, slab}, {w, d}, {cw, cd}, ch, {0, chimney_y});
      top += ch;
      break;
    }
    case 1: {  // box hood
      const float bh = b.uniform(0.08f, 0.2f);
      b.box({-0.5f * w, -0.5f * d, slab}, {0.5f * w, 0.5f * d, slab + bh});
      top += bh;
      break;
    }
    default: {  // a tilted glass visor in front of a flat hood
      const float gh = b.uniform(0.15f, 0.3f);
      b.box({0, -0.15f * d, slab + 0.5f * gh}, {w, 0.006f, gh / std::cos(0.5f)}, rot_x(0.5f));
      b.box({-0.5f * cw, chimney_y - 0.5f * cd, slab}, {0.5f * cw, chimney_y + 0.5f * cd, slab + gh});
      top += gh;
    }
  }
  b.box({-0.5f * cw, chimney_y - 0.5f * cd, top},
        {0.5f * cw, chimney_y + 0.5f * cd, top + b.uniform(0.35f, 0.8f)});
  // Control buttons along the front edge.
  const int buttons = b.integer(0, 5);
  for (int i = 0; i < buttons; ++i) {
    const float x = 0.25f * w + 0.04f * float(i) - 0.1f * w;
    b.box({x, -0.5f * d - 0.004f, 0.3f * slab}, {x + 0.02f, -0.5f * d, 0.7f * slab});
  }
}

}  // namespace mapsim::cad
