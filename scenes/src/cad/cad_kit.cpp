#include "cad/cad_kit.hpp"

#include <algorithm>
#include <cmath>

#include "mapsim/scenes/primitives.hpp"

namespace mapsim::cad {

Mat3f rot_x(float a) { return Eigen::AngleAxisf(a, Vec3f::UnitX()).toRotationMatrix(); }
Mat3f rot_y(float a) { return Eigen::AngleAxisf(a, Vec3f::UnitY()).toRotationMatrix(); }
Mat3f rot_z(float a) { return Eigen::AngleAxisf(a, Vec3f::UnitZ()).toRotationMatrix(); }

Affine3f frame(const Vec3f& origin, const Vec3f& x_axis, const Vec3f& y_axis, const Vec3f& z_axis) {
  Affine3f xf = Affine3f::Identity();
  xf.linear().col(0) = x_axis;
  xf.linear().col(1) = y_axis;
  xf.linear().col(2) = z_axis;
  xf.translation() = origin;
  return xf;
}

Affine3f scaled(const Vec3f& origin, const Vec3f& scale) {
  Affine3f xf = Affine3f::Identity();
  xf.translation() = origin;
  xf.scale(scale);
  return xf;
}

uint64_t Rng::next() {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

float Rng::uniform(float lo, float hi) {
  const float unit = static_cast<float>(next() >> 40) * 0x1p-24f;
  return lo + (hi - lo) * unit;
}

int Rng::integer(int lo, int hi) {
  return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1));
}

bool Rng::chance(float p) { return uniform(0.0f, 1.0f) < p; }

namespace {

// Rotation taking +z onto `direction` (unit).
Mat3f z_onto(const Vec3f& direction) {
  return Eigen::Quaternionf::FromTwoVectors(Vec3f::UnitZ(), direction).toRotationMatrix();
}

Affine3f placed(const Vec3f& origin, const Mat3f& rotation) {
  Affine3f xf = Affine3f::Identity();
  xf.linear() = rotation;
  xf.translation() = origin;
  return xf;
}

void add_triangle(TriangleMesh& mesh, uint32_t a, uint32_t b, uint32_t c) {
  mesh.triangles.emplace_back(a, b, c);
  mesh.triangle_classes.push_back(0);
}

uint32_t add_vertex(TriangleMesh& mesh, const Vec3f& p) {
  mesh.positions.push_back(p);
  return static_cast<uint32_t>(mesh.positions.size() - 1);
}

float cross2(const Vec2f& a, const Vec2f& b) { return a.x() * b.y() - a.y() * b.x(); }

// Ear clipping of a counter-clockwise simple polygon; returns index triples. Collinear vertices are
// dropped without a triangle, so no triangle has zero area.
std::vector<Vec3u> triangulate(std::span<const Vec2f> poly) {
  std::vector<uint32_t> ring(poly.size());
  for (uint32_t i = 0; i < ring.size(); ++i) ring[i] = i;
  std::vector<Vec3u> out;
  const auto inside = [&](const Vec2f& p, const Vec2f& a, const Vec2f& b, const Vec2f& c) {
    return cross2(b - a, p - a) >= 0 && cross2(c - b, p - b) >= 0 && cross2(a - c, p - c) >= 0;
  };
  while (ring.size() >= 3) {
    const size_t n = ring.size();
    bool clipped = false;
    for (size_t i = 0; i < n && !clipped; ++i) {
      const uint32_t ia = ring[(i + n - 1) % n], ib = ring[i], ic = ring[(i + 1) % n];
      const Vec2f &a = poly[ia], &b = poly[ib], &c = poly[ic];
      const float turn = cross2(b - a, c - b);
      // Nearly collinear (within float rounding): drop the vertex; the sliver it leaves is invisible.
      if (std::abs(turn) <= 1e-6f * (c - a).squaredNorm()) {
        ring.erase(ring.begin() + static_cast<long>(i));
        clipped = true;
        break;
      }
      if (turn < 0) continue;
      bool ear = true;
      for (uint32_t k : ring)
        if (k != ia && k != ib && k != ic && poly[k] != a && poly[k] != b && poly[k] != c &&
            inside(poly[k], a, b, c)) {
          ear = false;
          break;
        }
      if (!ear) continue;
      out.emplace_back(ia, ib, ic);
      ring.erase(ring.begin() + static_cast<long>(i));
      clipped = true;
    }
    // Rounding can leave no strict ear in a nearly degenerate polygon; stop rather than loop.
    if (!clipped) break;
  }
  return out;
}

}  // namespace

