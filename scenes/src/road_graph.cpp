#include "mapsim/scenes/road_graph.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"

namespace mapsim {

extern const char* const kReferenceRoadGraphJson;  // generated from scenes/data/ at build time

namespace {

// The reference's region rule, on the graph's own coordinates (it reproduces all 107 given regions).
Region reference_region(const Vec2d& from, const Vec2d& to) {
  if (from.x() <= -400 || to.x() < -400) return Region::kSuburban;
  if (from.y() >= 300 || to.y() >= 300) return Region::kShopping;
  return Region::kSkyscraper;
}

// Whole numbers print without a decimal point; from 2^53 on every double is whole and may not fit a long
// long.
std::string number(double v) {
  return v == std::round(v) && std::abs(v) < 0x1p53 ? fmt::format("{}", static_cast<long long>(v))
                                                    : fmt::format("{}", v);
}

std::string reference_folder(const Vec2d& from, const Vec2d& to) {
  return fmt::format("{}_{}__{}_{}", number(from.x()), number(-from.y()), number(to.x()), number(-to.y()));
}

// Without a given split: every fifth edge by index is val, the next test (about 60/20/20). A choice:
// the reference's own split is shipped with its graph.
std::string derived_split(int index) {
  const int k = index % 5;
  return k == 3 ? "val" : k == 4 ? "test" : "train";
}

Region parse_region(const std::string& name, const std::string& where) {
  if (name == "skyscraper") return Region::kSkyscraper;
  if (name == "shopping") return Region::kShopping;
  if (name == "suburban") return Region::kSuburban;
  throw_error("{}: region '{}' is not skyscraper, shopping or suburban", where, name);
}

Vec2d parse_point(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    throw_error("{}: expected a point [x, y]", where);
  const Vec2d p(j[0].get<double>(), j[1].get<double>());
  if (!p.allFinite()) throw_error("{}: coordinates must be finite", where);
  return p;
}

}  // namespace

const char* region_name(Region region) {
  switch (region) {
    case Region::kSkyscraper:
      return "skyscraper";
    case Region::kShopping:
      return "shopping";
    case Region::kSuburban:
      return "suburban";
  }
  return "?";
}

std::vector<Vec2d> RoadGraph::intersections() const {
  std::vector<Vec2d> points;
  const auto add = [&](const Vec2d& p) {
    for (const auto& q : points)
      if ((q - p).norm() < 0.01) return;
    points.push_back(p);
  };
  for (const auto& e : edges) add(e.from), add(e.to);
  return points;
}

std::vector<int> RoadGraph::edges_at(const Vec2d& p) const {
  std::vector<int> out;
  for (const auto& e : edges)
    if ((e.from - p).norm() < 0.01 || (e.to - p).norm() < 0.01) out.push_back(e.index);
  return out;
}

namespace {

using EdgeSet = std::set<std::pair<std::pair<double, double>, std::pair<double, double>>>;

// Edge i of a graph file (`where` names it in errors); endpoints are points or indices into `nodes`;
// one that repeats an edge of `seen` is refused, else added to it.
RoadEdge parse_edge(const nlohmann::json& j, size_t i, const std::vector<Vec2d>& nodes,
                    const std::string& where, EdgeSet& seen) {
  static const std::set<std::string> kKnown = {"index",  "from",   "to",   "length_m",
                                               "region", "folder", "split"};
  if (!j.is_object()) throw_error("{}: expected an object", where);
  for (const auto& [key, value] : j.items())
    if (!kKnown.contains(key)) throw_error("{}.{}: unknown key", where, key);
  const auto endpoint = [&](const char* key) {
    if (!j.contains(key)) throw_error("{}.{}: is required", where, key);
    if (j[key].is_number_integer()) {
      const auto id = j[key].get<long long>();
      if (id < 0 || id >= static_cast<long long>(nodes.size()))
        throw_error("{}.{}: node {} does not exist (dangling edge; {} nodes)", where, key, id, nodes.size());
      return nodes[static_cast<size_t>(id)];
    }
    return parse_point(j[key], where + "." + key);
  };
  RoadEdge e;
  e.index = static_cast<int>(i);
  e.from = endpoint("from");
  e.to = endpoint("to");
  e.length_m = (e.to - e.from).norm();
  if (e.length_m < 0.5) throw_error("{}: zero-length edge ({} m)", where, e.length_m);
  if (!seen.insert({{e.from.x(), e.from.y()}, {e.to.x(), e.to.y()}}).second)
    throw_error("{}: duplicates an earlier edge", where);
  try {
    e.region = j.contains("region") ? parse_region(j["region"].get<std::string>(), where + ".region")
                                    : reference_region(e.from, e.to);
    e.folder = j.contains("folder") ? j["folder"].get<std::string>() : reference_folder(e.from, e.to);
    e.split = j.contains("split") ? j["split"].get<std::string>() : derived_split(e.index);
  } catch (const nlohmann::json::exception& ex) {
    throw_error("{}: {}", where, ex.what());
  }
  if (e.split != "train" && e.split != "val" && e.split != "test")
    throw_error("{}.split: '{}' is not train, val or test", where, e.split);
  if (e.folder.empty() || e.folder.find('/') != std::string::npos)
    throw_error("{}.folder: '{}' is not a folder name", where, e.folder);
  return e;
}

}  // namespace

RoadGraph parse_road_graph(const std::string& text, const std::string& source) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw_error("{}: not valid JSON: {}", source, e.what());
  }
  if (!root.is_object() || !root.contains("edges") || !root["edges"].is_array())
    throw_error("{}: expected an object with an \"edges\" list", source);
  std::vector<Vec2d> nodes;
  if (root.contains("nodes")) {
    if (!root["nodes"].is_array()) throw_error("{}: nodes: expected a list of [x, y]", source);
    for (size_t i = 0; i < root["nodes"].size(); ++i)
      nodes.push_back(parse_point(root["nodes"][i], fmt::format("{}: nodes[{}]", source, i)));
  }
  RoadGraph graph;
  EdgeSet seen;
  const auto& edges = root["edges"];
  if (edges.empty()) throw_error("{}: edges: the graph has no edges", source);
  for (size_t i = 0; i < edges.size(); ++i)
    graph.edges.push_back(parse_edge(edges[i], i, nodes, fmt::format("{}: edges[{}]", source, i), seen));
  return graph;
}

