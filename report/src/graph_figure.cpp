#include "mapsim/report/graph_figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"

namespace mapsim::report {

namespace {

// Colours are BGR, as OpenCV draws them.
const cv::Scalar kWhite(255, 255, 255), kBlack(0, 0, 0), kGrey(110, 110, 110), kRed(40, 40, 220),
    kArrow(150, 80, 20), kKept(0, 140, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kMargin = 16, kTitleHeight = 34, kTileHeight = 128, kGap = 32, kCaptionLine = 16, kCell = 44;

void text(cv::Mat& canvas, const std::string& s, cv::Point at, double scale = 0.45,
          const cv::Scalar& c = kBlack, int thickness = 1) {
  cv::putText(canvas, s, at, kFont, scale, c, thickness, cv::LINE_AA);
}

int text_width(const std::string& s, double scale = 0.45) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, 1, &baseline).width;
}

std::string fits(std::string s, int width) {
  while (s.size() > 1 && text_width(s) > width) s.pop_back();
  return s;
}

cv::Scalar blend(const cv::Scalar& a, const cv::Scalar& b, double t) { return a * (1 - t) + b * t; }

double clamp01(double v) { return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; }

// An arrow from `from` to `to` bending down by `depth`, labelled near its head.
void draw_arc(cv::Mat& canvas, cv::Point2d from, cv::Point2d to, double depth, double kept,
              const std::string& label) {
  const double w = clamp01(kept);
  const cv::Scalar c = blend(kWhite, kArrow, 0.3 + 0.7 * w);
  const int thickness = 1 + static_cast<int>(std::lround(6 * w));
  const cv::Point2d control((from.x + to.x) / 2, from.y + 2 * depth);
  std::vector<cv::Point> curve;
  constexpr int kSteps = 40;
  for (int s = 0; s <= kSteps; ++s) {
    const double t = s / static_cast<double>(kSteps);
    const cv::Point2d p = (1 - t) * (1 - t) * from + 2 * (1 - t) * t * control + t * t * to;
    curve.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  }
  const double head = 9 + 1.5 * thickness;
  cv::polylines(canvas, curve, false, c, thickness, cv::LINE_AA);
  // The head, along the curve's last direction.
  const cv::Point2d tip = to,
                    before = (1 - 0.9) * (1 - 0.9) * from + 2 * (1 - 0.9) * 0.9 * control + 0.81 * to;
  cv::Point2d d = tip - before;
  d /= std::max(1e-9, std::hypot(d.x, d.y));
  const cv::Point2d n(-d.y, d.x);
  const cv::Point head_points[] = {tip, tip - head * d + 0.5 * head * n, tip - head * d - 0.5 * head * n};
  cv::fillConvexPoly(canvas, head_points, 3, c, cv::LINE_AA);
  // The weight three quarters along, near the receiving agent (whose row of M it is), on white so that
  // crossing arcs do not hide it.
  const cv::Point at = curve[kSteps * 3 / 4];
  const int width = text_width(label);
  cv::rectangle(canvas, cv::Rect(at.x - width / 2 - 2, at.y - 7, width + 4, 15), kWhite, cv::FILLED);
  text(canvas, label, {at.x - width / 2, at.y + 5}, 0.45, kBlack);
}

// M as a heatmap with its numbers; `kept` entries outlined.
void draw_matrix(cv::Mat& canvas, cv::Point origin, const std::vector<std::vector<double>>& m,
                 const std::vector<std::vector<double>>& kept) {
  const int n = static_cast<int>(m.size());
  text(canvas, "M: row i = agent i's weights", {origin.x, origin.y + 12}, 0.45, kGrey);
  const cv::Point grid(origin.x + 22, origin.y + 38);
  for (int j = 0; j < n; ++j)
    text(canvas, std::to_string(j), {grid.x + j * kCell + kCell / 2 - 4, grid.y - 6});
  for (int i = 0; i < n; ++i) {
    text(canvas, std::to_string(i), {origin.x + 4, grid.y + i * kCell + kCell / 2 + 5});
    for (int j = 0; j < n; ++j) {
      const double v = clamp01(m[i][j]);
      const cv::Rect cell(grid.x + j * kCell, grid.y + i * kCell, kCell, kCell);
      cv::rectangle(canvas, cell, blend(kWhite, cv::Scalar(120, 50, 10), v), cv::FILLED);
      cv::rectangle(canvas, cell, cv::Scalar(200, 200, 200), 1);
      const std::string label = fmt::format("{:.2f}", m[i][j]);
      text(canvas, label, {cell.x + (kCell - text_width(label, 0.4)) / 2, cell.y + kCell / 2 + 5}, 0.4,
           v > 0.55 ? kWhite : kBlack);
    }
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (kept[i][j] != 0)
        cv::rectangle(canvas, cv::Rect(grid.x + j * kCell + 1, grid.y + i * kCell + 1, kCell - 2, kCell - 2),
                      kKept, 2);
}

std::vector<uint8_t> png_of(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  Image<Rgb8> image(rgb.cols, rgb.rows);
  for (int y = 0; y < rgb.rows; ++y) std::memcpy(&image(0, y), rgb.ptr(y), 3 * static_cast<size_t>(rgb.cols));
  return encode_png(image);
}

// An 8-bit grey, RGB or RGBA PNG as BGR; empty when it cannot be read.
cv::Mat read_bgr(const fs::path& path) {
  DecodedPng png;
  try {
    png = decode_png(read_file(path), path.string());
  } catch (const Error&) {
    return {};
  }
  if (png.bit_depth != 8 || png.channels == 2) return {};
  const int to_bgr = png.channels == 1   ? cv::COLOR_GRAY2BGR
                     : png.channels == 3 ? cv::COLOR_RGB2BGR
                                         : cv::COLOR_RGBA2BGR;
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(png.height, png.width, CV_8UC(png.channels), png.pixels.data()), bgr, to_bgr);
  return bgr;
}

// The agents' images, all or none: empty, with figure.missing set, when one cannot be read.
std::vector<cv::Mat> read_agent_images(const SelectionFrame& frame, const fs::path& dataset,
                                       GraphFigure& figure) {
  std::vector<cv::Mat> images;
  for (const std::string& rel : frame.images) {
    const fs::path path = dataset / rel;
    std::error_code ec;
    cv::Mat image = !dataset.empty() && fs::is_regular_file(path, ec) ? read_bgr(path) : cv::Mat();
    if (image.empty()) {
      figure.missing = rel;
      return {};
    }
    images.push_back(image);
  }
  return images;
}

// The agents' tiles in a row from `top`, each captioned; returns each tile's centre x.
std::vector<double> draw_tiles(cv::Mat& canvas, const SelectionFrame& frame,
                               const std::vector<cv::Mat>& images, const std::vector<std::string>& agents,
                               int tile_width, int top) {
  const int n = static_cast<int>(images.size());
  std::vector<double> centre(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const int left = kMargin + i * (tile_width + kGap);
    centre[k] = left + tile_width / 2.0;
    cv::Mat tile;
    cv::resize(images[k], tile, {tile_width, kTileHeight}, 0, 0, cv::INTER_AREA);
    tile.copyTo(canvas(cv::Rect(left, top, tile_width, kTileHeight)));
    const bool degraded = frame.degraded[k];
    if (degraded)
      cv::rectangle(canvas, cv::Rect(left - 3, top - 3, tile_width + 6, kTileHeight + 6), kRed, 4);
    const std::string name = i < static_cast<int>(agents.size()) ? agents[k] : "";
    const int link = frame.link[k];
    const int y = top + kTileHeight + 16;
    text(canvas, fits(fmt::format("{}: {}", i, name), tile_width), {left, y});
    text(canvas, degraded ? (link != i ? fmt::format("degraded, needs {}", link) : "degraded") : "normal",
         {left, y + kCaptionLine}, 0.45, degraded ? kRed : kGrey);
    text(canvas, fmt::format("self m={:.2f}", frame.attention[k][k]), {left, y + 2 * kCaptionLine}, 0.45,
         kGrey);
  }
  return centre;
}

// Arrow j -> i: agent i uses agent j's features. Outgoing ends sit left of a tile's centre, incoming
// ends right of it, so the two directions between a pair never share a line.
void draw_links(cv::Mat& canvas, const SelectionFrame& frame, const std::vector<double>& centre,
                double arcs_top) {
  const int n = static_cast<int>(centre.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double kept = frame.kept[static_cast<size_t>(i)][static_cast<size_t>(j)];
      if (i == j || kept == 0) continue;
      const double depth = 20 + 26 * std::abs(i - j) + (j > i ? 14 : 0);
      draw_arc(canvas, {centre[static_cast<size_t>(j)] - 12, arcs_top},
               {centre[static_cast<size_t>(i)] + 12, arcs_top}, depth, kept,
               fmt::format("{:.2f}", frame.attention[static_cast<size_t>(i)][static_cast<size_t>(j)]));
    }
}

}  // namespace

