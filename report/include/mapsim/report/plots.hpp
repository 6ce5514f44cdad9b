#pragma once
// The report's plots of bench runs, as SVG text: bandwidth against accuracy, the query- and key-size
// curves, and the WhenToCom and grouping accuracies. Each returns "" when there is nothing to draw,
// with the reason in `note`. Points of runs averaged over seeds carry ± one standard deviation as error bars.
#include <string>
#include <vector>

#include "mapsim/report/run.hpp"
#include "mapsim/report/sweep.hpp"

namespace mapsim::report {

// MBpf (log x) against mIoU avg and noisy (accuracy degraded and normal for shapes), one labelled point
// per method; methods with no bandwidth (AllNorm, OccDeg) as horizontal reference lines; the paper's
// figures beside ours in series of their own.
std::string bandwidth_plot(const BenchRun& run, std::string& note);
// When2com's mIoU noisy and avg (accuracy for shapes) and grouping accuracy against the swept setting,
// log2 x axis.
std::string sweep_plot(const std::vector<BenchRun>& runs, const Sweep& sweep, std::string& note);
// WhenToCom and grouping accuracy per method that reports either, as grouped bars.
std::string selection_plot(const BenchRun& run, std::string& note);

}  // namespace mapsim::report