RoadGraph load_road_graph(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw_error("{}: no such file", path.string());
  return parse_road_graph(read_text(path), path.string());
}

RoadGraph reference_road_graph() { return parse_road_graph(kReferenceRoadGraphJson, "reference road graph"); }

RoadGraph grid_road_graph(int nx, int ny, double spacing, Region region) {
  if (nx < 2 || ny < 2 || nx * ny > 10000)
    throw_error("grid graph: {} x {} intersections is outside 2..100 x 2..100", nx, ny);
  if (!(spacing >= 20.0 && spacing <= 2000.0))
    throw_error("grid graph: spacing {} m is outside [20, 2000]", spacing);
  RoadGraph graph;
  const Vec2d origin(-0.5 * (nx - 1) * spacing, -0.5 * (ny - 1) * spacing);
  const auto node = [&](int i, int j) { return Vec2d(origin.x() + i * spacing, origin.y() + j * spacing); };
  const auto add = [&](const Vec2d& a, const Vec2d& b) {
    RoadEdge e;
    e.index = static_cast<int>(graph.edges.size());
    e.from = a;
    e.to = b;
    e.length_m = (b - a).norm();
    e.region = region;
    e.folder = reference_folder(a, b);
    e.split = derived_split(e.index);
    graph.edges.push_back(e);
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) add(node(i, j), node(i + 1, j));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j + 1 < ny; ++j) add(node(i, j), node(i, j + 1));
  return graph;
}

}  // namespace mapsim
