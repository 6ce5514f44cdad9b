#pragma once
// A picture of one frame's learned communication graph, after the paper's figures 1 and 5: the agents'
// images in a row (a red border on degraded agents), an arrow from each supporting agent j to agent i
// whose thickness and colour strength follow the kept weight, labelled with the attention weight m_ij,
// and beside it the N x N matrix M as a heatmap with its numbers (kept entries outlined).
#include <cstdint>
#include <string>
#include <vector>

#include "mapsim/report/run.hpp"

namespace mapsim::report {

struct GraphFigure {
  std::vector<uint8_t> png;
  bool images_read = false;  // false: the matrix only (the dataset's images could not be read)
  std::string missing;       // the first image that could not be read, relative to the dataset
};

// `frame.attention` must not be empty. Images are read from `dataset` / frame.images[i].
GraphFigure draw_graph_figure(const SelectionFrame& frame, const std::vector<std::string>& agents,
                              const fs::path& dataset, const std::string& title);

}  // namespace mapsim::report
