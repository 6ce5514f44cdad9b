// The SVG writer: well-formed markup, one element per point or bar, ticks on linear and log axes.
#include "mapsim/report/svg.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mapsim::report {
namespace {

// Checks that every tag closes in order and that text holds no bare '<' or '&'; returns the root's
// name, or "" with `error` set.
std::string check_xml(const std::string& xml, std::string& error) {
  std::vector<std::string> open;
  std::string root;
  size_t i = 0;
  while (i < xml.size()) {
    if (xml[i] != '<') {
      if (xml[i] == '&') {
        const size_t semi = xml.find(';', i);
        if (semi == std::string::npos || semi - i > 6) return error = "bare & at " + std::to_string(i), "";
      }
      ++i;
      continue;
    }
    const size_t end = xml.find('>', i);
    if (end == std::string::npos) return error = "unclosed tag at " + std::to_string(i), "";
    const std::string tag = xml.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag.find('<') != std::string::npos) return error = "'<' inside tag " + tag, "";
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1))
        return error = "mismatched </" + tag.substr(1) + ">", "";
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \n/"));
    if (root.empty()) root = name;
    if (tag.back() != '/') open.push_back(name);
  }
  if (!open.empty()) return error = "<" + open.back() + "> never closed", "";
  return root;
}

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

TEST(ReportSvg, ScatterIsWellFormedWithOnePointElementPerDrawablePoint) {
  SvgPlot plot("MRMS: bandwidth <against> mIoU & more", Axis{"MBpf", AxisScale::kLog10}, Axis{"mIoU, %"});
  plot.add(
      PlotSeries{"avg", {{0.385, 57.3, "When2com"}, {2.5, 40.5, "CatAll"}, {0.5, 37.0, "RandCom"}}, false});
  plot.add(PlotSeries{"noisy",
                      {{0.385, 56.5, "When2com"},
                       {2.5, 29.1, "CatAll"},
                       {0, 30.0, "on no log axis"},
                       {1.0, std::nan(""), "no figure"}},
                      true});
  plot.add(ReferenceLine{57.8, "AllNorm", 0});
  const std::string svg = plot.render();
  std::string error;
  EXPECT_EQ(check_xml(svg, error), "svg") << error << "\n" << svg;
  EXPECT_EQ(count(svg, "class=\"point\""), 5u);
  EXPECT_EQ(count(svg, "class=\"point-label\""), 5u);
  EXPECT_EQ(count(svg, "class=\"reference\""), 1u);
  EXPECT_EQ(count(svg, "<polyline"), 1u);
  EXPECT_NE(svg.find("bandwidth &lt;against&gt; mIoU &amp; more"), std::string::npos);
  EXPECT_NE(svg.find("width=\"640\" height=\"420\""), std::string::npos);  // an <img> needs its size
}

TEST(ReportSvg, BarChartHasOneBarPerValue) {
  const std::string svg =
      bar_chart_svg("selection", Axis{"accuracy, %", AxisScale::kLinear, 0, 100}, {"WhenToCom", "Grouping"},
                    {{"When2com", {90, 80}}, {"Who2com", {50, std::nan("")}}});
  std::string error;
  EXPECT_EQ(check_xml(svg, error), "svg") << error;
  EXPECT_EQ(count(svg, "class=\"bar\""), 3u);
}

TEST(ReportSvg, Log10TicksArePowersOfTen) {
  EXPECT_EQ(axis_ticks(AxisScale::kLog10, 0.005, 20), (std::vector<double>{0.01, 0.1, 1, 10}));
}

TEST(ReportSvg, Log10TicksWithinOneDecadeAddTwoAndFive) {
  EXPECT_EQ(axis_ticks(AxisScale::kLog10, 0.3, 6), (std::vector<double>{0.5, 1, 2, 5}));
}

TEST(ReportSvg, Log2TicksArePowersOfTwo) {
  EXPECT_EQ(axis_ticks(AxisScale::kLog2, 3, 70), (std::vector<double>{4, 8, 16, 32, 64}));
}

TEST(ReportSvg, LinearTicksStepOneTwoFive) {
  EXPECT_EQ(axis_ticks(AxisScale::kLinear, 0, 100), (std::vector<double>{0, 20, 40, 60, 80, 100}));
  EXPECT_EQ(axis_ticks(AxisScale::kLinear, 28, 41), (std::vector<double>{30, 35, 40}));
  EXPECT_EQ(axis_ticks(AxisScale::kLinear, 0.3, 1.1), (std::vector<double>{0.4, 0.6, 0.8, 1.0}));
}

}  // namespace
}  // namespace mapsim::report
