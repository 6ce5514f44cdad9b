#include "mapsim/report/paper.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <limits>

namespace mapsim::report {

namespace {

constexpr double kNone = kUnknown;

struct Name {
  const char* method;
  const char* paper;
};
constexpr Name kNames[] = {
    {"allnorm", "AllNorm"},     {"nocom", "OccDeg"},      {"catall", "CatAll"},
    {"auxattend", "AuxAttend"}, {"commnet", "CommNet"},   {"vain", "VAIN"},
    {"tarmac", "TarMac"},       {"mvcnn", "MVCNN"},       {"randcom", "RandCom"},
    {"who2com", "Who2com"},     {"when2com", "When2com"}, {"when2com_no_hcom", "When2com w/o H-Com"}};

// The paper's row orders: tables 1 and 2 (segmentation) and table 3 (3D shapes, SPEC section 11).
constexpr const char* kSegmentationOrder[] = {"allnorm", "nocom",    "catall",           "auxattend",
                                              "commnet", "vain",     "tarmac",           "randcom",
                                              "who2com", "when2com", "when2com_no_hcom", "mvcnn"};
constexpr const char* kShapesOrder[] = {"nocom",     "allnorm", "randcom",  "catall",
                                        "auxattend", "mvcnn",   "commnet",  "vain",
                                        "tarmac",    "who2com", "when2com", "when2com_no_hcom"};

// Percentages as the paper prints them; MBpf; links per agent (or, for shapes, as a fraction).
struct PaperRow {
  const char* method;
  double noisy, normal, avg, mbpf, links;
};
constexpr PaperRow kMrms[] = {
    {"allnorm", 57.85, 57.74, 57.80, kNone, kNone}, {"nocom", 30.06, 56.31, 43.19, kNone, kNone},
    {"catall", 29.07, 51.83, 40.45, 2.5, 5},        {"auxattend", 33.69, 56.27, 44.98, 2.5, 5},
    {"commnet", 23.68, 52.67, 38.18, kNone, kNone}, {"tarmac", 51.09, 56.74, 53.92, 2.5, 5},
    {"randcom", 21.22, 52.74, 36.98, 0.5, 1},       {"who2com", 31.96, 56.11, 44.04, 0.5, 1},
    {"when2com", 56.52, 58.04, 57.28, 0.385, 0.77}};
constexpr PaperRow kMrmps[] = {{"nocom", 25.2, 46.74, 35.97, kNone, kNone},
                               {"tarmac", 29.78, 51.39, 40.59, 2.0, 4},
                               {"when2com", 30.38, 51.26, 40.82, 0.55, 1.08}};
constexpr PaperRow kSrms[] = {{"who2com", kNone, kNone, kNone, 2, kNone},
                              {"when2com", kNone, kNone, kNone, 0.98, kNone}};
// Degraded-split accuracy; links as a fraction of full connectivity.
constexpr PaperRow kShapes[] = {
    {"nocom", 55.02, kNone, kNone, kNone, kNone},  {"allnorm", 83.66, kNone, kNone, kNone, kNone},
    {"randcom", 54.28, kNone, kNone, kNone, 0.11}, {"catall", 73.82, kNone, kNone, 8, 1},
    {"mvcnn", 31.80, kNone, kNone, 8, 1},          {"commnet", 71.52, kNone, kNone, 8, 1},
    {"vain", 75.09, kNone, kNone, 8, 1},           {"tarmac", 78.73, kNone, kNone, 8, 1},
    {"when2com", 80.72, kNone, kNone, 1.32, 0.176}};

template <size_t N>
int rank_in(const char* const (&order)[N], const std::string& method) {
  const auto it = std::find(std::begin(order), std::end(order), method);
  return it == std::end(order) ? static_cast<int>(N) : static_cast<int>(it - std::begin(order));
}

template <size_t N>
void add_rows(BenchRun& run, const PaperRow (&rows)[N]) {
  for (const PaperRow& row : rows) {
    MethodFigures& m = run.methods.emplace_back();
    m.name = row.method;
    m.mbpf = row.mbpf;
    if (run.segmentation()) {
      m.miou_noisy = row.noisy / 100;
      m.miou_normal = row.normal / 100;
      m.miou_avg = row.avg / 100;
      m.links = row.links;
    } else {
      m.accuracy = row.noisy / 100;
      m.link_fraction = row.links;
    }
  }
}

}  // namespace

std::string paper_name(const std::string& method) {
  for (const Name& n : kNames)
    if (method == n.method) return n.paper;
  return method;
}

std::string row_name(const MethodFigures& m) {
  return (m.label.empty() ? paper_name(m.name) : m.label) + (m.reference() ? " (reference code)" : "");
}

int paper_rank(const std::string& case_name, const std::string& method) {
  return case_name == "shapes" ? rank_in(kShapesOrder, method) : rank_in(kSegmentationOrder, method);
}

std::vector<const MethodFigures*> methods_in_paper_order(const BenchRun& run) {
  std::vector<const MethodFigures*> methods;
  for (const MethodFigures& m : run.methods) methods.push_back(&m);
  std::stable_sort(methods.begin(), methods.end(), [&](const MethodFigures* a, const MethodFigures* b) {
    return std::pair(paper_rank(run.case_name, a->name), a->reference()) <
           std::pair(paper_rank(run.case_name, b->name), b->reference());
  });
  return methods;
}

std::string case_label(const std::string& case_name) {
  if (case_name == "shapes")
    return "3D shapes";  // as the paper names the case, not an acronym like the others
  std::string s = case_name;
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

BenchRun paper_run(const std::string& case_name) {
  BenchRun run;
  run.case_name = case_name;
  run.dir = "the paper";
  if (case_name == "mrms") add_rows(run, kMrms);
  if (case_name == "mrmps") add_rows(run, kMrmps);
  if (case_name == "srms") add_rows(run, kSrms);
  if (case_name == "shapes") add_rows(run, kShapes);
  return run;
}

}  // namespace mapsim::report
