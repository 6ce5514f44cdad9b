#include <fmt/format.h>
#include <fmt/ranges.h>

#include "mapsim/common/error.hpp"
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

RenderOutput Renderer::render(const Camera& camera, const RenderOptions& options) const {
  camera.intrinsics.validate();
  if (options.supersampling < 1 || options.supersampling > 8)
    throw_error("supersampling: {} is outside 1..8", options.supersampling);
  if (options.threads < 0) throw_error("threads: {} is negative", options.threads);
  return render_checked(camera, options);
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
