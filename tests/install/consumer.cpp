// Renders the built-in default city with both backends through the installed libraries and prints
// what each sees at the image centre (scripts/check_install.sh checks they agree).
#include <cstdio>

#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/scene_file.hpp"
#include "mapsim/version.hpp"

int main() {
  const mapsim::Scene scene = mapsim::default_scene();
  mapsim::Camera camera;
  camera.intrinsics = mapsim::Intrinsics::from_hfov(64, 48, 90.0);
  camera.world_from_camera = mapsim::look_at({-150, -170, 90}, {0, 0, 0});
  for (const char* backend : {"embree", "osmesa"}) {
    const mapsim::RenderOutput out = mapsim::make_renderer(backend, scene)->render(camera, {});
    std::printf("MAPSim %s %s: class %d, depth %.1f m\n", MAPSIM_VERSION, backend, out.labels(32, 24),
                out.depth_planar(32, 24));
  }
  return 0;
}
