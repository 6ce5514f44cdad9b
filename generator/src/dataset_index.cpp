#include "mapsim/generator/dataset_index.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/common/json.hpp"

namespace mapsim {

namespace {

using nlohmann::json;

constexpr const char* kWeather = "async_rotate_fog_000_clear";

// An SRMS frame's label: -1 (the target needs no help) or which normal agent, 0-based, holds its view.
void check_srms_label(int label, const DatasetIndex& index, const char* key, const fs::path& file,
                      size_t line) {
  if (label < -1 || label > index.num_agents() - 2)
    throw_error("{}:{}: {} {} outside -1..{} (-1, or the normal agent holding the copy)", file.string(), line,
                key, label, index.num_agents() - 2);
}

json parse_json(const std::string& text, const fs::path& file, size_t line) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    if (line > 0) throw_error("{}:{}: not valid JSON ({})", file.string(), line, e.what());
    throw_error("{}: not valid JSON ({})", file.string(), e.what());
  }
}

template <typename T>
T field(const json& j, const char* key, const fs::path& file, size_t line) {
  if (!j.is_object() || !j.contains(key)) throw_error("{}:{}: missing key '{}'", file.string(), line, key);
  const json& value = j.at(key);
  if constexpr (std::is_same_v<T, int>)
    if (!fits_int(value)) throw_error("{}:{}: key '{}' is not a 32-bit integer", file.string(), line, key);
  try {
    return value.get<T>();
  } catch (const json::exception&) {
    throw_error("{}:{}: key '{}' has the wrong type", file.string(), line, key);
  }
}

// An optional key: `fallback` when absent, an error naming the key when of the wrong type.
template <typename T>
T field_or(const json& j, const char* key, T fallback, const fs::path& file, size_t line) {
  return j.is_object() && j.contains(key) ? field<T>(j, key, file, line) : fallback;
}

// The error_code overloads: a name the system refuses (too long, say) is a missing file, not an exception.
bool is_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

fs::path existing(const fs::path& path, const fs::path& listed_in, size_t line) {
  if (!is_file(path))
    throw_error("{}:{}: names {}, which does not exist", listed_in.string(), line, path.string());
  return path;
}

// frames.jsonl paths are relative to the dataset ("airsim-mrms-noise-data/...", "views/..."); one that
// is not there is looked for under `default_root`, as a dataset written by another tool may name them.
fs::path resolve(const fs::path& dataset, const std::string& default_root, const std::string& relative) {
  const fs::path direct = dataset / relative;
  if (is_file(direct)) return direct;
  const fs::path in_root = dataset / default_root / relative;
  return is_file(in_root) ? in_root : direct;
}

// The supporters a single link names: the linked agent, unless the agent links to itself.
std::vector<int> supporters_of_link(int link, int agent) {
  return link == agent ? std::vector<int>{} : std::vector<int>{link};
}

// meta.json: the case, its agents, classes and image size.
DatasetIndex read_native_meta(const fs::path& dir) {
  DatasetIndex index;
  index.root = dir;
  const fs::path meta_path = dir / "meta.json";
  const json meta = parse_json(read_text(meta_path), meta_path, 0);
  index.case_name = field<std::string>(meta, "case", meta_path, 1);
  const CaseInfo* info = find_case(index.case_name);
  if (!info) throw_error("{}: case '{}' is not {}", meta_path.string(), index.case_name, case_names());
  index.task = info->task;
  for (const json& a : field<json>(meta, "agents", meta_path, 1))
    index.agent_names.push_back(field<std::string>(a, "name", meta_path, 1));
  // Class ids index the logits; a dataset may list only the classes it uses (a ci shapes set names 6 of
  // ModelNet40's 40 by their ModelNet40 ids), so the largest id sets the count.
  const json classes = field<json>(meta, "classes", meta_path, 1);
  index.num_classes = static_cast<int>(classes.size());
  constexpr int kMaxClassId = 65535;  // ids size the logits, so an absurd one is an error, not an allocation
  for (const json& c : classes) {
    if (!c.is_object() || !c.contains("id")) continue;
    const int id = field<int>(c, "id", meta_path, 1);
    if (id < 0 || id > kMaxClassId)
      throw_error("{}: classes: id {} outside 0..{}", meta_path.string(), id, kMaxClassId);
    index.num_classes = std::max(index.num_classes, id + 1);
  }
  const json size = field<json>(meta, "image_size", meta_path, 1);
  index.width = field<int>(size, "width", meta_path, 1);
  index.height = field<int>(size, "height", meta_path, 1);
  if (index.agent_names.empty() || index.num_classes < 2)
    throw_error("{}: needs at least one agent and two classes", meta_path.string());
  return index;
}

