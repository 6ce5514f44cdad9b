#include "mapsim/report/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mapsim::report {

namespace {

constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};
const char* colour(size_t i) { return kColours[i % std::size(kColours)]; }

// The plot area inside the picture, pixels.
struct Frame {
  double left, right, top, bottom;
};

double forward(AxisScale s, double v) {
  return s == AxisScale::kLog10 ? std::log10(v) : s == AxisScale::kLog2 ? std::log2(v) : v;
}
double inverse(AxisScale s, double t) {
  return s == AxisScale::kLog10 ? std::pow(10.0, t) : s == AxisScale::kLog2 ? std::exp2(t) : t;
}
bool drawable(AxisScale s, double v) { return std::isfinite(v) && (s == AxisScale::kLinear || v > 0); }

// An axis' range in data units, padded so that no point sits on the frame.
struct Range {
  double lo = 0, hi = 1;
};

Range range_of(const Axis& axis, const std::vector<double>& values) {
  if (axis.lo < axis.hi) return {axis.lo, axis.hi};
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values)
    if (drawable(axis.scale, v)) {
      lo = std::min(lo, forward(axis.scale, v));
      hi = std::max(hi, forward(axis.scale, v));
    }
  if (lo > hi) return axis.scale == AxisScale::kLinear ? Range{0, 1} : Range{1, 10};
  double span = hi - lo;
  if (span == 0) span = axis.scale == AxisScale::kLinear ? std::max(std::abs(lo) * 0.2, 1.0) : 1.0;
  const double pad = span * (axis.scale == AxisScale::kLinear ? 0.08 : 0.15);
  return {inverse(axis.scale, lo - pad), inverse(axis.scale, hi + pad)};
}

double to_pixel(AxisScale s, const Range& r, double v, double p0, double p1) {
  const double t0 = forward(s, r.lo), t1 = forward(s, r.hi);
  return p0 + (forward(s, v) - t0) / (t1 - t0) * (p1 - p0);
}

std::string number(double v) {
  if (v == 0) return "0";
  return fmt::format("{:g}", v);
}

std::string header(int width, int height, const std::string& title) {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n"
      "<text class=\"title\" x=\"{2:.1f}\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">{3}</text>\n",
      width, height, width / 2.0, xml_escape(title));
}

// The frame, grid lines, ticks and their labels, and the axis titles.
std::string axes(const Frame& f, const Axis& x, const Range& xr, const Axis* y, const Range& yr) {
  std::string s = "<g class=\"axes\" stroke=\"#333\" fill=\"none\">\n";
  s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\"/>\n", f.left, f.top,
                   f.right - f.left, f.bottom - f.top);
  s += "</g>\n<g class=\"ticks\">\n";
  for (double t : axis_ticks(x.scale, xr.lo, xr.hi)) {
    const double px = to_pixel(x.scale, xr, t, f.left, f.right);
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>\n",
                     px, f.top, f.bottom);
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#333\"/>\n",
                     px, f.bottom, f.bottom + 5);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", px, f.bottom + 18,
                     number(t));
  }
  if (y)
    for (double t : axis_ticks(y->scale, yr.lo, yr.hi)) {
      const double py = to_pixel(y->scale, yr, t, f.bottom, f.top);
      s +=
          fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>\n",
                      f.left, py, f.right);
      s +=
          fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#333\"/>\n",
                      f.left - 5, py, f.left);
      s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", f.left - 8, py + 4,
                       number(t));
    }
  s += "</g>\n";
  s += fmt::format("<text class=\"x-label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                   (f.left + f.right) / 2, f.bottom + 38, xml_escape(x.label));
  if (y)
    s += fmt::format(
        "<text class=\"y-label\" transform=\"translate({:.1f},{:.1f}) rotate(-90)\" "
        "text-anchor=\"middle\">{}</text>\n",
        f.left - 48, (f.top + f.bottom) / 2, xml_escape(y->label));
  return s;
}

