#pragma once
// The four cases of SPEC section 6 as data: what each one learns, how its files carry the communication
// truth, how the report tabulates it and what the paper published for it. generator/, benchmark/ and
// report/ tell the cases apart only through this description, so a new case is one more entry here.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace mapsim {

enum class Task { kSegmentation, kClassification };

// How a dataset names the agent holding the view a degraded agent needs (docs/dataset-format.md).
enum class LinkRule {
  kListed,       // the agent's own `link` (MRMS: the clean copy's holder; 3D shapes: its first clean mate)
  kTargetLabel,  // the frame's SRMS label names the normal agent holding the target's view
  kBestOverlap,  // a degraded agent's geometric best supporter (`best_supporter`), else its `link`
};

// The report's table of a case, in the report's order: the paper's tables 1 and 2 put the multi-agent
// segmentation cases side by side, table 3 is the 3D shapes, SRMS has the target's own.
enum class CaseTable { kSegmentation, kClassification, kTarget };

// One row of the paper's figures (SPEC section 11): percentages as printed, MB per agent per frame, links
// per agent (3D shapes: as a fraction of full connectivity); NaN where the paper gives none.
struct PaperRow {
  const char* method;
  double noisy, normal, avg, mbpf, links;
};

inline constexpr double kNoFigure = std::numeric_limits<double>::quiet_NaN();

struct CaseInfo {
  std::string name;   // as configs, meta.json and results.json spell it: "mrms"
  std::string title;  // as the paper and the report name it: "MRMS", "3D shapes"
  Task task;
  // The AirSim-MAP camera folders in agent order (the roots do not list them); empty for 3D shapes,
  // whose meta.json lists its agents.
  std::vector<std::string> cameras;
  std::string label_file;  // the AirSim-MAP communication label file of the roots; empty for 3D shapes
  LinkRule link;
  bool target_only;    // only agent 0, the target, is supervised and scored (SRMS)
  int64_t query_size;  // the paper's query size Q where the case has its own (SRMS: 8), else 0
  CaseTable table;
  std::vector<std::string> row_order;  // the methods in the paper's row order of its tables
  std::vector<PaperRow> paper;         // the paper's figures
};

// Every case, in SPEC order: srms, mrms, mrmps, shapes.
const std::vector<CaseInfo>& all_cases();
// Throws mapsim::Error listing the cases for an unknown name.
const CaseInfo& case_info(const std::string& name);
const CaseInfo* find_case(const std::string& name);  // null for an unknown name
std::string case_names();                            // "srms, mrms, mrmps or shapes"

// A per-case setting that an older config spelled into its name ("srms_query_size"), now the `key` of
// the config's `cases.<case>` section; the benchmark rejects the old name, the report still reads it.
struct MovedCaseKey {
  const char* old_key;
  const char* case_name;
  const char* key;
};
inline constexpr MovedCaseKey kMovedCaseKeys[] = {
    {"shapes_input_size", "shapes", "input_size"},       {"shapes_iterations", "shapes", "iterations"},
    {"shapes_output_stride", "shapes", "output_stride"}, {"mrms_iterations", "mrms", "iterations"},
    {"srms_query_size", "srms", "query_size"},           {"srms_self_warmup", "srms", "self_warmup"}};

}  // namespace mapsim