// Where a frames.jsonl line is, for its error messages and the files it names.
struct FramesLine {
  const DatasetIndex& index;
  const fs::path& file;
  size_t line;
  int srms_label;                // the frame's SRMS label, -1 elsewhere
  const std::vector<int>& best;  // the frame's best_supporter list (older MRMPS files), may be empty
};

// Agent a's files and communication truth from its entry `aj` of a frames.jsonl line.
AgentFiles read_native_agent(const FramesLine& at, const json& aj, int a) {
  const DatasetIndex& index = at.index;
  const bool shapes = index.task == Task::kClassification;
  const std::string clean_root = "airsim-" + index.case_name + "-data";
  const std::string noise_root = "airsim-" + index.case_name + "-noise-data";
  const auto path = [&](const json& holder, const char* key, const std::string& root) {
    return existing(resolve(index.root, root, field<std::string>(holder, key, at.file, at.line)), at.file,
                    at.line);
  };
  AgentFiles files;
  files.clean_rgb = path(aj, "rgb", clean_root);
  if (!shapes) files.clean_labels = path(aj, "segmentation", clean_root);
  if (aj.contains("noise")) {
    const json& noise = aj.at("noise");
    files.noisy_rgb = path(noise, "rgb", noise_root);
    if (!shapes) files.noisy_labels = path(noise, "segmentation", noise_root);
  } else {  // a dataset without the degraded root: the noisy experiment sees the clean data
    files.noisy_rgb = files.clean_rgb;
    files.noisy_labels = files.clean_labels;
  }
  files.degraded = field_or(aj, "degraded", false, at.file, at.line);
  if (files.degraded && aj.contains("degradation"))
    files.degradation = field<std::string>(aj.at("degradation"), "name", at.file, at.line);
  files.link = field_or(aj, "link", a, at.file, at.line);
  const LinkRule rule = index.info().link;
  if (rule == LinkRule::kTargetLabel) files.link = a == 0 && at.srms_label >= 0 ? at.srms_label + 1 : a;
  if (rule == LinkRule::kBestOverlap && files.degraded) {  // per agent, or per frame in older files
    if (aj.contains("best_supporter"))
      files.link = field<int>(aj, "best_supporter", at.file, at.line);
    else if (a < static_cast<int>(at.best.size()))
      files.link = at.best[static_cast<size_t>(a)];
  }
  if (shapes) files.class_id = field<int>(aj, "class_id", at.file, at.line);
  if (files.link < 0 || files.link >= index.num_agents())
    throw_error("{}:{}: agent {} links to {}, outside 0..{}", at.file.string(), at.line, a, files.link,
                index.num_agents() - 1);
  files.supporters = field_or(aj, "supporters", supporters_of_link(files.link, a), at.file, at.line);
  for (int s : files.supporters)
    if (s < 0 || s >= index.num_agents() || s == a)
      throw_error("{}:{}: agent {} lists supporter {}, not another agent of 0..{}", at.file.string(), at.line,
                  a, s, index.num_agents() - 1);
  if (shapes && (files.class_id < 0 || files.class_id >= index.num_classes))
    throw_error("{}:{}: class_id {} outside 0..{}", at.file.string(), at.line, files.class_id,
                index.num_classes - 1);
  return files;
}

