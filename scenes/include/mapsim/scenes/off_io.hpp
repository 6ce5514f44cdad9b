#pragma once
// Object File Format (OFF) meshes, as ModelNet ships them, and ModelNet's folder layout.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mapsim/common/math.hpp"

namespace mapsim {

struct OffMesh {
  std::vector<Vec3f> positions;
  std::vector<Vec3u> triangles;  // polygons fan-triangulated
};

// Text OFF: "OFF\n<nv> <nf> 0\n", one "x y z" line per vertex, one "3 a b c" line per triangle;
// coordinates written so that they read back bit-exact.
std::string format_off(std::span<const Vec3f> positions, std::span<const Vec3u> triangles);
// format_off written atomically (path.tmp, then renamed). Throws mapsim::Error naming the path.
void write_off(const std::filesystem::path& path, std::span<const Vec3f> positions,
               std::span<const Vec3u> triangles);

// Reads text OFF: the standard header, or ModelNet's malformed one with the counts on the "OFF" line
// ("OFF490 518 0"); '#' comments and blank lines anywhere; faces of any size >= 3 (fan-triangulated);
// trailing per-face colours are ignored. Throws mapsim::Error naming the file (and the line where
// there is one) for a missing or empty file, bad counts, truncated data, out-of-range indices, or
// non-finite coordinates.
OffMesh read_off(const std::filesystem::path& path);
// read_off on text already in memory; `source` names it in errors.
OffMesh parse_off(std::string_view text, const std::string& source);

struct ModelNetEntry {
  std::string class_name;
  std::string split;  // "train" or "test"
  std::filesystem::path path;
};

// Lists root/<class>/<train|test>/<name>.off, sorted by class, split and file name. Other files at
// the root or in class folders are skipped (ModelNet ships a README); hidden entries are skipped.
// Throws mapsim::Error naming the folder when root is missing, holds no class folder, or a class
// folder has neither train/ nor test/, or when no .off file is found at all.
std::vector<ModelNetEntry> scan_modelnet_folder(const std::filesystem::path& root);

}  // namespace mapsim
