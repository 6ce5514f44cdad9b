#pragma once
// Scene files (YAML, documented in docs/scene-format.md): generated content chosen by name, user meshes
// with transforms and label rules, the sun and the sky. Any mesh file assimp reads is a scene too.
#include <filesystem>
#include <optional>

#include "mapsim/renderer/mesh_loader.hpp"
#include "mapsim/renderer/scene.hpp"

namespace mapsim {

// Reads a .yaml/.yml scene file, or loads any other file as a mesh (class 0 unless a rule matches) whose
// up axis is `mesh_up`, or else its format's (y for glTF, z for the rest). Throws mapsim::Error naming
// the file and key for unknown keys, wrong types and values out of range, and for `mesh_up` given with
// a scene file (whose meshes say `up:` each).
Scene load_scene(const std::filesystem::path& path, std::optional<UpAxis> mesh_up = std::nullopt);

// The built-in default scene: a 3 x 3 block grid city under the default sun.
Scene default_scene();

}  // namespace mapsim