DatasetIndex read_native(const fs::path& dir) {
  DatasetIndex index = read_native_meta(dir);
  const fs::path frames_path = dir / "frames.jsonl";
  std::istringstream lines(read_text(frames_path));
  std::string text;
  size_t line = 0;
  while (std::getline(lines, text)) {
    ++line;
    if (text.empty()) continue;
    const json j = parse_json(text, frames_path, line);
    FrameFiles frame;
    frame.index = field<int>(j, "index", frames_path, line);
    frame.split = field<std::string>(j, "split", frames_path, line);
    const json agents = field<json>(j, "agents", frames_path, line);
    if (!agents.is_array()) throw_error("{}:{}: key 'agents' is not a list", frames_path.string(), line);
    if (static_cast<int>(agents.size()) != index.num_agents())
      throw_error("{}:{}: {} agents, meta.json lists {}", frames_path.string(), line, agents.size(),
                  index.num_agents());
    const int srms_label = field_or(j, "srms_label", -1, frames_path, line);
    if (index.info().link == LinkRule::kTargetLabel)
      check_srms_label(srms_label, index, "srms_label", frames_path, line);
    const std::vector<int> best = field_or(j, "best_supporter", std::vector<int>{}, frames_path, line);
    const FramesLine at{index, frames_path, line, srms_label, best};
    for (int a = 0; a < index.num_agents(); ++a)
      frame.agents.push_back(read_native_agent(at, agents[static_cast<size_t>(a)], a));
    index.frames.push_back(std::move(frame));
  }
  if (index.frames.empty()) throw_error("{}: no frames", frames_path.string());
  return index;
}

// "(0, 1, 0)" -> {0, 1, 0}
std::vector<int> parse_tuple(const std::string& text, const fs::path& file, size_t line) {
  if (text.size() < 2 || text.front() != '(' || text.back() != ')')
    throw_error("{}:{}: expected '(n, ...)', got '{}'", file.string(), line, text);
  std::vector<int> values;
  std::istringstream in(text.substr(1, text.size() - 2));
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      values.push_back(std::stoi(item));
    } catch (const std::exception&) {
      throw_error("{}:{}: '{}' is not an integer", file.string(), line, item);
    }
  }
  return values;
}

struct EdgeFrame {
  std::string edge, frame;
};

// One label line's edge and frame: the path's last three components are edge/camera/frame.
EdgeFrame edge_and_frame(const std::string& path, const fs::path& file, size_t line) {
  const fs::path p(path);
  if (!p.has_parent_path() || !p.parent_path().has_parent_path())
    throw_error("{}:{}: path '{}' has no edge/camera/frame", file.string(), line, path);
  return {p.parent_path().parent_path().filename().string(), p.filename().replace_extension().string()};
}

// One line of a reference label file: who is degraded, who links to whom, and the frame's path.
struct LabelLine {
  std::vector<int> noisy, links;
  std::string path;
};

LabelLine parse_label_line(const std::string& text, const DatasetIndex& index, const fs::path& gt,
                           size_t line) {
  LabelLine l{std::vector<int>(index.agent_names.size(), 0), std::vector<int>(index.agent_names.size())};
  for (size_t a = 0; a < l.links.size(); ++a) l.links[a] = static_cast<int>(a);
  if (index.info().link == LinkRule::kTargetLabel) {
    std::istringstream in(text);
    int unit = 0, label = 0;
    if (!(in >> unit >> label >> l.path))
      throw_error("{}:{}: expected '<index> <label> <path>'", gt.string(), line);
    check_srms_label(label, index, "label", gt, line);
    l.noisy[0] = label >= 0;
    l.links[0] = label >= 0 ? label + 1 : 0;
    return l;
  }
  const size_t close1 = text.find(')'), open2 = text.find('(', close1), close2 = text.find(')', open2);
  if (close1 == std::string::npos || open2 == std::string::npos || close2 == std::string::npos)
    throw_error("{}:{}: expected '(n_1, ...) (l_1, ...) <path>'", gt.string(), line);
  l.noisy = parse_tuple(text.substr(0, close1 + 1), gt, line);
  l.links = parse_tuple(text.substr(open2, close2 - open2 + 1), gt, line);
  std::istringstream rest(text.substr(close2 + 1));
  rest >> l.path;
  if (l.noisy.size() != index.agent_names.size() || l.links.size() != index.agent_names.size())
    throw_error("{}:{}: expected {} agents per tuple", gt.string(), line, index.agent_names.size());
  return l;
}

