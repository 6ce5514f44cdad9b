#pragma once
// Strict reading of YAML config and scene files: every key must be known, every value of the right
// type and in range, and every error names the file and the key path ("city.yaml: sun.intensity: ...").
#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mapsim/common/error.hpp"

namespace mapsim {

class ConfigMap {
 public:
  // `node` must be a mapping (or null, read as empty); `where` is "file" or "file: key.path".
  ConfigMap(const YAML::Node& node, std::string file, std::string key_path = "");
  static ConfigMap load_file(const std::filesystem::path& path);

  bool has(const std::string& key) const;

  // Reads `key` into `value` when present (keeping the default otherwise).
  template <typename T>
  void get(const std::string& key, T& value) {
    if (auto node = raw(key)) value = convert<T>(*node, key);
  }
  // As get(), then checks lo <= value <= hi.
  template <typename T>
  void get(const std::string& key, T& value, T lo, T hi) {
    get(key, value);
    if (has(key) && !(value >= lo && value <= hi))
      fail(key, fmt::format("{} is outside [{}, {}]", value, lo, hi));
  }
  template <typename T>
  T require(const std::string& key) {
    auto node = raw(key);
    if (!node) fail(key, "is required");
    return convert<T>(*node, key);
  }

  ConfigMap map(const std::string& key);  // a nested mapping (empty when absent)
  std::vector<ConfigMap> list_of_maps(const std::string& key);
  std::optional<YAML::Node> raw(const std::string& key);  // any value; marks the key as read

  // Throws for any key that was never read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  const std::string& file() const { return file_; }
  std::string where(const std::string& key) const;

 private:
  template <typename T>
  T convert(const YAML::Node& node, const std::string& key) const {
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, fmt::format("expected {}, got '{}'", type_name<T>(), YAML::Dump(node)));
    }
  }
  template <typename T>
  static const char* type_name();

  YAML::Node node_;
  std::string file_;
  std::string key_path_;
  std::set<std::string> read_;
};

}  // namespace mapsim
