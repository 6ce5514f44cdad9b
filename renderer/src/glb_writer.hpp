#pragma once
// glTF 2.0 binary writer (private to renderer/; the public entry is write_scene_mesh).
#include <filesystem>

#include "mapsim/renderer/scene.hpp"

namespace mapsim {

// Writes the scene as GLB in glTF's own frame (+y up: world (x, y, z) becomes (x, z, -y)), with
// albedo, textures and UVs. Each object is a node named labelled_node_name(instance) whose children
// carry one mesh per part and class, named labelled_mesh_name(instance, class).
void write_glb(const std::filesystem::path& path, const Scene& scene);

}  // namespace mapsim
