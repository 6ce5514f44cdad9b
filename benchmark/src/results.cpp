// The run's result files: results.json (one entry per method), results.csv and results.md.
#include "results.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "mapsim/benchmark/bench.hpp"
#include "mapsim/benchmark/method.hpp"
#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/common/labels.hpp"

namespace mapsim::bench {

namespace {

using nlohmann::json;

// NaN (a figure that does not apply) is written as null and read back as NaN.
json number(double v) { return std::isnan(v) ? json(nullptr) : json(v); }
double number(const json& j, const char* key) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : std::nan("");
}
json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}
std::vector<double> numbers(const json& j, const char* key) {
  std::vector<double> v;
  if (!j.contains(key) || !j.at(key).is_array()) return v;
  for (const json& x : j.at(key)) v.push_back(x.is_number() ? x.get<double>() : std::nan(""));
  return v;
}

json to_json(const MethodResult& r, bool segmentation) {
  json j = {{"links", number(r.links)},
            {"links_noisy", number(r.links_noisy)},
            {"links_normal", number(r.links_normal)},
            {"mbpf", number(r.mbpf)},
            {"when2com_acc", number(r.when2com_acc)},
            {"grouping_acc", number(r.grouping_acc)},
            {"grouping_chance", number(r.grouping_chance)},
            {"row_spread", number(r.row_spread)},
            {"val_last_quarter_range", number(r.val_last_quarter_range)},
            {"first_loss", number(r.first_loss)},
            {"last_loss", number(r.last_loss)},
            {"train_images_per_s", number(r.train_images_per_s)},
            {"train_seconds", number(r.train_seconds)},
            {"best_step", r.best_step},
            {"trained_as", r.trained_as}};
  json val = json::array();
  for (const auto& [step, score] : r.val_scores) val.push_back({step, number(score)});
  j["val_scores"] = val;
  json kinds = json::object();
  for (const auto& [kind, v] : r.noisy_by_degradation) kinds[kind] = number(v);
  j["noisy_by_degradation"] = kinds;
  for (const auto& [name, d] : {std::pair{"soft", &r.soft}, std::pair{"oracle", &r.oracle}}) {
    j[fmt::format("{}_noisy", name)] = number(d->noisy);
    j[fmt::format("{}_normal", name)] = number(d->normal);
    j[fmt::format("{}_links", name)] = number(d->links);
  }
  if (segmentation) {
    j["miou_noisy"] = number(r.miou_noisy);
    j["miou_normal"] = number(r.miou_normal);
    j["miou_avg"] = number(r.miou_avg);
    j["class_iou_noisy"] = numbers(r.class_iou_noisy);
    j["class_iou_normal"] = numbers(r.class_iou_normal);
  } else {
    j["accuracy"] = number(r.accuracy);
    j["accuracy_normal"] = number(r.accuracy_normal);
  }
  return j;
}

std::string percent(double v) { return std::isnan(v) ? "-" : fmt::format("{:.2f}", 100 * v); }
std::string plain(double v, int digits) { return std::isnan(v) ? "-" : fmt::format("{:.{}f}", v, digits); }

}  // namespace

void write_method_result(const fs::path& path, const MethodResult& r) {
  // Every field, so that a resumed run reads back whichever applies.
  json j = to_json(r, true);
  j["accuracy"] = number(r.accuracy);
  j["accuracy_normal"] = number(r.accuracy_normal);
  j["method"] = r.method;
  write_text_atomic(path, j.dump(2) + "\n");
}

MethodResult read_method_result(const fs::path& path) {
  json j;
  try {
    j = json::parse(read_text(path));
  } catch (const json::exception& e) {
    throw_error("{}: not valid JSON ({}); delete it to run the method again", path.string(), e.what());
  }
  MethodResult r;
  r.method = j.value("method", "");
  r.miou_noisy = number(j, "miou_noisy");
  r.miou_normal = number(j, "miou_normal");
  r.miou_avg = number(j, "miou_avg");
  r.class_iou_noisy = numbers(j, "class_iou_noisy");
  r.class_iou_normal = numbers(j, "class_iou_normal");
  r.accuracy = number(j, "accuracy");
  r.accuracy_normal = number(j, "accuracy_normal");
  r.links = number(j, "links");
  r.links_noisy = number(j, "links_noisy");
  r.links_normal = number(j, "links_normal");
  r.mbpf = number(j, "mbpf");
  r.when2com_acc = number(j, "when2com_acc");
  r.grouping_acc = number(j, "grouping_acc");
  r.grouping_chance = number(j, "grouping_chance");
  r.row_spread = number(j, "row_spread");
  r.val_last_quarter_range = number(j, "val_last_quarter_range");
  if (j.contains("val_scores") && j.at("val_scores").is_array())
    for (const json& v : j.at("val_scores"))
      if (v.is_array() && v.size() == 2 && v[0].is_number_integer())
        r.val_scores.emplace_back(v[0].get<int64_t>(), v[1].is_number() ? v[1].get<double>() : std::nan(""));
  r.first_loss = number(j, "first_loss");
  r.last_loss = number(j, "last_loss");
  r.train_images_per_s = number(j, "train_images_per_s");
  r.train_seconds = number(j, "train_seconds");
  r.best_step = j.value("best_step", int64_t{0});
  r.trained_as = j.value("trained_as", std::string());
  if (j.contains("noisy_by_degradation") && j.at("noisy_by_degradation").is_object())
    for (const auto& [kind, v] : j.at("noisy_by_degradation").items())
      r.noisy_by_degradation[kind] = v.is_number() ? v.get<double>() : std::nan("");
  r.soft = {number(j, "soft_noisy"), number(j, "soft_normal"), number(j, "soft_links")};
  r.oracle = {number(j, "oracle_noisy"), number(j, "oracle_normal"), number(j, "oracle_links")};
  return r;
}

