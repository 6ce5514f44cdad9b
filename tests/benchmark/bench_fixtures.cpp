#include "bench_fixtures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "mapsim/common/io.hpp"

namespace mapsim::bench::test {

namespace {

using nlohmann::json;

std::vector<std::string> cameras(const std::string& case_name) {
  if (case_name == "srms") return {"target", "normal1", "normal2", "normal3", "normal4"};
  if (case_name == "shapes")
    return {"view0", "view1", "view2", "view3", "view4", "view5", "view6", "view7", "view8"};
  return {"agent1", "agent2", "agent3", "agent4", "agent5", "agent6"};
}

Rgb8 colour_of(int class_id) {
  static const Rgb8 palette[] = {{0, 0, 0},     {220, 40, 40},  {40, 200, 40},
                                 {40, 40, 220}, {220, 220, 40}, {200, 40, 200}};
  return palette[class_id % 6];
}

struct View {
  Image<Rgb8> rgb;
  Image<Rgb8> labels;  // class id in every channel
  int class_id = 0;
};

View clean_view(int class_id, int size, std::mt19937& rng) {
  std::uniform_int_distribution<int> jitter(-20, 20);
  View v{Image<Rgb8>(size, size),
         Image<Rgb8>(size, size, Rgb8{uint8_t(class_id), uint8_t(class_id), uint8_t(class_id)}), class_id};
  const Rgb8 c = colour_of(class_id);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (int k = 0; k < 3; ++k)
        v.rgb(x, y)[static_cast<size_t>(k)] =
            static_cast<uint8_t>(std::clamp(c[static_cast<size_t>(k)] + jitter(rng), 0, 255));
  return v;
}

Image<Rgb8> noise_image(int size, std::mt19937& rng) {
  std::uniform_int_distribution<int> value(0, 255);
  Image<Rgb8> image(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      image(x, y) = Rgb8{uint8_t(value(rng)), uint8_t(value(rng)), uint8_t(value(rng))};
  return image;
}

void write_png(const std::filesystem::path& path, const Image<Rgb8>& image) {
  std::filesystem::create_directories(path.parent_path());
  write_file_atomic(path, encode_png(image));
}

}  // namespace

void write_fixture(const std::filesystem::path& dir, const FixtureOptions& o) {
  namespace fs = std::filesystem;
  const std::vector<std::string> names = cameras(o.case_name);
  const int n = static_cast<int>(names.size());
  const bool shapes = o.case_name == "shapes";
  const std::string clean_root = "airsim-" + o.case_name + "-data",
                    noise_root = "airsim-" + o.case_name + "-noise-data";
  const std::string weather = "async_rotate_fog_000_clear", edge = "0_0__100_0";
  fs::create_directories(dir);
  std::mt19937 rng(static_cast<uint32_t>(o.seed));
  std::uniform_int_distribution<int> pick_class(1, o.classes_used);

  json meta = {
      {"case", o.case_name}, {"image_size", {{"width", o.size}, {"height", o.size}}}, {"seed", o.seed}};
  for (int a = 0; a < n; ++a)
    meta["agents"].push_back({{"index", a}, {"name", names[static_cast<size_t>(a)]}});
  for (int c = 0; c < (shapes ? o.classes_used + 1 : 11); ++c)
    meta["classes"].push_back({{"id", c}, {"name", fmt::format("class{}", c)}});
  write_text_atomic(dir / "meta.json", meta.dump());

  std::string frames_jsonl, gt;
  for (int f = 0; f < o.frames; ++f) {
    const std::string frame = fmt::format("{:06d}", f);
    std::vector<View> views;
    for (int a = 0; a < n; ++a) views.push_back(clean_view(pick_class(rng), o.size, rng));
    // Odd frames: agent 0 is degraded and agent 1 holds its clean view (srms: normal1; shapes: same group).
    const bool degraded = f % 2 == 1;
    std::vector<Image<Rgb8>> noisy_rgb;
    std::vector<Image<Rgb8>> noisy_labels;
    for (int a = 0; a < n; ++a) {
      noisy_rgb.push_back(views[static_cast<size_t>(a)].rgb);
      noisy_labels.push_back(views[static_cast<size_t>(a)].labels);
    }
    if (degraded) {
      noisy_rgb[0] = noise_image(o.size, rng);
      if (!shapes) {
        noisy_rgb[1] = views[0].rgb;
        noisy_labels[1] = views[0].labels;
      }
    }
    json agents = json::array();
    std::vector<int> noise_flags(static_cast<size_t>(n), 0), links(static_cast<size_t>(n));
    for (int a = 0; a < n; ++a) {
      const std::string camera = names[static_cast<size_t>(a)];
      const auto path = [&](const std::string& root, const char* modality) {
        return fmt::format("{}/{}/{}/{}/{}/{}.png", root, modality, weather, edge, camera, frame);
      };
      write_png(dir / path(clean_root, "scene"), views[static_cast<size_t>(a)].rgb);
      write_png(dir / path(noise_root, "scene"), noisy_rgb[static_cast<size_t>(a)]);
      if (!shapes) {
        write_png(dir / path(clean_root, "segmentation_decoded"), views[static_cast<size_t>(a)].labels);
        write_png(dir / path(noise_root, "segmentation_decoded"), noisy_labels[static_cast<size_t>(a)]);
      }
      const bool agent_degraded = degraded && a == 0;
      const int link = agent_degraded ? 1 : a;
      noise_flags[static_cast<size_t>(a)] = agent_degraded;
      links[static_cast<size_t>(a)] = link;
      json aj = {{"index", a},
                 {"name", camera},
                 {"rgb", path(clean_root, "scene")},
                 {"degraded", agent_degraded},
                 {"link", link}};
      json noise = {{"rgb", path(noise_root, "scene")}};
      if (!shapes) {
        aj["segmentation"] = path(clean_root, "segmentation_decoded");
        noise["segmentation"] = path(noise_root, "segmentation_decoded");
      } else {
        aj["class_id"] = views[static_cast<size_t>(a)].class_id;
        aj["group"] = a / 3;
      }
      aj["noise"] = noise;
      if (agent_degraded)
        aj["degradation"] = {{"name", o.degradations[static_cast<size_t>(f / 2) % o.degradations.size()]},
                             {"severity", 1.0}};
      agents.push_back(aj);
    }
    const char* split = f % 5 < 3 ? "train" : f % 5 == 3 ? "val" : "test";
    json line = {{"index", f}, {"edge", edge}, {"frame", frame}, {"split", split}, {"agents", agents}};
    if (o.case_name == "srms") line["srms_label"] = degraded ? 0 : -1;
    frames_jsonl += line.dump() + "\n";
    const std::string label_path =
        fmt::format("{}/scene/{}/{}/{}/{}", clean_root, weather, edge, names[0], frame);
    if (o.case_name == "srms")
      gt += fmt::format("{} {} {}\n", f, degraded ? 0 : -1, label_path);
    else
      gt += fmt::format("({}) ({}) {}\n", fmt::join(noise_flags, ", "), fmt::join(links, ", "), label_path);
  }
  if (!shapes) {
    const std::string gt_name =
        o.case_name == "srms" ? "gt_when_to_communicate.txt" : "gt_mimo_communicate.txt";
    write_text_atomic(dir / noise_root / gt_name, gt);
  }
  write_text_atomic(dir / "frames.jsonl", frames_jsonl);
}

}  // namespace mapsim::bench::test