// One row of legend entries under the title.
std::string legend(const std::vector<std::string>& names, double left, double y, bool bars) {
  std::string s = "<g class=\"legend\">\n";
  double x = left;
  for (size_t i = 0; i < names.size(); ++i) {
    if (bars)
      s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"10\" height=\"10\" fill=\"{}\"/>\n", x, y - 9,
                       colour(i));
    else
      s +=
          fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"/>\n", x + 5, y - 4, colour(i));
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", x + 14, y, xml_escape(names[i]));
    x += 30 + 7.0 * static_cast<double>(names[i].size());
  }
  return s + "</g>\n";
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<double> axis_ticks(AxisScale scale, double lo, double hi) {
  std::vector<double> ticks;
  if (!(lo < hi)) return ticks;
  if (scale != AxisScale::kLinear) {
    const double base = scale == AxisScale::kLog10 ? 10 : 2;
    const double t0 = std::ceil(forward(scale, lo) - 1e-9), t1 = std::floor(forward(scale, hi) + 1e-9);
    const double every = std::max(1.0, std::ceil((t1 - t0 + 1) / 10));
    // Negative powers as 1 / base^-t: 0.01 exactly as written.
    const auto power = [](double b, double t) { return t >= 0 ? std::pow(b, t) : 1 / std::pow(b, -t); };
    for (double t = t0; t <= t1; t += every) ticks.push_back(power(base, t));
    if (scale == AxisScale::kLog10 && ticks.size() < 3)  // less than two decades: 2 and 5 between
      for (double t = std::floor(std::log10(lo)); t <= t1; ++t)
        for (double m : {2.0, 5.0})
          if (const double v = t >= 0 ? m * power(10, t) : m / power(10, -t); v >= lo && v <= hi)
            ticks.push_back(v);
    std::sort(ticks.begin(), ticks.end());
    if (ticks.size() >= 2) return ticks;
    ticks.clear();  // a span under one step of the base: linear ticks read better
  }
  // Ticks k * m * 10^e, computed as (k * m) / 10^-e below 1 so that 0.6 is 0.6, not 3 * 0.2.
  const double raw = (hi - lo) / 5;
  const double e = std::floor(std::log10(raw));
  const double magnitude = std::pow(10.0, e);
  double m = 10;
  for (double candidate : {1.0, 2.0, 5.0})
    if (candidate * magnitude >= raw) {
      m = candidate;
      break;
    }
  const auto tick = [&](double k) { return e >= 0 ? k * m * magnitude : k * m / std::pow(10.0, -e); };
  for (double k = std::ceil(lo / (m * magnitude) - 1e-9); tick(k) <= hi + m * magnitude * 1e-9; ++k)
    ticks.push_back(tick(k));
  return ticks;
}

SvgPlot::SvgPlot(std::string title, Axis x, Axis y, int width, int height)
    : title_(std::move(title)), x_(std::move(x)), y_(std::move(y)), width_(width), height_(height) {}

void SvgPlot::add(PlotSeries series) { series_.push_back(std::move(series)); }
void SvgPlot::add(ReferenceLine line) { references_.push_back(std::move(line)); }

namespace {

// Reference lines, their labels pushed apart (upwards from the lowest) so that close levels stay legible.
std::string reference_lines(const std::vector<ReferenceLine>& references, const Axis& y, const Range& yr,
                            const Frame& f) {
  std::vector<std::pair<double, const ReferenceLine*>> levels;
  for (const ReferenceLine& r : references)
    if (drawable(y.scale, r.y)) levels.emplace_back(to_pixel(y.scale, yr, r.y, f.bottom, f.top), &r);
  std::sort(levels.begin(), levels.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string s;
  double label_y = INFINITY;
  for (const auto& [py, r] : levels) {
    label_y = std::min(py - 4, label_y - 13);
    const char* c = colour(static_cast<size_t>(r->series));
    s += fmt::format(
        "<g class=\"reference\"><line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
        "stroke-dasharray=\"{}\"/><text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\" "
        "fill=\"{}\">{}</text></g>\n",
        f.left, py, f.right, py, c, r->series == 0 ? "6 4" : "2 3", f.right - 4, label_y, c,
        xml_escape(r->label));
  }
  return s;
}

// Series i: its line (when connected), error bars, points and point labels.
std::string series_group(const PlotSeries& series, size_t i, const Axis& x, const Axis& y, const Range& xr,
                         const Range& yr, const Frame& f) {
  std::string s = fmt::format("<g class=\"series\" fill=\"{}\">\n", colour(i));
  std::string line;
  std::string marks;
  for (const PlotPoint& p : series.points) {
    if (!drawable(x.scale, p.x) || !drawable(y.scale, p.y)) continue;
    const double px = to_pixel(x.scale, xr, p.x, f.left, f.right),
                 py = to_pixel(y.scale, yr, p.y, f.bottom, f.top);
    line += fmt::format("{}{:.1f},{:.1f}", line.empty() ? "" : " ", px, py);
    if (p.error > 0 && drawable(y.scale, p.y - p.error)) {  // ± the spread, capped at both ends
      const double lo = to_pixel(y.scale, yr, p.y - p.error, f.bottom, f.top),
                   hi = to_pixel(y.scale, yr, p.y + p.error, f.bottom, f.top);
      marks += fmt::format(
          "<path class=\"error-bar\" "
          "d=\"M{0:.1f},{1:.1f}V{2:.1f}M{3:.1f},{1:.1f}H{4:.1f}M{3:.1f},{2:.1f}H{4:.1f}\" "
          "stroke=\"{5}\" fill=\"none\"/>\n",
          px, lo, hi, px - 4, px + 4, colour(i));
    }
    marks += fmt::format(
        "<circle class=\"point\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4.5\"><title>{}</title></circle>\n", px, py,
        xml_escape(
            fmt::format("{} ({}, {})", p.label.empty() ? series.name : p.label, number(p.x), number(p.y))));
    if (!p.label.empty())
      marks += fmt::format(
          "<text class=\"point-label\" x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\"{}>{}</text>\n",
          px > f.right - 90 ? px - 6 : px + 6, py - 6, px > f.right - 90 ? " text-anchor=\"end\"" : "",
          xml_escape(p.label));  // inside the frame
  }
  if (series.connect && !line.empty())
    s += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n", line,
                     colour(i));
  return s + marks + "</g>\n";
}

}  // namespace

