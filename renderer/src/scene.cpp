#include "mapsim/renderer/scene.hpp"

#include <algorithm>

#include "mapsim/common/error.hpp"

namespace mapsim {

size_t Scene::triangle_count() const {
  size_t count = 0;
  for (const auto& mesh : meshes) count += mesh.triangles.size();
  return count;
}

AlignedBox3d Scene::bounds() const {
  AlignedBox3d box;
  for (const auto& mesh : meshes)
    for (const Vec3f& p : mesh.positions) box.extend(p.cast<double>());
  return box;
}

uint16_t Scene::next_instance_id() const {
  uint16_t largest = 0;
  for (const auto& mesh : meshes) largest = std::max(largest, mesh.instance_id);
  if (largest == UINT16_MAX) throw_error("scene: more than {} objects (instance ids are 16-bit)", UINT16_MAX);
  return static_cast<uint16_t>(largest + 1);
}

void Scene::validate() const {
  for (const auto& mesh : meshes) {
    const std::string& name = mesh.name;
    if (mesh.instance_id == 0) throw_error("mesh '{}': instance id 0 is reserved for no hit", name);
    if (mesh.material >= materials.size())
      throw_error("mesh '{}': material {} does not exist ({} materials)", name, mesh.material,
                  materials.size());
    if (mesh.triangle_classes.size() != mesh.triangles.size())
      throw_error("mesh '{}': {} class ids for {} triangles", name, mesh.triangle_classes.size(),
                  mesh.triangles.size());
    if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
      throw_error("mesh '{}': {} UVs for {} vertices", name, mesh.uvs.size(), mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i)
      if (!mesh.positions[i].allFinite())
        throw_error("mesh '{}': vertex {} is not finite ({}, {}, {})", name, i, mesh.positions[i].x(),
                    mesh.positions[i].y(), mesh.positions[i].z());
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        if (mesh.triangles[t][k] >= mesh.positions.size())
          throw_error("mesh '{}': triangle {} uses vertex {} of {}", name, t, mesh.triangles[t][k],
                      mesh.positions.size());
  }
}

}  // namespace mapsim
