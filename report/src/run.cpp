#include "mapsim/report/run.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"
#include "mapsim/common/json.hpp"

namespace mapsim::report {

namespace {

using nlohmann::json;

json parse_json(const fs::path& path) {
  try {
    return json::parse(read_text(path));
  } catch (const json::exception& e) {
    throw_error("{}: not valid JSON ({})", path.string(), e.what());
  }
}

// Typed reads of one object; every message names the file and the key path.
class Fields {
 public:
  Fields(const json& j, const fs::path& file, std::string where)
      : j_(j), file_(file), where_(std::move(where)) {
    if (!j_.is_object()) fail("", "expected an object");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    std::string at = where_;
    if (!key.empty()) at += (at.empty() ? "" : ".") + key;
    throw_error("{}: {}{}{}", file_.string(), at, at.empty() ? "" : ": ", what);
  }
  bool has(const char* key) const { return j_.contains(key) && !j_.at(key).is_null(); }
  const json& at(const char* key) const { return j_.at(key); }

  double number(const char* key) const {
    if (!has(key)) return kUnknown;
    if (!j_.at(key).is_number()) fail(key, "expected a number or null");
    return j_.at(key).get<double>();
  }
  long long integer(const char* key) const {
    if (!has(key)) return 0;
    if (!j_.at(key).is_number_integer()) fail(key, "expected an integer");
    return j_.at(key).get<long long>();
  }
  std::string text(const char* key, bool required) const {
    if (!has(key)) {
      if (required) fail(key, "is required");
      return "";
    }
    if (!j_.at(key).is_string()) fail(key, "expected a string");
    return j_.at(key).get<std::string>();
  }
  const json& array(const char* key, bool required) const {
    static const json kEmpty = json::array();
    if (!has(key)) {
      if (required) fail(key, "is required");
      return kEmpty;
    }
    if (!j_.at(key).is_array()) fail(key, "expected a list");
    return j_.at(key);
  }
  std::vector<double> numbers(const char* key) const {
    std::vector<double> v;
    for (const json& x : array(key, false)) {
      if (!x.is_null() && !x.is_number()) fail(key, "expected a list of numbers or nulls");
      v.push_back(x.is_number() ? x.get<double>() : kUnknown);
    }
    return v;
  }
  // An object of numbers (or nulls) by name; empty when absent.
  std::map<std::string, double> named_numbers(const char* key) const {
    std::map<std::string, double> v;
    if (!has(key)) return v;
    if (!j_.at(key).is_object()) fail(key, "expected an object of numbers by name");
    for (const auto& [name, x] : j_.at(key).items()) {
      if (!x.is_null() && !x.is_number()) fail(key + std::string(".") + name, "expected a number or null");
      v[name] = x.is_number() ? x.get<double>() : kUnknown;
    }
    return v;
  }
  std::vector<std::string> texts(const char* key, bool required) const {
    std::vector<std::string> v;
    for (const json& x : array(key, required)) {
      if (!x.is_string()) fail(key, "expected a list of strings");
      v.push_back(x.get<std::string>());
    }
    return v;
  }
  // An N x N matrix of numbers; empty when null and `nullable`.
  std::vector<std::vector<double>> matrix(const char* key, size_t n, bool nullable) const {
    std::vector<std::vector<double>> m;
    if (!has(key)) {
      if (!nullable) fail(key, "is required");
      return m;
    }
    const json& rows = array(key, true);
    if (rows.size() != n)
      fail(key, fmt::format("expected {} rows (one per agent), found {}", n, rows.size()));
    for (const json& row : rows) {
      if (!row.is_array() || row.size() != n) fail(key, fmt::format("expected rows of {} numbers", n));
      std::vector<double>& r = m.emplace_back();
      for (const json& x : row) {
        if (!x.is_number()) fail(key, "expected rows of numbers");
        r.push_back(x.get<double>());
      }
    }
    return m;
  }

