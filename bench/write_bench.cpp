// What writing one agent-frame costs against rendering it, at 512 x 512 on the default city (the drone
// camera of render_bench.cpp), on one thread:
//  - Encode/<file>: each file `mapsim generate` writes for an agent, encoded from the same full render
//    (and the noise root's degraded RGB, Gaussian noise at full severity, the one that compresses worst);
//  - WriteOverRender: the full render and the six encodes of a clean agent alternately, each timed on
//    its own, and their ratio (issue 24 asks writing <= 30% over rendering).
// Files are encoded, not written: the disk's share is the kernel's, measured by `generate --stats`.
#include <benchmark/benchmark.h>

#include <functional>

#include "drone_frame.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/generator/airsim_images.hpp"
#include "mapsim/generator/degradation.hpp"

namespace {

using namespace mapsim;
using namespace mapsim::bench;

const RenderOutput& frame() {
  static const RenderOutput output = embree().render(drone_camera(), render_options(true, 1));
  return output;
}

const Image<Rgb8>& noisy_rgb() {
  static const Image<Rgb8> rgb = degrade(frame().rgb, frame().depth_planar, {"gaussian_noise", 1.0}, 1);
  return rgb;
}

using Encoder = std::function<std::vector<uint8_t>()>;

// A clean agent's files, as generate.cpp's add_agent_jobs encodes them.
const std::vector<std::pair<const char*, Encoder>>& agent_files() {
  static const std::vector<std::pair<const char*, Encoder>> files = {
      {"scene.png", [] { return encode_png(frame().rgb); }},
      {"segmentation_decoded.png", [] { return encode_label_rgb_png(frame().labels); }},
      {"depth_encoded.png", [] { return encode_depth_rgba_png(frame().depth_planar); }},
      {"depth.npy", [] { return encode_npy(frame().depth_planar); }},
      {"labels.png", [] { return encode_png(frame().labels); }},
      {"instances.png", [] { return encode_png(frame().instances); }},
  };
  return files;
}

void encode(benchmark::State& state, const Encoder& encoder) {
  size_t bytes = 0;
  for (auto _ : state) bytes = encoder().size();
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["Mpixel/s"] =
      benchmark::Counter(double(kSize) * kSize * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_WriteOverRender(benchmark::State& state) {
  const Camera camera = drone_camera();
  time_alternately(
      state, "render", [&] { benchmark::DoNotOptimize(embree().render(camera, render_options(true, 1))); },
      "encode",
      [] {
        for (const auto& [name, encoder] : agent_files()) benchmark::DoNotOptimize(encoder());
      });
  state.SetLabel("a clean agent's six files / its full render, alternately, 1 thread");
}

}  // namespace

int main(int argc, char** argv) {
  noisy_rgb();  // the render and the degradation, once, before any timing
  for (const auto& [name, encoder] : agent_files())
    benchmark::RegisterBenchmark((std::string("BM_Encode/") + name).c_str(), encode, encoder)
        ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_Encode/scene.png(noisy)", encode,
                               Encoder([] { return encode_png(noisy_rgb()); }))
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_WriteOverRender", BM_WriteOverRender)
      ->Unit(benchmark::kMillisecond)
      ->MinTime(4.0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