std::string SvgPlot::render() const {
  std::vector<double> xs, ys;
  for (const PlotSeries& s : series_)
    for (const PlotPoint& p : s.points)
      if (drawable(x_.scale, p.x) && drawable(y_.scale, p.y)) {
        xs.push_back(p.x);
        ys.push_back(p.y);
        if (p.error > 0 && drawable(y_.scale, p.y - p.error)) ys.push_back(p.y - p.error);
        if (p.error > 0) ys.push_back(p.y + p.error);
      }
  for (const ReferenceLine& r : references_) ys.push_back(r.y);
  const Range xr = range_of(x_, xs), yr = range_of(y_, ys);
  const Frame f{72, width_ - 24.0, 62, height_ - 56.0};

  std::string s = header(width_, height_, title_);
  s += axes(f, x_, xr, &y_, yr);
  s += reference_lines(references_, y_, yr, f);
  for (size_t i = 0; i < series_.size(); ++i) s += series_group(series_[i], i, x_, y_, xr, yr, f);
  std::vector<std::string> names;
  for (const PlotSeries& series : series_) names.push_back(series.name);
  s += legend(names, f.left, 46, false);
  return s + "</svg>\n";
}

std::string bar_chart_svg(const std::string& title, const Axis& y, const std::vector<std::string>& series,
                          const std::vector<BarGroup>& groups, int width, int height) {
  std::vector<double> ys = {0};
  for (const BarGroup& g : groups) ys.insert(ys.end(), g.values.begin(), g.values.end());
  Range yr = range_of(y, ys);
  if (!(y.lo < y.hi)) yr.lo = 0;
  const Frame f{72, width - 24.0, 62, height - 96.0};

  std::string s = header(width, height, title);
  Axis x;
  s += axes(f, x, {0, 0}, &y, yr);  // no x ticks: the groups are labelled below
  const double group_width = (f.right - f.left) / static_cast<double>(std::max<size_t>(groups.size(), 1));
  const double bar_width = group_width * 0.7 / static_cast<double>(std::max<size_t>(series.size(), 1));
  for (size_t g = 0; g < groups.size(); ++g) {
    const double left = f.left + group_width * static_cast<double>(g) + group_width * 0.15;
    s += "<g class=\"group\">\n";
    for (size_t k = 0; k < groups[g].values.size() && k < series.size(); ++k) {
      const double v = groups[g].values[k];
      if (!std::isfinite(v)) continue;
      const double top = to_pixel(AxisScale::kLinear, yr, v, f.bottom, f.top);
      const double x0 = left + bar_width * static_cast<double>(k);
      s += fmt::format(
          "<rect class=\"bar\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\">"
          "<title>{}</title></rect>\n",
          x0, top, bar_width, f.bottom - top, colour(k),
          xml_escape(fmt::format("{} {}: {}", groups[g].label, series[k], number(v))));
      s += fmt::format(
          "<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" font-size=\"10\">{:.0f}</text>\n",
          x0 + bar_width / 2, top - 3, v);
    }
    const double cx = f.left + group_width * (static_cast<double>(g) + 0.5);
    s += fmt::format(
        "<text x=\"{0:.1f}\" y=\"{1:.1f}\" text-anchor=\"end\" transform=\"rotate(-30 {0:.1f} "
        "{1:.1f})\">{2}</text>\n",
        cx, f.bottom + 16, xml_escape(groups[g].label));
    s += "</g>\n";
  }
  s += legend(series, f.left, 46, true);
  return s + "</svg>\n";
}

}  // namespace mapsim::report