void CadBuilder::append(const TriangleMesh& part, const Affine3f& xf) {
  const uint32_t first = static_cast<uint32_t>(mesh_.positions.size());
  for (const Vec3f& p : part.positions) mesh_.positions.push_back(xf * p);
  // A mirroring transform turns the winding inside out; swap two corners to keep it outward.
  const bool mirrored = xf.linear().determinant() < 0;
  for (const Vec3u& t : part.triangles) {
    const Vec3u s = Vec3u::Constant(first) + t;
    if (mirrored)
      add_triangle(mesh_, s[0], s[2], s[1]);
    else
      add_triangle(mesh_, s[0], s[1], s[2]);
  }
}

void CadBuilder::box(const Vec3f& lo, const Vec3f& hi) {
  add_box(mesh_, lo.cwiseMin(hi), lo.cwiseMax(hi), 0);
}

void CadBuilder::box(const Vec3f& centre, const Vec3f& size, const Mat3f& rotation) {
  TriangleMesh part;
  add_box(part, -0.5f * size, 0.5f * size, 0);
  append(part, placed(centre, rotation));
}

void CadBuilder::tapered_box(const Vec3f& base_centre, const Vec2f& base, const Vec2f& top, float height,
                             const Vec2f& top_offset) {
  TriangleMesh part;
  add_box(part, Vec3f(-0.5f * base.x(), -0.5f * base.y(), 0), Vec3f(0.5f * base.x(), 0.5f * base.y(), height),
          0);
  // Move the top corners of a box: the faces stay planar quads.
  for (Vec3f& p : part.positions)
    if (p.z() > 0.5f * height) {
      p.x() = p.x() * top.x() / base.x() + top_offset.x();
      p.y() = p.y() * top.y() / base.y() + top_offset.y();
    }
  append(part, placed(base_centre, Mat3f::Identity()));
}

void CadBuilder::beam(const Vec3f& a, const Vec3f& b, float thickness) {
  const Vec3f d = b - a;
  box(0.5f * (a + b), Vec3f(thickness, thickness, d.norm()), z_onto(d.normalized()));
}

void CadBuilder::rod(const Vec3f& a, const Vec3f& b, float radius, int segments) {
  const Vec3f d = b - a;
  TriangleMesh part;
  add_cylinder(part, Vec3f::Zero(), radius, d.norm(), 0, segments);
  append(part, placed(a, z_onto(d.normalized())));
}

void CadBuilder::tapered_rod(const Vec3f& a, const Vec3f& b, float radius_a, float radius_b, int segments) {
  const Vec3f d = b - a;
  const float len = d.norm();
  const Vec2f profile[] = {{0, 0}, {radius_a, 0}, {radius_b, len}, {0, len}};
  lathe(profile, segments, placed(a, z_onto(d / len)));
}

void CadBuilder::sphere(const Vec3f& centre, float radius, int rings, int segments) {
  add_sphere(mesh_, centre, radius, 0, rings, segments);
}

void CadBuilder::ellipsoid(const Vec3f& centre, const Vec3f& radii, const Mat3f& rotation, int rings,
                           int segments) {
  TriangleMesh part;
  add_sphere(part, Vec3f::Zero(), 1.0f, 0, rings, segments);
  Affine3f xf = placed(centre, rotation);
  xf.scale(radii);
  append(part, xf);
}

