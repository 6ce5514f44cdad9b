#pragma once
// What the renderer draws: triangle meshes in the world frame (metres, z up), each one object with an
// instance id and a material, a semantic class per triangle, under one sun and a sky.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mapsim/common/image.hpp"
#include "mapsim/common/math.hpp"

namespace mapsim {

struct Material {
  std::string name;
  Vec3f albedo{0.6f, 0.6f, 0.6f};              // linear RGB reflectance in [0, 1]
  std::shared_ptr<const Image<Rgb8>> texture;  // sRGB-encoded; multiplies albedo; needs mesh UVs
};

// One object. Instance id 0 is reserved for "nothing hit".
struct TriangleMesh {
  std::string name;
  std::vector<Vec3f> positions;           // world frame, metres
  std::vector<Vec3u> triangles;           // indices into positions, counter-clockwise seen from outside
  std::vector<uint8_t> triangle_classes;  // semantic class id per triangle (mapsim/common/labels.hpp)
  std::vector<Vec2f> uvs;                 // empty, or one texture coordinate per vertex
  uint16_t instance_id = 0;
  uint32_t material = 0;  // index into Scene::materials
};

struct Sun {
  Vec3f direction_to_sun = Vec3f(0.35f, -0.45f, 0.82f).normalized();  // world frame, unit
  Vec3f color{1.0f, 0.96f, 0.9f};
  float intensity = 1.0f;  // irradiance on a surface facing the sun (1 = an albedo-1 surface is white)
};

// Sky seen where no geometry is hit (a gradient over elevation) and its light as an ambient term.
struct Sky {
  Vec3f zenith_color{0.32f, 0.52f, 0.85f};
  Vec3f horizon_color{0.75f, 0.84f, 0.95f};
  Vec3f ground_color{0.30f, 0.28f, 0.26f};  // light bounced up from the ground, for downward normals
  float intensity = 0.4f;                   // ambient irradiance scale
};

struct Scene {
  std::vector<TriangleMesh> meshes;
  std::vector<Material> materials{Material{}};
  Sun sun;
  Sky sky;

  size_t triangle_count() const;
  // The world-frame box around every vertex; empty (isEmpty()) for a scene without geometry.
  AlignedBox3d bounds() const;
  uint16_t next_instance_id() const;  // one past the largest instance id in use
  // Throws mapsim::Error naming the mesh for NaN or infinite vertices, bad indices, a class or UV
  // count that does not match, a missing material, or instance id 0.
  void validate() const;
};

}  // namespace mapsim
