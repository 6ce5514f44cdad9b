#include "mapsim/generator/inspect.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "mapsim/common/io.hpp"

namespace mapsim {

namespace {

std::vector<nlohmann::json> read_frames(const fs::path& dataset) {
  const fs::path path = dataset / "frames.jsonl";
  if (!fs::exists(path))
    throw_error("{}: no frames.jsonl (not a MAPSim dataset, or its generation has not finished)",
                dataset.string());
  std::vector<nlohmann::json> frames;
  std::istringstream lines(read_text(path));
  std::string line;
  while (std::getline(lines, line)) {
    auto frame = nlohmann::json::parse(line, nullptr, false);
    if (frame.is_discarded() || !frame.contains("agents"))
      throw_error("{}:{}: not a frame record", path.string(), frames.size() + 1);
    frames.push_back(std::move(frame));
  }
  return frames;
}

Image<Rgb8> colorize_depth(const Image<float>& depth) {
  float near = std::numeric_limits<float>::infinity(), far = 0;
  for (float d : depth.pixels())
    if (std::isfinite(d) && d > 0) near = std::min(near, d), far = std::max(far, d);
  cv::Mat grey(depth.height(), depth.width(), CV_8UC1, cv::Scalar(0));
  const double span = far > near ? 1.0 / near - 1.0 / far : 1.0;
  for (int y = 0; y < depth.height(); ++y)
    for (int x = 0; x < depth.width(); ++x) {
      const float d = depth(x, y);
      if (std::isfinite(d) && d > 0)
        grey.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(255.0 * (1.0 / d - 1.0 / far) / span);
    }
  cv::Mat bgr, rgb;
  cv::applyColorMap(grey, bgr, cv::COLORMAP_TURBO);
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  Image<Rgb8> out(depth.width(), depth.height());
  for (int y = 0; y < depth.height(); ++y)
    for (int x = 0; x < depth.width(); ++x) {
      const auto& p = rgb.at<cv::Vec3b>(y, x);
      out(x, y) = std::isfinite(depth(x, y)) ? Rgb8{p[0], p[1], p[2]} : Rgb8{0, 0, 0};
    }
  return out;
}

void paste(Image<Rgb8>& sheet, const Image<Rgb8>& tile, int x0, int y0) {
  for (int y = 0; y < tile.height(); ++y)
    for (int x = 0; x < tile.width(); ++x) sheet(x0 + x, y0 + y) = tile(x, y);
}

// A white strip `width` wide naming each column of `column_width` pixels.
Image<Rgb8> column_titles(const std::vector<std::string>& titles, int column_width, int width) {
  constexpr int kHeight = 18;
  cv::Mat strip(kHeight, width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t c = 0; c < titles.size(); ++c)
    cv::putText(strip, titles[c], cv::Point(static_cast<int>(c) * column_width + 4, kHeight - 5),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  Image<Rgb8> out(width, kHeight);
  std::memcpy(out.data(), strip.data, out.size() * sizeof(Rgb8));  // black on white: the same in BGR
  return out;
}

}  // namespace

void write_preview(const fs::path& dataset, size_t frame, const fs::path& out_png) {
  const auto frames = read_frames(dataset);
  if (frame >= frames.size())
    throw_error("--frame {}: the dataset {} has frames 0..{}", frame, dataset.string(), frames.size() - 1);
  check_can_create_dir(out_png.parent_path().empty() ? fs::path(".") : out_png.parent_path());
  const auto& agents = frames[frame]["agents"];
  std::vector<std::vector<Image<Rgb8>>> rows;
  std::vector<std::string> titles;  // every agent's row has the same columns
  for (const auto& agent : agents) {
    titles = {"clean RGB"};
    std::vector<Image<Rgb8>> row = {read_png_rgb(dataset / agent["rgb"].get<std::string>())};
    if (agent.contains("noise")) {
      row.push_back(read_png_rgb(dataset / agent["noise"]["rgb"].get<std::string>()));
      titles.emplace_back("noise RGB");
    }
    row.push_back(colorize_depth(read_npy_f32(dataset / agent["depth"].get<std::string>())));
    titles.emplace_back("depth");
    // The shapes case has no label images: its labels are a class per agent.
    if (agent.contains("labels")) {
      row.push_back(colorize_labels(read_png_u8(dataset / agent["labels"].get<std::string>())));
      titles.emplace_back("classes");
    }
    rows.push_back(std::move(row));
  }
  const int w = rows.front()[0].width(), h = rows.front()[0].height();
  const int columns = static_cast<int>(rows.front().size());
  const Image<Rgb8> header = column_titles(titles, w, columns * w);
  Image<Rgb8> sheet(columns * w, header.height() + h * static_cast<int>(rows.size()));
  paste(sheet, header, 0, 0);
  for (size_t r = 0; r < rows.size(); ++r)
    for (int c = 0; c < columns; ++c)
      paste(sheet, rows[r][static_cast<size_t>(c)], c * w, header.height() + static_cast<int>(r) * h);
  write_file_atomic(out_png, encode_png(sheet));
}

DatasetStats dataset_stats(const fs::path& dataset) {
  const auto frames = read_frames(dataset);
  const auto meta = nlohmann::json::parse(read_text(dataset / "meta.json"), nullptr, false);
  DatasetStats stats;
  stats.case_name = meta.is_object() ? meta.value("case", "") : "";
  stats.frames = frames.size();
  std::set<std::string> edges;
  for (const auto& f : frames) {
    ++stats.frames_per_split[f.value("split", "")];
    if (f.contains("edge")) edges.insert(f["edge"].get<std::string>());
    stats.agents = std::max(stats.agents, f["agents"].size());
    for (const auto& agent : f["agents"]) {
      if (agent.value("degraded", false)) {
        ++stats.degraded;
        if (agent.contains("degradation")) ++stats.degradations[agent["degradation"].value("name", "")];
      }
      if (agent.contains("holds") && agent["holds"] != agent["index"]) ++stats.copies;
      if (agent.contains("class")) ++stats.agents_per_class[agent["class"].get<std::string>()];
    }
  }
  stats.edges = edges.size();
  std::mutex mutex;
  tbb::parallel_for(size_t{0}, frames.size(), [&](size_t i) {
    std::array<uint64_t, kNumClasses> counts{};
    for (const auto& agent : frames[i]["agents"]) {
      if (!agent.contains("labels")) continue;
      const Image<uint8_t> labels = read_png_u8(dataset / agent["labels"].get<std::string>());
      for (uint8_t id : labels.pixels())
        if (id < kNumClasses) ++counts[id];
    }
    const std::lock_guard lock(mutex);
    for (int c = 0; c < kNumClasses; ++c)
      stats.class_pixels[static_cast<size_t>(c)] += counts[static_cast<size_t>(c)];
  });
  return stats;
}

std::string format_stats(const DatasetStats& stats) {
  std::string out = fmt::format("case {}: {} frames x {} agents = {} agent-frames", stats.case_name,
                                stats.frames, stats.agents, stats.frames * stats.agents);
  out += stats.edges > 0 ? fmt::format(" on {} edges\n", stats.edges) : "\n";
  for (const auto& [split, count] : stats.frames_per_split)
    out += fmt::format("  {:<6} {} frames\n", split, count);
  out += fmt::format("noise root: {} degraded agent-frames, {} holding another agent's clean view\n",
                     stats.degraded, stats.copies);
  for (const auto& [name, count] : stats.degradations) out += fmt::format("  {:<16} {}\n", name, count);
  if (!stats.agents_per_class.empty()) out += "agent-frames per class:\n";
  for (const auto& [name, count] : stats.agents_per_class) out += fmt::format("  {:<16} {}\n", name, count);
  uint64_t total = 0;
  for (uint64_t n : stats.class_pixels) total += n;
  if (total == 0) return out;
  out += "class frequencies (share of all pixels):\n";
  for (int c = 0; c < kNumClasses; ++c) {
    const uint64_t n = stats.class_pixels[static_cast<size_t>(c)];
    out += fmt::format("  {:>2} {:<11} {:7.3f}%  {} px\n", c, kClassNames[static_cast<size_t>(c)],
                       total ? 100.0 * static_cast<double>(n) / static_cast<double>(total) : 0.0, n);
  }
  return out;
}

}  // namespace mapsim
