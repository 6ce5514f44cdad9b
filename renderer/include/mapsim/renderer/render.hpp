#pragma once
// The renderer interface: a backend is built once per scene and renders any number of cameras.
// Backends are chosen by name ("embree", "osmesa") through make_renderer().
#include <memory>
#include <string>
#include <vector>

#include "mapsim/common/image.hpp"
#include "mapsim/renderer/camera.hpp"
#include "mapsim/renderer/scene.hpp"

namespace mapsim {

struct RenderOptions {
  bool shading = true;    // false: geometry only (depth, labels, instances); rgb stays empty
  bool shadows = true;    // hard sun shadows (Embree); the OSMesa reference never shades
  int supersampling = 1;  // N: N x N samples per pixel for RGB; depth and labels use the pixel centre
  bool normals = false;   // also fill RenderOutput::normals
  int threads = 0;        // worker threads; 0 = all cores. The image never depends on it.
};

// Every image is width x height of the camera. Where nothing is hit: depth +inf, class sky (4),
// instance 0, normal (0, 0, 0).
struct RenderOutput {
  Image<Rgb8> rgb;            // sRGB
  Image<float> depth_planar;  // z in the camera frame, metres
  Image<float> depth_range;   // distance from the camera centre along the ray, metres
  Image<uint8_t> labels;      // semantic class id
  Image<uint16_t> instances;  // instance id
  Image<Vec3f> normals;       // world frame, unit, facing the camera; empty unless requested

  // The images `options` asks for at the camera's size, every pixel as if nothing were hit (rgb black):
  // where each backend starts.
  static RenderOutput blank(const Intrinsics& intrinsics, const RenderOptions& options);
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Throws mapsim::Error for an invalid camera or options (a zero-sized image, supersampling outside
  // 1..8) before any backend work.
  RenderOutput render(const Camera& camera, const RenderOptions& options) const;

 private:
  virtual RenderOutput render_checked(const Camera& camera, const RenderOptions& options) const = 0;
};

// True when every pixel sees one object and the camera centre lies inside that object's bounds: a camera
// inside a closed model, which sees only its inside.
bool camera_inside_object(const Scene& scene, const Camera& camera, const RenderOutput& output);

// The scene must outlive the renderer. Throws mapsim::Error for an unknown backend name (listing the
// known ones) or an invalid scene.
std::unique_ptr<Renderer> make_renderer(const std::string& backend, const Scene& scene);
std::vector<std::string> renderer_names();

}  // namespace mapsim
