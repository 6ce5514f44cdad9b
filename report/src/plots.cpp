#include "mapsim/report/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mapsim/report/paper.hpp"
#include "mapsim/report/svg.hpp"

namespace mapsim::report {

namespace {

// The two figures each plot shows per method: mIoU avg and noisy, or accuracy degraded and normal.
struct Measure {
  const char* name;
  double MethodFigures::*field;
};
std::vector<Measure> measures(bool segmentation) {
  if (segmentation)
    return {{"mIoU avg", &MethodFigures::miou_avg}, {"mIoU noisy", &MethodFigures::miou_noisy}};
  return {{"accuracy (degraded)", &MethodFigures::accuracy},
          {"accuracy (normal)", &MethodFigures::accuracy_normal}};
}

// The error bar of a figure in percent: its standard deviation over the seeds, 0 with one seed.
double error_of(const MethodFigures& m, double MethodFigures::*field) {
  const double spread = seed_spread(m, [field](const MethodFigures& x) { return x.*field; });
  return std::isnan(spread) ? 0 : 100 * spread;
}

}  // namespace

std::string bandwidth_plot(const BenchRun& run, std::string& note) {
  const std::vector<Measure> ms = measures(run.segmentation());
  Axis x{"bandwidth, MB per agent per frame (log scale)", AxisScale::kLog10};
  Axis y{run.segmentation() ? "mIoU, %" : "accuracy, %", AxisScale::kLinear};
  SvgPlot plot(fmt::format("{}: bandwidth against {}, ours and the paper's", case_label(run.case_name),
                           run.segmentation() ? "mIoU" : "accuracy"),
               x, y);
  // Ours (with the seeds' spread), then the paper's figure (SPEC section 11) in series of its own.
  const BenchRun paper = paper_run(run.case_name);
  size_t ours = 0;
  for (const BenchRun* r : {&run, &paper}) {
    const bool of_paper = r == &paper;
    for (size_t k = 0; k < ms.size(); ++k) {
      PlotSeries series{of_paper ? fmt::format("the paper: {}", ms[k].name) : ms[k].name, {}, false};
      const int colour = static_cast<int>(of_paper ? ms.size() + k : k);
      for (const MethodFigures* m : methods_in_paper_order(*r)) {
        const double v = m->*ms[k].field;
        if (std::isnan(v) || std::isnan(m->mbpf)) continue;
        if (m->mbpf > 0) {
          series.points.push_back({m->mbpf, 100 * v, k == 0 ? row_name(*m) : "",  // one label per method
                                   error_of(*m, ms[k].field)});
          ours += !of_paper;
        } else {  // no communication: a level to compare with, not a point on a log axis
          plot.add(ReferenceLine{
              100 * v,
              fmt::format("{}{}, {} (0 MBpf)", of_paper ? "the paper: " : "", row_name(*m), ms[k].name),
              colour});
        }
      }
      plot.add(std::move(series));
    }
  }
  if (ours == 0) {
    note = fmt::format("{}: no method with a bandwidth and a figure; no bandwidth plot", run.label());
    return "";
  }
  return plot.render();
}

std::string sweep_plot(const std::vector<BenchRun>& runs, const Sweep& sweep, std::string& note) {
  const bool segmentation = runs[sweep.runs.front()].segmentation();
  // Grouping accuracy beside the task's figures, as the paper's query- and key-size figures show it.
  const std::vector<Measure> ms =
      segmentation ? std::vector<Measure>{{"When2com mIoU noisy", &MethodFigures::miou_noisy},
                                          {"When2com mIoU avg", &MethodFigures::miou_avg},
                                          {"When2com grouping accuracy", &MethodFigures::grouping_acc}}
                   : std::vector<Measure>{{"When2com accuracy (degraded)", &MethodFigures::accuracy},
                                          {"When2com accuracy (normal)", &MethodFigures::accuracy_normal},
                                          {"When2com grouping accuracy", &MethodFigures::grouping_acc}};
  const std::string symbol = sweep.setting == SweptSetting::kQuerySize ? "Q" : "K";
  SvgPlot plot(
      fmt::format("{}: When2com against the {}", case_label(sweep.case_name), setting_name(sweep.setting)),
      Axis{fmt::format("{} (log2 scale)", setting_name(sweep.setting)), AxisScale::kLog2},
      Axis{segmentation ? "mIoU or grouping accuracy, %" : "accuracy, %", AxisScale::kLinear});
  size_t points = 0;
  for (const Measure& m : ms) {
    PlotSeries series{m.name, {}, true};
    for (size_t i : sweep.runs) {
      const MethodFigures* w = runs[i].method("when2com");
      if (!w || std::isnan(w->*m.field)) continue;
      series.points.push_back({static_cast<double>(setting_value(runs[i], sweep.setting)),
                               100 * (w->*m.field), "", error_of(*w, m.field)});
      ++points;
    }
    plot.add(std::move(series));
  }
  if (points < 2) {
    note = fmt::format("{} sweep of {} runs: fewer than two of them have When2com figures; no curve drawn",
                       symbol, sweep.runs.size());
    return "";
  }
  return plot.render();
}

std::string selection_plot(const BenchRun& run, std::string& note) {
  std::vector<BarGroup> groups;
  for (const MethodFigures* m : methods_in_paper_order(run))
    if (!std::isnan(m->when2com_acc) || !std::isnan(m->grouping_acc))
      groups.push_back({row_name(*m), {100 * m->when2com_acc, 100 * m->grouping_acc}});
  if (groups.empty()) {
    note = fmt::format("{}: no method reports WhenToCom or grouping accuracy; no bar chart", run.label());
    return "";
  }
  return bar_chart_svg(fmt::format("{}: WhenToCom and grouping accuracy", case_label(run.case_name)),
                       Axis{"accuracy, %", AxisScale::kLinear, 0, 100}, {"WhenToCom", "Grouping"}, groups);
}

}  // namespace mapsim::report
