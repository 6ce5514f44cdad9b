#pragma once
// The toolkit the CAD class generators share (private to scenes/src/cad/): a deterministic random
// source and a mesh builder with parametric parts. Model frame: z up, x across, front towards -y.
#include <functional>
#include <span>
#include <vector>

#include "mapsim/common/math.hpp"
#include "mapsim/renderer/scene.hpp"

namespace mapsim::cad {

using Mat3f = Eigen::Matrix3f;
using Affine3f = Eigen::Affine3f;

Mat3f rot_x(float angle_rad);
Mat3f rot_y(float angle_rad);
Mat3f rot_z(float angle_rad);
// The local frame whose x, y, z axes are the given world directions, placed at `origin`.
Affine3f frame(const Vec3f& origin, const Vec3f& x_axis, const Vec3f& y_axis, const Vec3f& z_axis);
// Scales by `scale` about the local origin, then moves to `origin` (an oval basin from a round one).
Affine3f scaled(const Vec3f& origin, const Vec3f& scale);

// splitmix64: the same numbers on every platform and standard library (std:: distributions are not).
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next();
  float uniform(float lo, float hi);  // [lo, hi)
  int integer(int lo, int hi);        // [lo, hi], both included
  bool chance(float p);

 private:
  uint64_t state_;
};

// Collects the parts of one model. Every part is a closed surface (or a thickened sheet) built from
// scenes/primitives.hpp or the helpers below; lathe profiles are (radius, height) pairs.
// Generators draw each random number into a named variable (or a ternary branch): C++ leaves the
// evaluation order of function arguments unspecified, so two draws in one call could swap.
class CadBuilder {
 public:
  // A builder for a sub-assembly (moved into place with append) needs no seed.
  explicit CadBuilder(uint64_t seed = 0) : rng_(seed) {}

  float uniform(float lo, float hi) { return rng_.uniform(lo, hi); }
  int integer(int lo, int hi) { return rng_.integer(lo, hi); }
  bool chance(float p) { return rng_.chance(p); }

  void box(const Vec3f& lo, const Vec3f& hi);
  void box(const Vec3f& centre, const Vec3f& size, const Mat3f& rotation);
  // A rectangular frustum: `base` and `top` are full sizes (x, y), the top shifted by `top_offset`.
  void tapered_box(const Vec3f& base_centre, const Vec2f& base, const Vec2f& top, float height,
                   const Vec2f& top_offset = Vec2f::Zero());
  // A square-section bar from a to b (a chair leg, a rail).
  void beam(const Vec3f& a, const Vec3f& b, float thickness);
  void rod(const Vec3f& a, const Vec3f& b, float radius, int segments = 10);
  void tapered_rod(const Vec3f& a, const Vec3f& b, float radius_a, float radius_b, int segments = 10);
  void sphere(const Vec3f& centre, float radius, int rings = 8, int segments = 14);
  void ellipsoid(const Vec3f& centre, const Vec3f& radii, const Mat3f& rotation = Mat3f::Identity(),
                 int rings = 10, int segments = 16);
  // Revolves a (radius, height) profile about the local z axis; points with radius 0 close the poles.
  void lathe(std::span<const Vec2f> profile, int segments, const Affine3f& xf = Affine3f::Identity());
  // Extrudes a simple polygon (either winding, concave allowed) in local xy from z = 0 to z = depth.
  void extrude(std::span<const Vec2f> outline, float depth, const Affine3f& xf = Affine3f::Identity());
  // A round tube along a polyline, capped at both ends.
  void tube(std::span<const Vec3f> path, float radius, int segments = 8);
  // A sheet surface(u, v), u and v in [0, 1], made solid by offsetting it +-thickness/2 along its normal.
  void sheet(const std::function<Vec3f(float u, float v)>& surface, int nu, int nv, float thickness);

  // Appends another builder's parts moved by `xf` (to repeat or mirror an assembled group).
  void append(const TriangleMesh& part, const Affine3f& xf = Affine3f::Identity());
  const TriangleMesh& mesh() const { return mesh_; }
  TriangleMesh take() { return std::move(mesh_); }

 private:
  Rng rng_;
  TriangleMesh mesh_;
};

// Catmull-Rom curve through the control points, `samples` points per span.
std::vector<Vec2f> smooth_curve(std::span<const Vec2f> control, int samples);
// A solid of revolution's profile: the outer wall (radius > 0, bottom to top) closed at both poles.
std::vector<Vec2f> closed_profile(std::span<const Vec2f> wall);
// Radius of a wall profile (rising in height) at height z, interpolated; the top radius above it.
float radius_at(std::span<const Vec2f> wall, float z);
// An open vessel's profile: up the outer wall, over the rim, down the inside to a floor of thickness
// `floor`; the wall is `wall` thick (measured across).
std::vector<Vec2f> vessel_profile(std::span<const Vec2f> wall, float wall_thickness, float floor);
// A rounded rectangle's outline (full size w x h), `per_corner` points per corner.
std::vector<Vec2f> rounded_rect(float w, float h, float radius, int per_corner = 4);

// Shared furniture parts.
enum class LegStyle { kSquare, kRound, kTapered };
// Four legs under the rectangle [lo, hi] (xy) from z0 up to z1, inset by their own thickness, their
// feet pushed outwards by `splay`.
void four_legs(CadBuilder& b, const Vec2f& lo, const Vec2f& hi, float z0, float z1, float thickness,
               LegStyle style, float splay = 0.0f);
// A grid of drawer fronts on the plane y = y_front (facing -y) over [x0, x1] x [z0, z1], with pulls.
void drawer_fronts(CadBuilder& b, float x0, float x1, float z0, float z1, float y_front, int rows, int cols,
                   bool bar_pulls);
// A knob or bar pull on a front facing -y at `at`, sized by `size`.
void pull(CadBuilder& b, const Vec3f& at, float size, bool bar);

}  // namespace mapsim::cad
