#pragma once
// Writes a scene as a mesh file (GLB or OBJ), labelled so that it comes back labelled: each object
// is a node "mapsim_i<instance>" holding one mesh per part and class, "mapsim_i<instance>_c<class>".
// load_mesh_file reads those names back (docs/scene-format.md), and Blender keeps them on import and
// export. GLB (our own writer) is in glTF's +y-up frame with albedo, textures and UVs; OBJ (through
// assimp) keeps MAPSim's z-up coordinates and albedo only.
#include <filesystem>
#include <string>

#include "mapsim/renderer/scene.hpp"

namespace mapsim {

// The format follows the extension (.glb, .obj). Written atomically; throws mapsim::Error
// naming the path for an unknown extension or a failed write.
void write_scene_mesh(const std::filesystem::path& path, const Scene& scene);

// The names that carry an object's instance and class through a mesh file.
std::string labelled_node_name(uint16_t instance);
std::string labelled_mesh_name(uint16_t instance, uint8_t class_id);

}  // namespace mapsim