GraphFigure draw_graph_figure(const SelectionFrame& frame, const std::vector<std::string>& agents,
                              const fs::path& dataset, const std::string& title) {
  MAPSIM_CHECK(!frame.attention.empty());
  const int n = static_cast<int>(frame.attention.size());
  GraphFigure figure;
  const std::vector<cv::Mat> images = read_agent_images(frame, dataset, figure);
  figure.images_read = !images.empty();

  int tile_width = 0, row_width = 0, row_height = 0;
  if (figure.images_read) {
    const double aspect = images[0].cols / static_cast<double>(images[0].rows);
    tile_width = std::clamp(static_cast<int>(std::lround(kTileHeight * aspect)), 96, 200);
    row_width = n * tile_width + (n - 1) * kGap;
    row_height = kTileHeight + 3 * kCaptionLine + 8 + 50 + 26 * (n - 1);  // tiles, captions, the arcs
  }
  const int matrix_width = 22 + n * kCell, matrix_height = 38 + n * kCell;
  const int width =
      std::max(kMargin + (row_width > 0 ? row_width + 2 * kGap : 0) + matrix_width + kMargin, 720);
  const int height = kTitleHeight + std::max(row_height, matrix_height) + 3 * kCaptionLine + kMargin;
  cv::Mat canvas(height, width, CV_8UC3, kWhite);
  text(canvas, title, {kMargin, 22}, 0.6, kBlack, 1);

  if (figure.images_read) {
    const int top = kTitleHeight + 4;
    const std::vector<double> centre = draw_tiles(canvas, frame, images, agents, tile_width, top);
    draw_links(canvas, frame, centre, top + kTileHeight + 3 * kCaptionLine + 8);
  }
  const int matrix_left = figure.images_read ? kMargin + row_width + 2 * kGap : kMargin;
  draw_matrix(canvas, {matrix_left, kTitleHeight + 4}, frame.attention, frame.kept);

  const int legend_y = height - kMargin - 2 * kCaptionLine + 4;
  if (figure.images_read) {
    text(canvas,
         "red border: degraded agent; arrow j -> i: agent i uses agent j's features (width: kept weight, "
         "number: m_ij)",
         {kMargin, legend_y}, 0.42, kGrey);
  } else {
    text(canvas,
         fits("dataset images not found (" + figure.missing + "): the matrix only", width - 2 * kMargin),
         {kMargin, legend_y}, 0.42, kRed);
  }
  text(canvas, "orange outline: entries kept at inference (the links); diagonal: the agent's own weight",
       {kMargin, legend_y + kCaptionLine}, 0.42, kGrey);
  figure.png = png_of(canvas);
  return figure;
}

}  // namespace mapsim::report