 private:
  const json& j_;
  const fs::path& file_;
  std::string where_;
};

MethodFigures read_method(const std::string& name, const json& j, const fs::path& file) {
  const Fields f(j, file, "methods." + name);
  MethodFigures m;
  m.name = name;
  m.label = f.text("label", false);
  for (const auto& [key, field] : figure_fields()) m.*field = f.number(key);
  m.class_iou_noisy = f.numbers("class_iou_noisy");
  m.class_iou_normal = f.numbers("class_iou_normal");
  m.noisy_by_degradation = f.named_numbers("noisy_by_degradation");
  return m;
}

Selections read_selections(const fs::path& path) {
  const json j = parse_json(path);
  const Fields top(j, path, "");
  Selections s;
  s.path = path;
  s.agents = top.texts("agents", true);
  const size_t n = s.agents.size();
  if (n == 0) top.fail("agents", "is empty");
  const json& frames = top.array("frames", true);
  for (size_t k = 0; k < frames.size(); ++k) {
    const Fields f(frames[k], path, fmt::format("frames[{}]", k));
    SelectionFrame frame;
    frame.frame = f.has("frame")
                      ? (f.at("frame").is_string() ? f.at("frame").get<std::string>() : f.at("frame").dump())
                      : std::to_string(k);
    frame.images = f.texts("images", true);
    if (frame.images.size() != n) f.fail("images", fmt::format("expected {} paths (one per agent)", n));
    const json& degraded = f.array("degraded", true);
    if (degraded.size() != n) f.fail("degraded", fmt::format("expected {} flags (one per agent)", n));
    for (const json& d : degraded) {
      if (!d.is_boolean()) f.fail("degraded", "expected a list of true/false");
      frame.degraded.push_back(d.get<bool>());
    }
    const json& link = f.array("link", true);
    if (link.size() != n) f.fail("link", fmt::format("expected {} agent indices", n));
    for (const json& l : link) {
      if (!l.is_number_integer() || l.get<long long>() < 0 || l.get<long long>() >= static_cast<long long>(n))
        f.fail("link", fmt::format("expected agent indices in [0, {}]", n - 1));
      frame.link.push_back(l.get<int>());
    }
    frame.attention = f.matrix("attention", n, true);
    frame.kept = f.matrix("kept", n, false);
    s.frames.push_back(std::move(frame));
  }
  return s;
}

// config.yaml is a flat map of scalars (mapsim bench's resolved configuration).
void read_settings(const fs::path& path, std::map<std::string, std::string>& settings) {
  YAML::Node node;
  try {
    node = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw_error("{}: not valid YAML ({})", path.string(), e.msg);
  }
  if (!node.IsMap()) throw_error("{}: expected a mapping of settings", path.string());
  // Each case's own settings as "cases.<case>.<key>", under that name also where an older config.yaml
  // spelled it into the key ("srms_query_size").
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key == "cases" && kv.second.IsMap()) {
      for (const auto& c : kv.second) {
        if (!c.second.IsMap() && !c.second.IsNull())
          throw_error("{}: cases.{}: expected a mapping of settings", path.string(),
                      c.first.as<std::string>());
        for (const auto& e : c.second) {
          const std::string name = "cases." + c.first.as<std::string>() + "." + e.first.as<std::string>();
          if (!e.second.IsScalar()) throw_error("{}: {}: expected a single value", path.string(), name);
          settings[name] = e.second.as<std::string>();
        }
      }
      continue;
    }
    if (!kv.second.IsScalar()) throw_error("{}: {}: expected a single value", path.string(), key);
    const auto moved = std::find_if(std::begin(kMovedCaseKeys), std::end(kMovedCaseKeys),
                                    [&](const MovedCaseKey& m) { return key == m.old_key; });
    settings[moved == std::end(kMovedCaseKeys) ? key
                                               : fmt::format("cases.{}.{}", moved->case_name, moved->key)] =
        kv.second.as<std::string>();
  }
}

// A number written by YAML or by JSON as the same text ("0.125", "32").
std::string canonical(const std::string& value) {
  size_t used = 0;
  try {
    const double v = std::stod(value, &used);
    if (used == value.size()) return fmt::format("{:.10g}", v);
  } catch (const std::exception&) {
  }
  return value;
}

// Where a dataset's path leads (through symlinks), or the path itself where it leads nowhere.
fs::path resolved_dataset(const fs::path& dataset) {
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(dataset, ec);
  return ec ? dataset.lexically_normal() : resolved;
}

// Whether two runs are of one table but for their seeds and methods.
bool same_table(const BenchRun& a, const BenchRun& b) {
  if (a.case_name != b.case_name || resolved_dataset(a.dataset) != resolved_dataset(b.dataset) ||
      a.settings != b.settings || a.classes != b.classes)
    return false;
  return a.num_agents == 0 || b.num_agents == 0 || a.num_agents == b.num_agents;
}