void CadBuilder::lathe(std::span<const Vec2f> profile, int segments, const Affine3f& xf) {
  TriangleMesh part;
  // Per profile point: its first vertex index and whether it is a single pole vertex on the axis.
  struct Ring {
    uint32_t first;
    bool pole;
  };
  std::vector<Ring> rings;
  Vec2f last(-1, -1e30f);
  for (const Vec2f& p : profile) {
    if (p == last) continue;  // repeated points would give zero-area bands
    last = p;
    const bool pole = p.x() <= 0.0f;
    rings.push_back({static_cast<uint32_t>(part.positions.size()), pole});
    if (pole) {
      add_vertex(part, Vec3f(0, 0, p.y()));
      continue;
    }
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * kPi * s / segments;
      add_vertex(part, Vec3f(p.x() * static_cast<float>(std::cos(phi)),
                             p.x() * static_cast<float>(std::sin(phi)), p.y()));
    }
  }
  for (size_t i = 0; i + 1 < rings.size(); ++i) {
    const Ring lo = rings[i], hi = rings[i + 1];
    if (lo.pole && hi.pole) continue;
    for (int s = 0; s < segments; ++s) {
      const uint32_t s1 = static_cast<uint32_t>((s + 1) % segments), s0 = static_cast<uint32_t>(s);
      const uint32_t a0 = lo.pole ? lo.first : lo.first + s0, a1 = lo.pole ? lo.first : lo.first + s1;
      const uint32_t b0 = hi.pole ? hi.first : hi.first + s0, b1 = hi.pole ? hi.first : hi.first + s1;
      if (!lo.pole) add_triangle(part, a0, a1, b1);
      if (!hi.pole) add_triangle(part, a0, b1, b0);
    }
  }
  append(part, xf);
}

void CadBuilder::extrude(std::span<const Vec2f> outline, float depth, const Affine3f& xf) {
  std::vector<Vec2f> poly(outline.begin(), outline.end());
  double area = 0;
  for (size_t i = 0; i < poly.size(); ++i) area += cross2(poly[i], poly[(i + 1) % poly.size()]);
  if (area < 0) std::reverse(poly.begin(), poly.end());
  const uint32_t n = static_cast<uint32_t>(poly.size());
  TriangleMesh part;
  for (const Vec2f& p : poly) add_vertex(part, Vec3f(p.x(), p.y(), 0));
  for (const Vec2f& p : poly) add_vertex(part, Vec3f(p.x(), p.y(), depth));
  for (const Vec3u& t : triangulate(poly)) {
    add_triangle(part, t[0], t[2], t[1]);
    add_triangle(part, n + t[0], n + t[1], n + t[2]);
  }
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;
    if (poly[i] == poly[j]) continue;
    add_triangle(part, i, j, n + j);
    add_triangle(part, i, n + j, n + i);
  }
  append(part, xf);
}

void CadBuilder::tube(std::span<const Vec3f> path, float radius, int segments) {
  const size_t n = path.size();
  TriangleMesh part;
  // Parallel-transported ring frames, so the tube does not twist along the path.
  Vec3f normal = Vec3f::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Vec3f t = (path[std::min(i + 1, n - 1)] - path[i == 0 ? 0 : i - 1]).normalized();
    if (i == 0) normal = t.unitOrthogonal();
    normal = (normal - t * t.dot(normal)).normalized();
    const Vec3f binormal = t.cross(normal);
    for (int s = 0; s < segments; ++s) {
      const float phi = static_cast<float>(2.0 * kPi * s / segments);
      add_vertex(part, path[i] + radius * (std::cos(phi) * normal + std::sin(phi) * binormal));
    }
  }
  const uint32_t seg = static_cast<uint32_t>(segments);
  const uint32_t start = add_vertex(part, path.front()), end = add_vertex(part, path.back());
  for (uint32_t s = 0; s < seg; ++s) {
    const uint32_t s1 = (s + 1) % seg;
    for (uint32_t i = 0; i + 1 < n; ++i) {
      const uint32_t a = i * seg;
      const uint32_t b = a + seg;
      add_triangle(part, a + s, a + s1, b + s1);
      add_triangle(part, a + s, b + s1, b + s);
    }
    add_triangle(part, start, s1, s);
    const uint32_t last = static_cast<uint32_t>(n - 1) * seg;
    add_triangle(part, end, last + s, last + s1);
  }
  append(part);
}

