#include "mapsim/common/cases.hpp"

#include <fmt/format.h>

#include "mapsim/common/error.hpp"

namespace mapsim {

namespace {

constexpr double kNone = kNoFigure;

// The paper's row orders: tables 1 and 2 (segmentation) and table 3 (3D shapes, SPEC section 11).
const std::vector<std::string> kSegmentationOrder = {"allnorm", "nocom",    "catall",           "auxattend",
                                                     "commnet", "vain",     "tarmac",           "randcom",
                                                     "who2com", "when2com", "when2com_no_hcom", "mvcnn"};
const std::vector<std::string> kShapesOrder = {"nocom",     "allnorm", "randcom",  "catall",
                                               "auxattend", "mvcnn",   "commnet",  "vain",
                                               "tarmac",    "who2com", "when2com", "when2com_no_hcom"};

CaseInfo srms() {
  return {"srms",
          "SRMS",
          Task::kSegmentation,
          {"target", "normal1", "normal2", "normal3", "normal4"},
          "gt_when_to_communicate.txt",
          LinkRule::kTargetLabel,
          true,
          8,
          CaseTable::kTarget,
          kSegmentationOrder,
          {{"who2com", kNone, kNone, kNone, 2, kNone}, {"when2com", kNone, kNone, kNone, 0.98, kNone}}};
}

CaseInfo mrms() {
  return {"mrms",
          "MRMS",
          Task::kSegmentation,
          {"agent1", "agent2", "agent3", "agent4", "agent5", "agent6"},
          "gt_mimo_communicate.txt",
          LinkRule::kListed,
          false,
          0,
          CaseTable::kSegmentation,
          kSegmentationOrder,
          {{"allnorm", 57.85, 57.74, 57.80, kNone, kNone},
           {"nocom", 30.06, 56.31, 43.19, kNone, kNone},
           {"catall", 29.07, 51.83, 40.45, 2.5, 5},
           {"auxattend", 33.69, 56.27, 44.98, 2.5, 5},
           {"commnet", 23.68, 52.67, 38.18, kNone, kNone},
           {"tarmac", 51.09, 56.74, 53.92, 2.5, 5},
           {"randcom", 21.22, 52.74, 36.98, 0.5, 1},
           {"who2com", 31.96, 56.11, 44.04, 0.5, 1},
           {"when2com", 56.52, 58.04, 57.28, 0.385, 0.77}}};
}

CaseInfo mrmps() {
  return {"mrmps",
          "MRMPS",
          Task::kSegmentation,
          {"DroneNN_main", "DroneNP_main", "DronePN_main", "DronePP_main", "DroneZZ_main"},
          "gt_mimo_communicate.txt",
          LinkRule::kBestOverlap,
          false,
          0,
          CaseTable::kSegmentation,
          kSegmentationOrder,
          {{"nocom", 25.2, 46.74, 35.97, kNone, kNone},
           {"tarmac", 29.78, 51.39, 40.59, 2.0, 4},
           {"when2com", 30.38, 51.26, 40.82, 0.55, 1.08}}};
}

// Degraded-split accuracy; links as a fraction of full connectivity.
CaseInfo shapes() {
  return {"shapes",
          "3D shapes",  // as the paper names the case, not an acronym like the others
          Task::kClassification,
          {},
          "",
          LinkRule::kListed,
          false,
          0,
          CaseTable::kClassification,
          kShapesOrder,
          {{"nocom", 55.02, kNone, kNone, kNone, kNone},
           {"allnorm", 83.66, kNone, kNone, kNone, kNone},
           {"randcom", 54.28, kNone, kNone, kNone, 0.11},
           {"catall", 73.82, kNone, kNone, 8, 1},
           {"mvcnn", 31.80, kNone, kNone, 8, 1},
           {"commnet", 71.52, kNone, kNone, 8, 1},
           {"vain", 75.09, kNone, kNone, 8, 1},
           {"tarmac", 78.73, kNone, kNone, 8, 1},
           {"when2com", 80.72, kNone, kNone, 1.32, 0.176}}};
}

}  // namespace

const std::vector<CaseInfo>& all_cases() {
  static const std::vector<CaseInfo> cases = {srms(), mrms(), mrmps(), shapes()};
  return cases;
}

const CaseInfo* find_case(const std::string& name) {
  for (const CaseInfo& c : all_cases())
    if (c.name == name) return &c;
  return nullptr;
}

const CaseInfo& case_info(const std::string& name) {
  if (const CaseInfo* c = find_case(name)) return *c;
  throw_error("case '{}' is not {}", name, case_names());
}

std::string case_names() {
  const std::vector<CaseInfo>& cases = all_cases();
  std::string names;
  for (size_t i = 0; i < cases.size(); ++i)
    names += (i == 0 ? "" : i + 1 == cases.size() ? " or " : ", ") + cases[i].name;
  return names;
}

}  // namespace mapsim
