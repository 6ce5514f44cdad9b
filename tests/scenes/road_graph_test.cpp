#include "mapsim/scenes/road_graph.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "mapsim/common/error.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

std::string parse_error(const std::string& json) {
  try {
    parse_road_graph(json, "g.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RoadGraph, ReferenceGraphHasTheReferenceEdgesRegionsAndSplits) {
  const RoadGraph graph = reference_road_graph();
  ASSERT_EQ(graph.edges.size(), 107u);
  EXPECT_EQ(graph.intersections().size(), 90u);
  std::map<std::string, int> regions, splits;
  for (const auto& e : graph.edges) ++regions[region_name(e.region)], ++splits[e.split];
  EXPECT_EQ(regions["skyscraper"], 54);
  EXPECT_EQ(regions["suburban"], 30);
  EXPECT_EQ(regions["shopping"], 23);
  EXPECT_EQ(splits["train"], 65);
  EXPECT_EQ(splits["val"], 21);
  EXPECT_EQ(splits["test"], 21);
  EXPECT_EQ(graph.edges[1].folder, "16_74__-86_78");
}

TEST(RoadGraph, DerivedRegionAndFolderReproduceTheReference) {
  // Strip everything but the endpoints: the reference rules must give back the shipped values.
  const RoadGraph reference = reference_road_graph();
  nlohmann::json bare = {{"edges", nlohmann::json::array()}};
  for (const auto& e : reference.edges)
    bare["edges"].push_back({{"from", {e.from.x(), e.from.y()}}, {"to", {e.to.x(), e.to.y()}}});
  const RoadGraph derived = parse_road_graph(bare.dump(), "bare");
  for (size_t i = 0; i < reference.edges.size(); ++i) {
    EXPECT_EQ(derived.edges[i].folder, reference.edges[i].folder) << i;
    EXPECT_EQ(derived.edges[i].region, reference.edges[i].region) << i;
    EXPECT_NEAR(derived.edges[i].length_m, reference.edges[i].length_m, 1e-3) << i;
  }
}

TEST(RoadGraph, NodeIndexFormReadsLikeCoordinates) {
  const RoadGraph graph = parse_road_graph(
      R"({"nodes": [[0, 0], [100, 0], [100, 50]], "edges": [{"from": 0, "to": 1}, {"from": 1, "to": 2}]})",
      "g");
  ASSERT_EQ(graph.edges.size(), 2u);
  EXPECT_EQ(graph.edges[1].from, Vec2d(100, 0));
  EXPECT_DOUBLE_EQ(graph.edges[1].length_m, 50.0);
  EXPECT_EQ(graph.edges_at(Vec2d(100, 0)).size(), 2u);
}

TEST(RoadGraph, GridGraphHasEveryStreet) {
  const RoadGraph grid = grid_road_graph(3, 4, 100.0);
  EXPECT_EQ(grid.edges.size(), 2u * 4 + 3u * 3);
  EXPECT_EQ(grid.intersections().size(), 12u);
}

TEST(RoadGraph, DanglingNodeIndexNamesTheEdge) {
  const auto message =
      parse_error(R"({"nodes": [[0, 0], [10, 0]], "edges": [{"from": 0, "to": 1}, {"from": 1, "to": 5}]})");
  EXPECT_NE(message.find("g.json: edges[1].to: node 5 does not exist (dangling edge"), std::string::npos)
      << message;
}

TEST(RoadGraph, ZeroLengthEdgeNamesTheEdge) {
  const auto message = parse_error(R"({"edges": [{"from": [3, 4], "to": [3, 4]}]})");
  EXPECT_NE(message.find("g.json: edges[0]: zero-length edge"), std::string::npos) << message;
}

TEST(RoadGraph, DuplicateEdgeIsAnError) {
  const auto message =
      parse_error(R"({"edges": [{"from": [0, 0], "to": [9, 0]}, {"from": [0, 0], "to": [9, 0]}]})");
  EXPECT_NE(message.find("edges[1]: duplicates an earlier edge"), std::string::npos) << message;
}

TEST(RoadGraph, UnknownKeyWrongRegionAndBadJsonAreErrors) {
  EXPECT_NE(parse_error(R"({"edges": [{"from": [0, 0], "to": [9, 0], "lanes": 2}]})")
                .find("edges[0].lanes: unknown key"),
            std::string::npos);
  EXPECT_NE(
      parse_error(R"({"edges": [{"from": [0, 0], "to": [9, 0], "region": "downtown"}]})").find("downtown"),
      std::string::npos);
  EXPECT_NE(
      parse_error(R"({"edges": [{"from": [0], "to": [9, 0]}]})").find("edges[0].from: expected a point"),
      std::string::npos);
  EXPECT_NE(parse_error("{not json").find("g.json: not valid JSON"), std::string::npos);
  EXPECT_NE(parse_error(R"({"edges": []})").find("no edges"), std::string::npos);
}

// Found by tests/fuzz/road_graph_fuzz: the folder name cast 3.3e123 to long long (UB under UBSan).
TEST(RoadGraph, HugeCoordinateGivesAFolderName) {
  const RoadGraph graph = parse_road_graph(R"({"edges": [{"from": [0, 0], "to": [1, 3.3e123]}]})", "g.json");
  ASSERT_EQ(graph.edges.size(), 1u);
  EXPECT_EQ(graph.edges[0].folder, "0_0__1_-3.3e+123");
}

TEST(RoadGraph, MissingFileIsNamed) {
  try {
    load_road_graph("/nonexistent/graph.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/graph.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace mapsim
