#pragma once
// Loads mesh files through assimp (OBJ, PLY, STL, OFF, glTF/GLB, FBX, 3DS, AC3D and the rest assimp
// reads) into a Scene: one object (instance) per mesh of every node, in the world frame.
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "mapsim/common/math.hpp"
#include "mapsim/renderer/scene.hpp"

namespace mapsim {

// A regular expression searched in an object's node, mesh and material names; the first rule that
// matches any of them gives the class of all the object's triangles.
struct LabelRule {
  std::string pattern;
  std::regex regex;
  uint8_t class_id = 0;

  // Throws mapsim::Error naming the pattern when it does not compile.
  static LabelRule make(const std::string& pattern, uint8_t class_id);
};

enum class UpAxis { kZ, kY };

struct MeshLoadOptions {
  double unit_scale = 1.0;  // metres per file unit
  // The file's up axis as assimp presents it; y-up files are turned so that their +y becomes +z. glTF and
  // AC3D are y-up; so is 3DS, as assimp's importer turns its z-up into y-up itself.
  UpAxis up = UpAxis::kZ;
  std::vector<LabelRule> label_rules;
  uint8_t default_class = 0;                // class where no rule matches (0 = unlabeled)
  Pose world_from_file = Pose::Identity();  // applied after unit scale and up axis
};

// Appends the file's objects to `scene` (instance ids continue from scene.next_instance_id()), with one
// Material per file material used: albedo from the glTF base colour (linear) or else the diffuse colour
// (sRGB, made linear), and the base-colour or diffuse texture (beside the file or embedded).
// UVs (only where the material has a texture) are as assimp gives them, glTF's already flipped: u to the
// right, v up from the texture's bottom row, i.e. (u, v) lies at Image pixel (u * width, (1 - v) * height).
// Throws mapsim::Error naming the file for a missing, empty, unreadable or mesh-less file, and for
// NaN or infinite vertices.
void load_mesh_file(const std::filesystem::path& path, const MeshLoadOptions& options, Scene& scene);

}  // namespace mapsim
