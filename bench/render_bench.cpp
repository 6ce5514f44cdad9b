// Render throughput on the default city (the reference road graph, ~390,000 triangles) at 512 x 512:
//  - PrimaryCast: the bare coherent primary-ray cast (4 x 4 packets, hit records stored, no shading);
//  - FullRender: RGB with sun shadows and sky light, planar and range depth, class and instance.
// Reports Mrays/s (total and per thread) and frames/s, then the ratio FullRender / PrimaryCast.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>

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

std::map<std::string, double> g_seconds_per_frame;

void run(benchmark::State& state, const char* name, bool shading) {
  RenderOptions options;
  options.shading = shading;
  options.threads = static_cast<int>(state.range(0));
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

BENCHMARK(BM_PrimaryCast)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_FullRender)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// Collects the real time per iteration of each run so the ratio comes from this one process.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs)
      if (run.run_type == Run::RT_Iteration)
        g_seconds_per_frame[run.benchmark_name()] = run.GetAdjustedRealTime() / 1e3;  // ms -> s
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::printf("scene: the default reference city, %zu triangles, %zu objects\n", city().triangle_count(),
              city().meshes.size());
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto seconds = [](const std::string& prefix) {
    for (const auto& [name, s] : g_seconds_per_frame)
      if (name.starts_with(prefix)) return s;
    return 0.0;
  };
  for (const char* threads : {"1", "2"}) {
    const double cast = seconds(std::string("BM_PrimaryCast/") + threads + "/");
    const double full = seconds(std::string("BM_FullRender/") + threads + "/");
    if (cast > 0 && full > 0)
      std::printf("threads %s: full render %.2f ms / primary cast %.2f ms = %.2f x\n", threads, 1e3 * full,
                  1e3 * cast, full / cast);
  }
  benchmark::Shutdown();
}
