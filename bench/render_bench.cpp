// Render throughput on the default city (the reference road graph, ~390,000 triangles) at 512 x 512:
//  - PrimaryCast: the bare coherent primary-ray cast (4 x 4 packets, hit records stored, no shading);
//  - FullRender: RGB with sun shadows and sky light, planar and range depth, class and instance.
// Reports Mrays/s (total and per thread) and frames/s of each; FullOverCast renders the two alternately,
// each timed on its own, and reports full / cast: the shared machine's drift then falls on both alike
// (run one after the other, their ratio moved from 2.4x to 3.6x between runs of one binary).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>

#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/city.hpp"

namespace {

using namespace mapsim;

constexpr int kSize = 512;

const Scene& city() {
  static const Scene scene = [] {
    Scene s;
    add_city(s, reference_road_graph(), CityOptions{});
    return s;
  }();
  return scene;
}

const Renderer& embree() {
  static const auto renderer = make_renderer("embree", city());
  return *renderer;
}

Camera drone_camera() {
  Camera camera;
  camera.intrinsics = Intrinsics::from_hfov(kSize, kSize, 90.0);
  // A drone over the first reference edge, 45 m up, looking down the street (skyscraper district).
  camera.world_from_camera = look_at(Vec3d(-20, -90, 45), Vec3d(8, -37, 0));
  return camera;
}

RenderOptions render_options(bool shading, int threads) {
  RenderOptions options;
  options.shading = shading;
  options.threads = threads;
  return options;
}

void run(benchmark::State& state, const char* name, bool shading) {
  const RenderOptions options = render_options(shading, static_cast<int>(state.range(0)));
  const Camera camera = drone_camera();
  for (auto _ : state) benchmark::DoNotOptimize(embree().render(camera, options));
  const double rays = double(kSize) * kSize;
  state.counters["Mrays/s"] = benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["Mrays/s/thread"] = benchmark::Counter(rays * 1e-6 / double(options.threads),
                                                        benchmark::Counter::kIsIterationInvariantRate);
  state.counters["frames/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles"] = double(city().triangle_count());
  state.SetLabel(name);
}

void BM_PrimaryCast(benchmark::State& state) { run(state, "primary cast", false); }
void BM_FullRender(benchmark::State& state) { run(state, "full render", true); }

void BM_FullOverCast(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const RenderOptions cast = render_options(false, threads), full = render_options(true, threads);
  const Camera camera = drone_camera();
  double cast_s = 0, full_s = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(embree().render(camera, cast));
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(embree().render(camera, full));
    const auto t2 = std::chrono::steady_clock::now();
    cast_s += std::chrono::duration<double>(t1 - t0).count();
    full_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["cast_ms"] = 1e3 * cast_s / n;
  state.counters["full_ms"] = 1e3 * full_s / n;
  state.counters["full/cast"] = full_s / cast_s;
  state.SetLabel("full render / primary cast, alternately");
}

BENCHMARK(BM_PrimaryCast)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_FullRender)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_FullOverCast)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(4.0);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::printf("scene: the default reference city, %zu triangles, %zu objects\n", city().triangle_count(),
              city().meshes.size());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
