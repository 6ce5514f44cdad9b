#include "report_fixtures.hpp"

#include <fmt/format.h>

#include "mapsim/common/io.hpp"

namespace mapsim::report::fixtures {

json segmentation_method(json noisy, json normal, json avg, json links, json mbpf, json when2com,
                         json grouping) {
  return {
      {"miou_noisy", noisy}, {"miou_normal", normal},       {"miou_avg", avg},          {"links", links},
      {"mbpf", mbpf},        {"when2com_acc", when2com},    {"grouping_acc", grouping}, {"first_loss", 2.4},
      {"last_loss", 1.1},    {"train_images_per_s", 100.0}, {"train_seconds", 1.5},     {"best_step", 4}};
}

json mrms_results() {
  json methods = {{"when2com", segmentation_method(0.5652, 0.5804, 0.5728, 0.77, 0.385, 0.9, 0.8)},
                  {"catall", segmentation_method(0.2907, 0.5183, 0.4045, 5, 2.5)},
                  {"nocom", segmentation_method(0.3006, 0.5631, 0.4319, 0, 0)},
                  {"allnorm", segmentation_method(0.5785, 0.5774, 0.578, 0, 0)}};
  return {{"case", "mrms"},         {"dataset", "/nonexistent/dataset"},
          {"input_size", {32, 32}}, {"iterations", 4},
          {"width", 0.125},         {"output_stride", 32},
          {"query_size", 8},        {"key_size", 32},
          {"methods", methods}};
}

void write_run(const fs::path& dir, const json& results, const std::string& config) {
  fs::create_directories(dir);
  write_text_atomic(dir / "results.json", results.dump(2) + "\n");
  if (!config.empty()) write_text_atomic(dir / "config.yaml", config);
  write_text_atomic(dir / "log.txt", "fixture\n");
}

std::string config_yaml(int query_size, int key_size, int iterations, int seed) {
  return fmt::format(
      "# mapsim bench --preset smoke (fixture)\ninput_width: 32\ninput_height: 32\nwidth: "
      "0.125\noutput_stride: 32\n"
      "batch: 2\niterations: {}\nlearning_rate: 0.001\nseed: {}\neval_every: 2\ncheckpoint_every: "
      "2\nval_frames: 4\n"
      "test_frames: 8\neval_batch: 4\nquery_size: {}\nkey_size: {}\nsrms_query_size: 8\ndelta: "
      "0\nscale_by_sqrt_k: false\n",
      iterations, seed, query_size, key_size);
}

void write_selections(const fs::path& dir, const std::string& method, bool with_attention) {
  const json attention = {{0.8, 0.1, 0.1}, {0.05, 0.15, 0.8}, {0.2, 0.2, 0.6}};
  const json kept = {{0.8, 0, 0}, {0, 0.15, 0.8}, {0, 0, 0.6}};
  const json frame = {{"frame", 17},
                      {"images", {"rgb/a0.png", "rgb/a1.png", "rgb/a2.png"}},
                      {"clean_images", {"rgb/a0.png", "rgb/a1.png", "rgb/a2.png"}},
                      {"degraded", {false, true, false}},
                      {"link", {0, 2, 2}},
                      {"attention", with_attention ? attention : json(nullptr)},
                      {"kept", kept}};
  const json s = {{"method", method}, {"case", "mrms"}, {"agents", {"a0", "a1", "a2"}}, {"frames", {frame}}};
  fs::create_directories(dir / method);
  write_text_atomic(dir / method / "selections.json", s.dump(1) + "\n");
}

void write_dataset_images(const fs::path& dataset) {
  fs::create_directories(dataset / "rgb");
  for (int a = 0; a < 3; ++a) {
    Image<Rgb8> image(48, 32, Rgb8{static_cast<uint8_t>(60 * a), 120, static_cast<uint8_t>(200 - 50 * a)});
    write_file_atomic(dataset / "rgb" / fmt::format("a{}.png", a), encode_png(image));
  }
}

}  // namespace mapsim::report::fixtures
