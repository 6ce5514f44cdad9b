// Render throughput on the default city (the reference road graph, ~390,000 triangles) at 512 x 512:
//  - PrimaryCast: the bare coherent primary-ray cast (4 x 4 packets, hit records stored, no shading);
//  - FullRender: RGB with sun shadows and sky light, planar and range depth, class and instance.
// Reports Mrays/s (total and per thread) and frames/s of each; FullOverCast renders the two alternately,
// each timed on its own, and reports full / cast: the shared machine's drift then falls on both alike
// (run one after the other, their ratio moved from 2.4x to 3.6x between runs of one binary).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "drone_frame.hpp"

namespace {

using namespace mapsim;
using namespace mapsim::bench;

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
  time_alternately(
      state, "cast", [&] { benchmark::DoNotOptimize(embree().render(camera, cast)); }, "full",
      [&] { benchmark::DoNotOptimize(embree().render(camera, full)); });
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