// The mean of the known (not NaN) values; NaN when none is.
double mean_of(const std::vector<double>& values) {
  double sum = 0;
  int n = 0;
  for (double v : values)
    if (!std::isnan(v)) sum += v, ++n;
  return n > 0 ? sum / n : kUnknown;
}

// One method's figures over seeds: each the mean of the seeds that know it, per class and per kind too.
MethodFigures mean_figures(std::vector<MethodFigures> per_seed) {
  MethodFigures m = per_seed.front();
  const auto mean = [&](const std::function<double(const MethodFigures&)>& get) {
    std::vector<double> values;
    for (const MethodFigures& s : per_seed) values.push_back(get(s));
    return mean_of(values);
  };
  for (const auto& [key, field] : figure_fields())
    m.*field = mean([f = field](const MethodFigures& s) { return s.*f; });
  const auto at = [](const std::vector<double>& v, size_t c) { return c < v.size() ? v[c] : kUnknown; };
  for (std::vector<double> MethodFigures::*list :
       {&MethodFigures::class_iou_noisy, &MethodFigures::class_iou_normal}) {
    size_t n = 0;
    for (const MethodFigures& s : per_seed) n = std::max(n, (s.*list).size());
    (m.*list).assign(n, kUnknown);
    for (size_t c = 0; c < n; ++c)
      (m.*list)[c] = mean([&](const MethodFigures& s) { return at(s.*list, c); });
  }
  for (const MethodFigures& s : per_seed)
    for (const auto& [kind, v] : s.noisy_by_degradation)
      m.noisy_by_degradation[kind] = mean([&, k = kind](const MethodFigures& x) {
        const auto it = x.noisy_by_degradation.find(k);
        return it == x.noisy_by_degradation.end() ? kUnknown : it->second;
      });
  m.seeds = std::move(per_seed);
  return m;
}

// The runs of one table, one per seed, as one run of their means.
BenchRun average(std::vector<BenchRun> per_seed) {
  BenchRun run = per_seed.front();
  run.parts.clear();
  run.methods.clear();
  for (const BenchRun& s : per_seed) {
    run.parts.insert(run.parts.end(), s.parts.begin(), s.parts.end());
    if (run.num_agents == 0) run.num_agents = s.num_agents;
    for (const MethodFigures& m : s.methods)
      if (!run.method(m.name, m.variant)) run.methods.push_back(m);
  }
  for (MethodFigures& m : run.methods) {
    std::vector<MethodFigures> figures;
    for (const BenchRun& s : per_seed)
      if (const MethodFigures* f = s.method(m.name, m.variant)) figures.push_back(*f);
    m = mean_figures(std::move(figures));
  }
  run.seed_runs = std::move(per_seed);
  return run;
}

int agents_in_dataset(const fs::path& dataset) {
  const fs::path meta = dataset / "meta.json";
  std::error_code ec;
  if (dataset.empty() || !fs::is_regular_file(meta, ec)) return 0;
  const json j = json::parse(read_text(meta), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("agents") || !j["agents"].is_array()) return 0;
  return static_cast<int>(j["agents"].size());
}

}  // namespace

std::string method_key(const MethodFigures& m) { return m.reference() ? m.name + "@reference" : m.name; }

const std::vector<FigureField>& figure_fields() {
  static const std::vector<FigureField> kFields = {
      {"miou_noisy", &MethodFigures::miou_noisy},
      {"miou_normal", &MethodFigures::miou_normal},
      {"miou_avg", &MethodFigures::miou_avg},
      {"accuracy", &MethodFigures::accuracy},
      {"accuracy_normal", &MethodFigures::accuracy_normal},
      {"links", &MethodFigures::links},
      {"links_noisy", &MethodFigures::links_noisy},
      {"links_normal", &MethodFigures::links_normal},
      {"mbpf", &MethodFigures::mbpf},
      {"when2com_acc", &MethodFigures::when2com_acc},
      {"grouping_acc", &MethodFigures::grouping_acc},
      {"grouping_chance", &MethodFigures::grouping_chance},
      {"row_spread", &MethodFigures::row_spread},
      {"val_last_quarter_range", &MethodFigures::val_last_quarter_range},
      {"train_images_per_s", &MethodFigures::train_images_per_s},
      {"train_seconds", &MethodFigures::train_seconds},
      {"soft_noisy", &MethodFigures::soft_noisy},
      {"soft_normal", &MethodFigures::soft_normal},
      {"soft_links", &MethodFigures::soft_links},
      {"oracle_noisy", &MethodFigures::oracle_noisy},
      {"oracle_normal", &MethodFigures::oracle_normal},
      {"oracle_links", &MethodFigures::oracle_links}};
  return kFields;
}

