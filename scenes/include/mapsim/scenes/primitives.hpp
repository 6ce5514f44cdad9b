#pragma once
// Builders of simple closed shapes, appended to a TriangleMesh in the world frame (metres).
// Triangles wind counter-clockwise seen from outside; every triangle gets `class_id`.
#include "mapsim/common/math.hpp"
#include "mapsim/renderer/scene.hpp"

namespace mapsim {

// An axis-aligned box from `lo` to `hi`, optionally turned by `yaw_rad` about its vertical centre axis.
void add_box(TriangleMesh& mesh, const Vec3f& lo, const Vec3f& hi, uint8_t class_id, float yaw_rad = 0.0f);
// A UV sphere with `rings` x `segments` quads.
void add_sphere(TriangleMesh& mesh, const Vec3f& centre, float radius, uint8_t class_id, int rings = 16,
                int segments = 32);
// A vertical closed cylinder from z = base.z() to base.z() + height.
void add_cylinder(TriangleMesh& mesh, const Vec3f& base, float radius, float height, uint8_t class_id,
                  int segments = 16);
// A closed cone (apex up) from z = base.z() to base.z() + height.
void add_cone(TriangleMesh& mesh, const Vec3f& base, float radius, float height, uint8_t class_id,
              int segments = 16);
// A flat quad with corners a, b, c, d, counter-clockwise seen from the side it faces.
void add_quad(TriangleMesh& mesh, const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d,
              uint8_t class_id);

}  // namespace mapsim
