#pragma once
// Hand-made run folders for the report's tests: results.json, config.yaml and selections.json as
// mapsim bench writes them (docs/benchmark.md), with figures chosen so that every cell is known.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace mapsim::report::fixtures {

namespace fs = std::filesystem;
using nlohmann::json;

// One segmentation method's entry; null where a figure does not apply.
json segmentation_method(json noisy, json normal, json avg, json links, json mbpf, json when2com = nullptr,
                         json grouping = nullptr);

// An MRMS run of AllNorm, OccDeg, CatAll and When2com at Q = 8, K = 32 (the paper's figures, so the
// expected cells read like its table).
json mrms_results();

// Writes dir/results.json (and dir/config.yaml when `config_yaml` is not empty).
void write_run(const fs::path& dir, const json& results, const std::string& config_yaml = "");

// A resolved config.yaml as mapsim bench writes it, with the given Q, K and seed.
std::string config_yaml(int query_size, int key_size, int iterations = 4, int seed = 1337);

// Writes dir/<method>/selections.json with one frame of three agents, agent 1 degraded and linked to
// agent 2, images "rgb/<agent>.png" relative to the dataset.
void write_selections(const fs::path& dir, const std::string& method, bool with_attention = true);

// Three small PNGs at dataset/rgb/<agent>.png, the images write_selections names.
void write_dataset_images(const fs::path& dataset);

}  // namespace mapsim::report::fixtures