const MethodFigures* BenchRun::method(const std::string& name, const std::string& of_variant) const {
  for (const MethodFigures& m : methods)
    if (m.name == name && m.variant == of_variant) return &m;
  return nullptr;
}

std::string BenchRun::label() const {
  if (parts.size() < 2) return dir.string();
  const auto folder = [](fs::path p) {  // "a/b/" names the folder "a/b"
    p = p.lexically_normal();
    return p.filename().empty() ? p.parent_path() : p;
  };
  const fs::path parent = folder(dir).parent_path();
  const bool side_by_side = std::all_of(parts.begin(), parts.end(),
                                        [&](const fs::path& p) { return folder(p).parent_path() == parent; });
  std::vector<std::string> names;
  for (const fs::path& p : parts) names.push_back(side_by_side ? folder(p).filename().string() : p.string());
  if (!side_by_side) return fmt::format("{}", fmt::join(names, ", "));
  return fmt::format("{}{{{}}}", parent.empty() ? "" : parent.string() + "/", fmt::join(names, ", "));
}

namespace {

// results.json's run-level fields and its methods.
void read_results_fields(BenchRun& run, const Fields& f, const fs::path& results) {
  run.case_name = f.text("case", true);
  if (!find_case(run.case_name)) f.fail("case", fmt::format("'{}' is not {}", run.case_name, case_names()));
  run.dataset = f.text("dataset", false);
  if (f.has("input_size")) {
    const json& size = f.array("input_size", true);
    if (size.size() != 2 || !fits_int(size[0]) || !fits_int(size[1]))
      f.fail("input_size", "expected [width, height]");
    run.input_width = size[0].get<int>();
    run.input_height = size[1].get<int>();
  }
  run.iterations = f.integer("iterations");
  run.query_size = f.integer("query_size");
  run.key_size = f.integer("key_size");
  run.output_stride = f.integer("output_stride");
  run.width = f.number("width");
  run.classes = f.texts("classes", false);
  if (f.has("variant")) run.variant = f.text("variant", true);
  if (f.has("test_split")) run.test_split = f.text("test_split", true);
  if (run.test_split != "test" && run.test_split != "val" && run.test_split != "train")
    f.fail("test_split", fmt::format("'{}' is not test, val or train", run.test_split));
  if (run.variant != "paper" && run.variant != "reference")
    f.fail("variant", fmt::format("'{}' is not paper or reference", run.variant));
  if (!f.has("methods") || !f.at("methods").is_object()) f.fail("methods", "expected an object of methods");
  for (const auto& [name, m] : f.at("methods").items()) {
    run.methods.push_back(read_method(name, m, results));
    run.methods.back().variant = run.variant;
  }
}

// The run's settings: config.yaml's, else what results.json says of them; and the figures an older
// results.json lacks, from config.yaml.
void read_run_settings(BenchRun& run, const fs::path& dir) {
  std::error_code ec;
  const fs::path config = dir / "config.yaml";
  if (fs::is_regular_file(config, ec)) read_settings(config, run.settings);
  const auto fill = [&](const char* key, bool known, const std::string& value) {
    if (known && !run.settings.count(key)) run.settings[key] = value;
  };
  fill("input_width", run.input_width > 0, std::to_string(run.input_width));
  fill("input_height", run.input_height > 0, std::to_string(run.input_height));
  fill("iterations", run.iterations > 0, std::to_string(run.iterations));
  fill("width", !std::isnan(run.width), fmt::format("{}", run.width));
  fill("output_stride", run.output_stride > 0, std::to_string(run.output_stride));
  fill("query_size", run.query_size > 0, std::to_string(run.query_size));
  fill("key_size", run.key_size > 0, std::to_string(run.key_size));
  for (auto& [key, value] : run.settings) value = canonical(value);
  // The seed and the variant tell runs of one table apart; they are not settings of it.
  if (const auto seed = run.settings.find("seed"); seed != run.settings.end()) run.seed = seed->second;
  run.settings.erase("seed");
  run.settings.erase("variant");
  // An older results.json without query_size/key_size: config.yaml knows them.
  const auto setting = [&](const char* key) -> long long {
    const auto it = run.settings.find(key);
    if (it == run.settings.end()) return 0;
    try {
      return std::stoll(it->second);
    } catch (const std::exception&) {
      throw_error("{}: {}: '{}' is not an integer", config.string(), key, it->second);
    }
  };
  if (run.query_size == 0) {
    const std::string own = "cases." + run.case_name + ".query_size";
    run.query_size = setting(run.settings.count(own) ? own.c_str() : "query_size");
  }
  if (run.key_size == 0) run.key_size = setting("key_size");
  if (run.output_stride == 0) run.output_stride = setting("output_stride");
}

}  // namespace

