#pragma once
// A procedural CAD library: parametric models of the 40 ModelNet40 classes, the stand-in for
// ModelNet40 in the 3D-shape case (SPEC section 6), and the writer of `mapsim shapes`.
// Models are unitless, upright along +z, normalised to the unit sphere; furniture faces -y, vehicles
// point their nose along +x.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mapsim/common/math.hpp"

namespace mapsim {

inline constexpr int kNumCadClasses = 40;

struct CadModel {
  std::string class_name;
  int class_id = 0;  // index into modelnet40_classes()
  std::vector<Vec3f> positions;
  std::vector<Vec3u> triangles;  // counter-clockwise seen from outside where a part is closed
};

// ModelNet40's class names in its own (alphabetical) order; the index is the class id.
const std::array<std::string_view, kNumCadClasses>& modelnet40_classes();
// Throws mapsim::Error listing the known names when `name` is not one of them.
int modelnet40_class_id(std::string_view name);

// Deterministic in (class_id, instance, seed): bounding-box centre at the origin, largest vertex
// distance 1, no triangle of area <= 1e-9, no NaN. Different instances give different shapes.
CadModel make_cad_model(int class_id, int instance, uint64_t seed);

// Moves the bounding-box centre to the origin and scales the largest vertex distance to 1 (what the
// MVCNN rig expects, also for real ModelNet meshes). Leaves an empty or single-point set as it is.
void normalize_to_unit_sphere(std::vector<Vec3f>& positions);

// What `mapsim shapes` writes: OUT/<class>/<train|test>/<class>_<nnnn>.off, nnnn 1-based; the
// first per_class - round(test_fraction * per_class) models of a class are train, the rest test.
struct CadDatasetOptions {
  int per_class = 100;
  uint64_t seed = 0;
  std::vector<std::string> classes;  // empty: all 40
  double test_fraction = 0.2;
  int threads = 0;  // 0: all cores; the files never depend on it
};

struct CadDatasetSummary {
  int models = 0;
  size_t triangles = 0;
  double seconds = 0;
};

// Writes every model file atomically, then OUT/meta.json last, so a folder with meta.json is complete.
// Throws mapsim::Error naming the option or path at fault.
CadDatasetSummary write_cad_dataset(const std::filesystem::path& out, const CadDatasetOptions& options);

}  // namespace mapsim
