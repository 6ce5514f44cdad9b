#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>

#include "mapsim/common/error.hpp"
#include "mapsim/common/labels.hpp"
#include "mapsim/renderer/render.hpp"
#include "registry.hpp"

namespace mapsim {

namespace {

struct Backend {
  const char* name;
  std::unique_ptr<Renderer> (*make)(const Scene&);
};

// One line per backend; each lives in its own file.
constexpr Backend kBackends[] = {
    {"embree", make_embree_renderer},
    {"osmesa", make_osmesa_renderer},
};

}  // namespace

RenderOutput RenderOutput::blank(const Intrinsics& intrinsics, const RenderOptions& options) {
  const int width = intrinsics.width, height = intrinsics.height;
  const float inf = std::numeric_limits<float>::infinity();
  RenderOutput out;
  out.depth_planar = Image<float>(width, height, inf);
  out.depth_range = Image<float>(width, height, inf);
  out.labels = Image<uint8_t>(width, height, class_id(SemanticClass::kSky));
  out.instances = Image<uint16_t>(width, height, 0);
  if (options.shading) out.rgb = Image<Rgb8>(width, height);
  if (options.normals) out.normals = Image<Vec3f>(width, height, Vec3f::Zero());
  return out;
}

RenderOutput Renderer::render(const Camera& camera, const RenderOptions& options) const {
  camera.intrinsics.validate();
  if (options.supersampling < 1 || options.supersampling > 8)
    throw_error("supersampling: {} is outside 1..8", options.supersampling);
  if (options.threads < 0) throw_error("threads: {} is negative", options.threads);
  return render_checked(camera, options);
}

bool camera_inside_object(const Scene& scene, const Camera& camera, const RenderOutput& output) {
  const Image<uint16_t>& instances = output.instances;
  if (instances.size() == 0 || instances.data()[0] == 0) return false;  // 0: nothing hit
  const uint16_t seen = instances.data()[0];
  if (!std::all_of(instances.data(), instances.data() + instances.size(),
                   [&](uint16_t id) { return id == seen; }))
    return false;
  AlignedBox3d object;
  for (const TriangleMesh& mesh : scene.meshes)
    if (mesh.instance_id == seen)
      for (const Vec3f& p : mesh.positions) object.extend(p.cast<double>());
  return object.contains(camera.world_from_camera.translation());
}

std::vector<std::string> renderer_names() {
  std::vector<std::string> names;
  for (const auto& backend : kBackends) names.emplace_back(backend.name);
  return names;
}

std::unique_ptr<Renderer> make_renderer(const std::string& backend, const Scene& scene) {
  for (const auto& entry : kBackends)
    if (backend == entry.name) {
      scene.validate();
      return entry.make(scene);
    }
  throw_error("backend: unknown renderer '{}' (known: {})", backend, fmt::join(renderer_names(), ", "));
}

}  // namespace mapsim