BenchRun load_run(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw_error("{}: no such run folder", dir.string());
  const fs::path results = dir / "results.json";
  if (!fs::is_regular_file(results, ec))
    throw_error("{}: no such file (not a finished mapsim bench run folder)", results.string());
  const json j = parse_json(results);
  BenchRun run;
  run.dir = dir;
  run.parts = {dir};
  read_results_fields(run, Fields(j, results, ""), results);
  read_run_settings(run, dir);
  for (const MethodFigures& m : run.methods) {
    const fs::path path = dir / m.name / "selections.json";
    if (fs::is_regular_file(path, ec)) run.selections.emplace(method_key(m), read_selections(path));
  }

  // N: from any selections.json, else the dataset's meta.json, else a fully connected method's links.
  for (const auto& [name, s] : run.selections) run.num_agents = static_cast<int>(s.agents.size());
  if (run.num_agents == 0) run.num_agents = agents_in_dataset(run.dataset);
  if (run.num_agents == 0)
    if (const MethodFigures* catall = run.method("catall"); catall && !std::isnan(catall->links))
      run.num_agents = static_cast<int>(std::lround(catall->links)) + 1;
  return run;
}

std::vector<BenchRun> merge_parts(std::vector<BenchRun> runs) {
  const auto one_table = [](const BenchRun& a, const BenchRun& b) {
    if (!same_table(a, b) || a.seed != b.seed) return false;
    for (const MethodFigures& m : b.methods)
      if (a.method(m.name, m.variant)) return false;
    return true;
  };
  std::vector<BenchRun> merged;
  for (BenchRun& run : runs) {
    const auto whole =
        std::find_if(merged.begin(), merged.end(), [&](const BenchRun& m) { return one_table(m, run); });
    if (whole == merged.end()) {
      merged.push_back(std::move(run));
      continue;
    }
    whole->parts.insert(whole->parts.end(), run.parts.begin(), run.parts.end());
    whole->methods.insert(whole->methods.end(), run.methods.begin(), run.methods.end());
    whole->selections.merge(run.selections);
    if (whole->num_agents == 0) whole->num_agents = run.num_agents;  // a part without CatAll may not know N
  }
  return merged;
}

void relative_to_report(std::vector<BenchRun>& runs, const fs::path& out) {
  const fs::path base = fs::absolute(out).lexically_normal();
  const auto relative = [&](fs::path& p) {
    if (!p.empty()) p = fs::absolute(p).lexically_normal().lexically_relative(base);
  };
  for (BenchRun& run : runs) {
    relative(run.dir);
    relative(run.dataset);
    for (fs::path& part : run.parts) relative(part);
    for (auto& [name, selections] : run.selections) relative(selections.path);
    relative_to_report(run.seed_runs, out);
  }
}

std::vector<BenchRun> average_seeds(std::vector<BenchRun> runs) {
  std::vector<std::vector<BenchRun>> groups;
  for (BenchRun& run : runs) {
    auto group = std::find_if(groups.begin(), groups.end(), [&](const std::vector<BenchRun>& g) {
      return same_table(g.front(), run) &&
             std::none_of(g.begin(), g.end(), [&](const BenchRun& r) { return r.seed == run.seed; });
    });
    if (group == groups.end()) group = groups.emplace(groups.end());
    group->push_back(std::move(run));
  }
  std::vector<BenchRun> averaged;
  for (std::vector<BenchRun>& g : groups) averaged.push_back(average(std::move(g)));
  return averaged;
}

double seed_spread(const MethodFigures& m, const std::function<double(const MethodFigures&)>& get) {
  std::vector<double> values;
  for (const MethodFigures& s : m.seeds)
    if (const double v = get(s); !std::isnan(v)) values.push_back(v);
  if (values.size() < 2) return kUnknown;
  const double mean = mean_of(values);
  double squares = 0;
  for (double v : values) squares += (v - mean) * (v - mean);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

}  // namespace mapsim::report