void CadBuilder::sheet(const std::function<Vec3f(float, float)>& surface, int nu, int nv, float thickness) {
  const auto grid = [&](int i, int j) { return surface(float(i) / float(nu), float(j) / float(nv)); };
  const uint32_t w = static_cast<uint32_t>(nv + 1);
  TriangleMesh part;
  for (int layer = 0; layer < 2; ++layer)
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv; ++j) {
        const Vec3f du = grid(std::min(i + 1, nu), j) - grid(std::max(i - 1, 0), j);
        const Vec3f dv = grid(i, std::min(j + 1, nv)) - grid(i, std::max(j - 1, 0));
        Vec3f n = du.cross(dv);
        n = n.squaredNorm() > 0 ? n.normalized() : Vec3f::UnitZ();
        add_vertex(part, grid(i, j) + (layer == 0 ? 0.5f : -0.5f) * thickness * n);
      }
  const uint32_t bottom = static_cast<uint32_t>((nu + 1) * (nv + 1));
  const auto top_at = [&](int i, int j) { return static_cast<uint32_t>(i) * w + static_cast<uint32_t>(j); };
  const auto quad = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    add_triangle(part, a, b, c);
    add_triangle(part, a, c, d);
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const uint32_t a = top_at(i, j), b = top_at(i + 1, j), c = top_at(i + 1, j + 1), d = top_at(i, j + 1);
      quad(a, b, c, d);
      quad(bottom + a, bottom + d, bottom + c, bottom + b);
    }
  // The four rims joining the two layers, wound outwards.
  for (int i = 0; i < nu; ++i) {
    quad(top_at(i, 0), bottom + top_at(i, 0), bottom + top_at(i + 1, 0), top_at(i + 1, 0));
    quad(top_at(i, nv), top_at(i + 1, nv), bottom + top_at(i + 1, nv), bottom + top_at(i, nv));
  }
  for (int j = 0; j < nv; ++j) {
    quad(top_at(0, j), top_at(0, j + 1), bottom + top_at(0, j + 1), bottom + top_at(0, j));
    quad(top_at(nu, j), bottom + top_at(nu, j), bottom + top_at(nu, j + 1), top_at(nu, j + 1));
  }
  append(part);
}

std::vector<Vec2f> smooth_curve(std::span<const Vec2f> control, int samples) {
  const size_t n = control.size();
  std::vector<Vec2f> out;
  for (size_t i = 0; i + 1 < n; ++i) {
    const Vec2f& p0 = control[i == 0 ? 0 : i - 1];
    const Vec2f &p1 = control[i], &p2 = control[i + 1];
    const Vec2f& p3 = control[std::min(i + 2, n - 1)];
    for (int s = 0; s < samples; ++s) {
      const float t = float(s) / float(samples), t2 = t * t, t3 = t2 * t;
      out.push_back(0.5f * (2.0f * p1 + (p2 - p0) * t + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * t2 +
                            (3.0f * p1 - p0 - 3.0f * p2 + p3) * t3));
    }
  }
  out.push_back(control[n - 1]);
  return out;
}

std::vector<Vec2f> closed_profile(std::span<const Vec2f> wall) {
  std::vector<Vec2f> out;
  out.emplace_back(0.0f, wall.front().y());
  out.insert(out.end(), wall.begin(), wall.end());
  out.emplace_back(0.0f, wall.back().y());
  return out;
}

float radius_at(std::span<const Vec2f> wall, float z) {
  for (size_t i = 1; i < wall.size(); ++i)
    if (wall[i].y() >= z && wall[i].y() > wall[i - 1].y()) {
      const float t = std::max(0.0f, (z - wall[i - 1].y()) / (wall[i].y() - wall[i - 1].y()));
      return wall[i - 1].x() + t * (wall[i].x() - wall[i - 1].x());
    }
  return wall.back().x();
}

