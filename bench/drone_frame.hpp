#pragma once
// The benchmarks' scene and camera: the default city (the reference road graph, ~390,000 triangles)
// seen at 512 x 512 by a drone over the first reference edge, 45 m up, looking down the street
// (skyscraper district); and the timing of two steps alternately.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/city.hpp"

namespace mapsim::bench {

constexpr int kSize = 512;

inline const Scene& city() {
  static const Scene scene = [] {
    Scene s;
    add_city(s, reference_road_graph(), CityOptions{});
    return s;
  }();
  return scene;
}

inline const Renderer& embree() {
  static const auto renderer = make_renderer("embree", city());
  return *renderer;
}

inline Camera drone_camera() {
  Camera camera;
  camera.intrinsics = Intrinsics::from_hfov(kSize, kSize, 90.0);
  camera.world_from_camera = look_at(Vec3d(-20, -90, 45), Vec3d(8, -37, 0));
  return camera;
}

inline RenderOptions render_options(bool shading, int threads) {
  RenderOptions options;
  options.shading = shading;
  options.threads = threads;
  return options;
}

// Runs `first` then `second` each iteration, timing each on its own: the shared machine's drift then
// falls on both alike. Reports <a>_ms, <b>_ms and <b>/<a>.
template <typename First, typename Second>
void time_alternately(benchmark::State& state, const std::string& a, First first, const std::string& b,
                      Second second) {
  double a_s = 0, b_s = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    first();
    const auto t1 = std::chrono::steady_clock::now();
    second();
    const auto t2 = std::chrono::steady_clock::now();
    a_s += std::chrono::duration<double>(t1 - t0).count();
    b_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters[a + "_ms"] = 1e3 * a_s / n;
  state.counters[b + "_ms"] = 1e3 * b_s / n;
  state.counters[b + "/" + a] = b_s / a_s;
}

}  // namespace mapsim::bench