// The roots carry no split: whole edges, in name order, go 70% / 15% / 15% to train / val / test.
void split_by_edge(DatasetIndex& index, const std::vector<std::string>& frame_edges) {
  const std::set<std::string> edges(frame_edges.begin(), frame_edges.end());
  const std::vector<std::string> ordered(edges.begin(), edges.end());
  const size_t e = ordered.size();
  const size_t val_start = std::max<size_t>(1, e * 70 / 100),
               test_start = std::max(val_start + (e > 2), e * 85 / 100);
  for (size_t f = 0; f < index.frames.size(); ++f) {
    const size_t k = static_cast<size_t>(std::lower_bound(ordered.begin(), ordered.end(), frame_edges[f]) -
                                         ordered.begin());
    index.frames[f].split = k < val_start ? "train" : k < test_start ? "val" : "test";
  }
}

DatasetIndex read_airsim(const fs::path& dir) {
  DatasetIndex index;
  index.root = dir;
  for (const CaseInfo& c : all_cases())
    if (!c.cameras.empty() && fs::is_directory(dir / ("airsim-" + c.name + "-data"))) {
      index.case_name = c.name;
      index.agent_names = c.cameras;
      break;
    }
  if (index.case_name.empty())
    throw_error("{}: neither meta.json nor an airsim-<srms|mrms|mrmps>-data folder", dir.string());
  const fs::path clean = dir / ("airsim-" + index.case_name + "-data");
  fs::path noise = dir / ("airsim-" + index.case_name + "-noise-data");
  if (!fs::is_directory(noise)) noise = clean;
  const fs::path gt = noise / index.info().label_file;
  std::istringstream lines(read_text(gt));
  std::string text;
  size_t line = 0;
  std::vector<std::string> frame_edges;
  while (std::getline(lines, text)) {
    ++line;
    if (text.empty()) continue;
    const LabelLine l = parse_label_line(text, index, gt, line);
    const EdgeFrame at = edge_and_frame(l.path, gt, line);
    FrameFiles frame;
    frame.index = static_cast<int>(index.frames.size());
    for (size_t a = 0; a < index.agent_names.size(); ++a) {
      const auto file = [&](const fs::path& root, const char* modality) {
        return existing(root / modality / kWeather / at.edge / index.agent_names[a] / (at.frame + ".png"), gt,
                        line);
      };
      AgentFiles files;
      files.clean_rgb = file(clean, "scene");
      files.clean_labels = file(clean, "segmentation_decoded");
      files.noisy_rgb = file(noise, "scene");
      files.noisy_labels = file(noise, "segmentation_decoded");
      files.degraded = l.noisy[a] != 0;
      files.link = l.links[a];
      if (files.link < 0 || files.link >= index.num_agents())
        throw_error("{}:{}: link {} outside 0..{}", gt.string(), line, files.link, index.num_agents() - 1);
      files.supporters = supporters_of_link(files.link, static_cast<int>(a));
      frame.agents.push_back(std::move(files));
    }
    frame_edges.push_back(at.edge);
    index.frames.push_back(std::move(frame));
  }
  if (index.frames.empty()) throw_error("{}: no frames", gt.string());
  split_by_edge(index, frame_edges);
  const Image<Rgb8> first = read_png_rgb(index.frames[0].agents[0].clean_rgb);
  index.width = first.width();
  index.height = first.height();
  return index;
}

}  // namespace

std::vector<size_t> DatasetIndex::split_frames(const std::string& split) const {
  std::vector<size_t> out;
  for (size_t f = 0; f < frames.size(); ++f)
    if (frames[f].split == split) out.push_back(f);
  return out;
}

std::vector<bool> DatasetIndex::scored_agents() const {
  std::vector<bool> scored(agent_names.size(), !info().target_only);
  scored[0] = true;
  return scored;
}

DatasetIndex read_dataset(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw_error("{}: no such dataset folder", dir.string());
  return fs::exists(dir / "meta.json") ? read_native(dir) : read_airsim(dir);
}

}  // namespace mapsim
