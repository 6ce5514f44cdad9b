#include "mapsim/scenes/primitives.hpp"

#include <cmath>

namespace mapsim {

namespace {

uint32_t add_vertex(TriangleMesh& mesh, const Vec3f& p) {
  // A textured mesh keeps one UV per vertex; untextured parts added to it sample its texture's corner.
  if (!mesh.uvs.empty()) mesh.uvs.push_back(Vec2f::Zero());
  mesh.positions.push_back(p);
  return static_cast<uint32_t>(mesh.positions.size() - 1);
}

void add_triangle(TriangleMesh& mesh, uint32_t a, uint32_t b, uint32_t c, uint8_t class_id) {
  mesh.triangles.emplace_back(a, b, c);
  mesh.triangle_classes.push_back(class_id);
}

}  // namespace

void add_quad(TriangleMesh& mesh, const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d,
              uint8_t class_id) {
  const uint32_t ia = add_vertex(mesh, a), ib = add_vertex(mesh, b), ic = add_vertex(mesh, c),
                 id = add_vertex(mesh, d);
  add_triangle(mesh, ia, ib, ic, class_id);
  add_triangle(mesh, ia, ic, id, class_id);
}

void add_box(TriangleMesh& mesh, const Vec3f& lo, const Vec3f& hi, uint8_t class_id, float yaw_rad) {
  const Vec3f centre = 0.5f * (lo + hi);
  const float c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const auto corner = [&](int i) {
    const Vec3f p((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
    const float dx = p.x() - centre.x(), dy = p.y() - centre.y();
    return Vec3f(centre.x() + c * dx - s * dy, centre.y() + s * dx + c * dy, p.z());
  };
  // Faces as corner indices, counter-clockwise seen from outside.
  static constexpr int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : kFaces)
    add_quad(mesh, corner(f[0]), corner(f[1]), corner(f[2]), corner(f[3]), class_id);
}

void add_sphere(TriangleMesh& mesh, const Vec3f& centre, float radius, uint8_t class_id, int rings,
                int segments) {
  const uint32_t first = static_cast<uint32_t>(mesh.positions.size());
  for (int r = 0; r <= rings; ++r) {
    const double theta = kPi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * kPi * s / segments;
      const Vec3f dir(static_cast<float>(std::sin(theta) * std::cos(phi)),
                      static_cast<float>(std::sin(theta) * std::sin(phi)),
                      static_cast<float>(std::cos(theta)));
      add_vertex(mesh, centre + radius * dir);
    }
  }
  const auto at = [&](int r, int s) { return first + static_cast<uint32_t>(r * segments + (s % segments)); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      // Skip the zero-area triangles at the poles.
      if (r > 0) add_triangle(mesh, at(r, s), at(r + 1, s), at(r, s + 1), class_id);
      if (r < rings - 1) add_triangle(mesh, at(r, s + 1), at(r + 1, s), at(r + 1, s + 1), class_id);
    }
}

namespace {

// A closed vertical frustum: radius r0 at the base, r1 (>= 0; 0 makes a cone) at the top.
void add_frustum(TriangleMesh& mesh, const Vec3f& base, float r0, float r1, float height, uint8_t class_id,
                 int segments) {
  const uint32_t first = static_cast<uint32_t>(mesh.positions.size());
  for (int s = 0; s < segments; ++s) {
    const double phi = 2.0 * kPi * s / segments;
    const Vec3f dir(static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)), 0.0f);
    add_vertex(mesh, base + r0 * dir);
    add_vertex(mesh, base + r1 * dir + Vec3f(0, 0, height));
  }
  const uint32_t bottom_centre = add_vertex(mesh, base);
  const uint32_t top_centre = add_vertex(mesh, base + Vec3f(0, 0, height));
  for (int s = 0; s < segments; ++s) {
    const uint32_t b0 = first + 2 * s, t0 = b0 + 1;
    const uint32_t b1 = first + 2 * ((s + 1) % segments), t1 = b1 + 1;
    add_triangle(mesh, b0, b1, t1, class_id);
    if (r1 > 0) add_triangle(mesh, b0, t1, t0, class_id);
    add_triangle(mesh, bottom_centre, b1, b0, class_id);
    if (r1 > 0) add_triangle(mesh, top_centre, t0, t1, class_id);
  }
}

}  // namespace

void add_cylinder(TriangleMesh& mesh, const Vec3f& base, float radius, float height, uint8_t class_id,
                  int segments) {
  add_frustum(mesh, base, radius, radius, height, class_id, segments);
}

void add_cone(TriangleMesh& mesh, const Vec3f& base, float radius, float height, uint8_t class_id,
              int segments) {
  add_frustum(mesh, base, radius, 0.0f, height, class_id, segments);
}

}  // namespace mapsim
