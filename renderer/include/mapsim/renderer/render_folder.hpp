#pragma once
// The folder that `mapsim render` writes (SPEC section 12) and `mapsim compare` reads:
// rgb.png, depth.npy, labels.png, instances.png, labels_color.png, camera.json (+ normals.npy).
#include <filesystem>
#include <string>

#include "mapsim/renderer/render.hpp"

namespace mapsim {

// Throws mapsim::Error unless `dir` is new or empty, or with `force` holds none of the files that a render
// folder can: one rule with generate and bench (a folder of other files only when told, never over one).
void check_render_folder(const std::filesystem::path& dir, bool force);

// Writes every file atomically, encoding them on `threads` threads (0 = all cores); on failure removes what
// it wrote and throws mapsim::Error. camera.json names the backend that rendered it.
void write_render_folder(const std::filesystem::path& dir, const Camera& camera, const RenderOutput& output,
                         const std::string& backend, int threads = 0);

struct RenderFolder {
  Camera camera;
  std::string backend;  // "" for a folder whose camera.json names none
  Image<Rgb8> rgb;
  Image<float> depth_planar;
  Image<uint8_t> labels;
  Image<uint16_t> instances;
};
RenderFolder read_render_folder(const std::filesystem::path& dir);

struct CompareTolerances {
  double min_psnr_db = 30.0;  // RGB PSNR
  // OSMesa renders flat, unlit albedo, so its RGB is not held against another backend's unless asked.
  bool hold_unlit_rgb = false;
  double min_label_agreement = 0.99;  // fraction of pixels with the same class
  double max_depth_error_m = 0.01;    // 99th percentile of |depth difference| where both hit
};

struct CompareResult {
  double psnr_db = 0;     // +inf for identical RGB
  bool rgb_held = false;  // whether psnr_db was held to its minimum
  double label_agreement = 0;
  double instance_agreement = 0;
  double hit_agreement = 0;         // fraction of pixels where both hit or both miss
  double depth_error_median_m = 0;  // over pixels where both hit
  double depth_error_p99_m = 0;
  bool passed = false;
  std::string summary;  // one line per figure, with its tolerance
};

// Throws mapsim::Error when a folder is unreadable or the two differ in size.
CompareResult compare_render_folders(const std::filesystem::path& a, const std::filesystem::path& b,
                                     const CompareTolerances& tolerances);

}  // namespace mapsim