std::vector<Vec2f> vessel_profile(std::span<const Vec2f> wall, float wall_thickness, float floor) {
  std::vector<Vec2f> out;
  out.emplace_back(0.0f, wall.front().y());
  out.insert(out.end(), wall.begin(), wall.end());
  // The inside follows the outside at every height, so the two walls never cross.
  const auto inner = [&](float r) { return std::max(r - wall_thickness, 0.3f * r); };
  const float floor_z = wall.front().y() + floor;
  for (size_t k = wall.size(); k-- > 0;) {
    if (wall[k].y() <= floor_z) break;
    out.emplace_back(inner(wall[k].x()), wall[k].y());
  }
  out.emplace_back(inner(radius_at(wall, floor_z)), floor_z);
  out.emplace_back(0.0f, floor_z);
  return out;
}

std::vector<Vec2f> rounded_rect(float w, float h, float radius, int per_corner) {
  radius = std::min(radius, 0.499f * std::min(w, h));
  const Vec2f centres[4] = {{0.5f * w - radius, 0.5f * h - radius},
                            {-0.5f * w + radius, 0.5f * h - radius},
                            {-0.5f * w + radius, -0.5f * h + radius},
                            {0.5f * w - radius, -0.5f * h + radius}};
  std::vector<Vec2f> out;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k <= per_corner; ++k) {
      const double a = 0.5 * kPi * (c + double(k) / per_corner);
      out.push_back(centres[c] + radius * Vec2f(float(std::cos(a)), float(std::sin(a))));
    }
  return out;
}

void four_legs(CadBuilder& b, const Vec2f& lo, const Vec2f& hi, float z0, float z1, float thickness,
               LegStyle style, float splay) {
  const Vec2f centre = 0.5f * (lo + hi);
  for (int k = 0; k < 4; ++k) {
    const Vec2f top((k & 1) ? hi.x() - 0.5f * thickness : lo.x() + 0.5f * thickness,
                    (k & 2) ? hi.y() - 0.5f * thickness : lo.y() + 0.5f * thickness);
    const Vec2f foot = top + splay * (top - centre).normalized();
    const Vec3f a(foot.x(), foot.y(), z0), c(top.x(), top.y(), z1);
    switch (style) {
      case LegStyle::kSquare:
        b.beam(a, c, thickness);
        break;
      case LegStyle::kRound:
        b.rod(a, c, 0.5f * thickness);
        break;
      case LegStyle::kTapered:
        b.tapered_rod(a, c, 0.3f * thickness, 0.5f * thickness);
        break;
    }
  }
}

void drawer_fronts(CadBuilder& b, float x0, float x1, float z0, float z1, float y_front, int rows, int cols,
                   bool bar_pulls) {
  const float gap = 0.015f * std::min(x1 - x0, z1 - z0) + 0.004f;
  const float w = (x1 - x0) / float(cols), h = (z1 - z0) / float(rows);
  const float proud = 0.3f * gap + 0.004f;  // how far a front stands out of the carcass
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const float xa = x0 + w * float(c) + 0.5f * gap, za = z0 + h * float(r) + 0.5f * gap;
      b.box(Vec3f(xa, y_front - proud, za), Vec3f(xa + w - gap, y_front, za + h - gap));
      pull(b, Vec3f(xa + 0.5f * (w - gap), y_front - proud, za + 0.5f * (h - gap)),
           0.06f * std::min(w, h) + 0.01f, bar_pulls);
    }
}

void pull(CadBuilder& b, const Vec3f& at, float size, bool bar) {
  if (!bar) {
    b.sphere(at - Vec3f(0, 0.8f * size, 0), size, 5, 8);
    return;
  }
  const Vec3f out(0, -2.0f * size, 0), half(2.5f * size, 0, 0);
  b.rod(at - half + out, at + half + out, 0.5f * size, 6);
  b.rod(at - half, at - half + out, 0.4f * size, 6);
  b.rod(at + half, at + half + out, 0.4f * size, 6);
}

}  // namespace mapsim::cad
