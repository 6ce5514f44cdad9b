#pragma once
// A small SVG plot writer: axes with ticks and labels (linear, log10 or log2), scatter and line series
// with labelled points and error bars, horizontal reference lines, grouped bar charts, and a legend. No
// plotting library; the output is plain SVG 1.1 that browsers show as an <img>. Each point is one <circle
// class="point">, each bar one <rect class="bar">.
#include <string>
#include <vector>

namespace mapsim::report {

enum class AxisScale { kLinear, kLog10, kLog2 };

struct Axis {
  std::string label;
  AxisScale scale = AxisScale::kLinear;
  // Fixed range when lo < hi; otherwise taken from the data (log axes use only positive values).
  double lo = 0, hi = 0;
};

struct PlotPoint {
  double x = 0, y = 0;
  std::string label;  // written beside the point; may be empty
  double error = 0;   // > 0: a vertical bar from y - error to y + error (<path class="error-bar">)
};

struct PlotSeries {
  std::string name;  // in the legend
  std::vector<PlotPoint> points;
  bool connect = false;  // draw a line through the points in the order given
};

struct ReferenceLine {
  double y = 0;
  std::string label;
  int series = 0;  // takes this series' colour
};

class SvgPlot {
 public:
  SvgPlot(std::string title, Axis x, Axis y, int width = 640, int height = 420);
  void add(PlotSeries series);
  void add(ReferenceLine line);
  // Points whose x or y is NaN, or not positive on a log axis, are left out.
  std::string render() const;

 private:
  std::string title_;
  Axis x_, y_;
  int width_, height_;
  std::vector<PlotSeries> series_;
  std::vector<ReferenceLine> references_;
};

struct BarGroup {
  std::string label;           // under the group
  std::vector<double> values;  // one per series; NaN = no bar
};

// Grouped bars on a linear y axis from 0 (or from `y.lo`..`y.hi` when given).
std::string bar_chart_svg(const std::string& title, const Axis& y, const std::vector<std::string>& series,
                          const std::vector<BarGroup>& groups, int width = 640, int height = 420);

// Tick positions of an axis covering [lo, hi]: 1-2-5 steps (linear), powers of ten or of two (log).
std::vector<double> axis_ticks(AxisScale scale, double lo, double hi);

std::string xml_escape(const std::string& text);

}  // namespace mapsim::report