std::string results_markdown(const DatasetIndex& index, const BenchConfig& config,
                             const std::vector<MethodResult>& results) {
  const bool segmentation = index.task == Task::kSegmentation;
  std::string md =
      fmt::format("## {} ({} agents, {} on the {} split)\n\n", index.case_name, index.num_agents(),
                  segmentation ? "mIoU, %" : "accuracy, %", config.test_split);
  if (segmentation) {
    md += "| Model | Bandwidth (MBpf / # of links) | Noisy | Normal | Avg. | WhenToCom | Grouping |\n";
    md += "|---|---|---|---|---|---|---|\n";
    for (const MethodResult& r : results)
      md += fmt::format("| {} | {} / {} | {} | {} | {} | {} | {} |\n", r.method, plain(r.mbpf, 3),
                        plain(r.links, 2), percent(r.miou_noisy), percent(r.miou_normal), percent(r.miou_avg),
                        percent(r.when2com_acc), percent(r.grouping_acc));
  } else {
    // The paper's table 3 gives links as a fraction of full connectivity.
    md += "| Model | Bandwidth (links / MBpf) | Degraded | Normal |\n|---|---|---|---|\n";
    for (const MethodResult& r : results)
      md += fmt::format("| {} | {} / {} | {} | {} |\n", r.method,
                        plain(r.links / static_cast<double>(index.num_agents() - 1), 3), plain(r.mbpf, 3),
                        percent(r.accuracy), percent(r.accuracy_normal));
  }
  return md;
}

void write_results(const fs::path& dir, const DatasetIndex& index, const BenchConfig& run_config,
                   const std::vector<MethodResult>& results) {
  const BenchConfig config = for_case(run_config, index);
  const bool segmentation = index.task == Task::kSegmentation;
  json methods = json::object();
  for (const MethodResult& r : results) {
    methods[r.method] = to_json(r, segmentation);
    methods[r.method]["label"] = find_method(r.method).label;
  }
  json all = {{"case", index.case_name},
              {"dataset", fs::absolute(index.root).lexically_normal().string()},
              {"input_size", {config.input_width, config.input_height}},
              {"iterations", config.iterations},
              {"backbone", config.backbone},
              {"width", config.width},
              {"output_stride", config.output_stride},
              {"key_query_stride", resolved_key_query_stride(config)},
              {"key_query_width", resolved_key_query_width(config)},
              {"variant", config.variant},
              {"test_split", config.test_split},
              {"query_size", config.query_size},
              {"key_size", config.key_size},
              {"seed", config.seed},
              {"methods", methods}};
  if (segmentation) all["classes"] = kClassNames;  // the order of every class_iou list
  write_text_atomic(dir / kResultsJson, all.dump(2) + "\n");

  std::string csv =
      segmentation
          ? "method,miou_noisy,miou_normal,miou_avg,links,mbpf,when2com_acc,grouping_acc,train_images_per_s\n"
          : "method,accuracy,accuracy_normal,links,mbpf,train_images_per_s\n";
  const auto cell = [](double v) { return std::isnan(v) ? std::string() : fmt::format("{:.6g}", v); };
  for (const MethodResult& r : results) {
    if (segmentation)
      csv += fmt::format("{},{},{},{},{},{},{},{},{}\n", r.method, cell(r.miou_noisy), cell(r.miou_normal),
                         cell(r.miou_avg), cell(r.links), cell(r.mbpf), cell(r.when2com_acc),
                         cell(r.grouping_acc), cell(r.train_images_per_s));
    else
      csv += fmt::format("{},{},{},{},{},{}\n", r.method, cell(r.accuracy), cell(r.accuracy_normal),
                         cell(r.links), cell(r.mbpf), cell(r.train_images_per_s));
  }
  write_text_atomic(dir / kResultsCsv, csv);
  write_text_atomic(dir / kResultsMd, results_markdown(index, config, results));
}

}  // namespace mapsim::bench
