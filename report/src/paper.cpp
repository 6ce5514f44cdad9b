#include "mapsim/report/paper.hpp"

#include <algorithm>

#include "mapsim/common/cases.hpp"

namespace mapsim::report {

namespace {

struct Name {
  const char* method;
  const char* paper;
};
constexpr Name kNames[] = {
    {"allnorm", "AllNorm"},     {"nocom", "OccDeg"},      {"catall", "CatAll"},
    {"auxattend", "AuxAttend"}, {"commnet", "CommNet"},   {"vain", "VAIN"},
    {"tarmac", "TarMac"},       {"mvcnn", "MVCNN"},       {"randcom", "RandCom"},
    {"who2com", "Who2com"},     {"when2com", "When2com"}, {"when2com_no_hcom", "When2com w/o H-Com"}};

void add_rows(BenchRun& run, const std::vector<PaperRow>& rows) {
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
  const std::vector<std::string>& order = case_info(case_name).row_order;
  return static_cast<int>(std::find(order.begin(), order.end(), method) - order.begin());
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

std::string case_label(const std::string& case_name) { return case_info(case_name).title; }

BenchRun paper_run(const std::string& case_name) {
  BenchRun run;
  run.case_name = case_name;
  run.dir = "the paper";
  add_rows(run, case_info(case_name).paper);
  return run;
}

}  // namespace mapsim::report
