#include "mapsim/common/config.hpp"

#include <fmt/ranges.h>

#include <array>
#include <cstdint>

namespace mapsim {

template <>
const char* ConfigMap::type_name<bool>() {
  return "true or false";
}
template <>
const char* ConfigMap::type_name<int>() {
  return "an integer";
}
template <>
const char* ConfigMap::type_name<int64_t>() {
  return "an integer";
}
template <>
const char* ConfigMap::type_name<uint64_t>() {
  return "a non-negative integer";
}
template <>
const char* ConfigMap::type_name<double>() {
  return "a number";
}
template <>
const char* ConfigMap::type_name<float>() {
  return "a number";
}
template <>
const char* ConfigMap::type_name<std::string>() {
  return "a string";
}
template <>
const char* ConfigMap::type_name<std::array<double, 3>>() {
  return "a list of 3 numbers";
}
template <>
const char* ConfigMap::type_name<std::vector<double>>() {
  return "a list of numbers";
}
template <>
const char* ConfigMap::type_name<std::vector<std::string>>() {
  return "a list of strings";
}

ConfigMap::ConfigMap(const YAML::Node& node, std::string file, std::string key_path)
    : node_(node), file_(std::move(file)), key_path_(std::move(key_path)) {
  if (!node_.IsNull() && !node_.IsMap())
    throw_error("{}: expected a mapping of keys to values",
                key_path_.empty() ? file_ : file_ + ": " + key_path_);
}

ConfigMap ConfigMap::load_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw_error("{}: no such file", path.string());
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw_error("{}: not valid YAML: {}", path.string(), e.what());
  }
  if (root.IsNull()) throw_error("{}: empty file", path.string());
  return ConfigMap(root, path.string());
}

std::string ConfigMap::where(const std::string& key) const {
  return fmt::format("{}: {}", file_, key_path_.empty() ? key : key_path_ + "." + key);
}

void ConfigMap::fail(const std::string& key, const std::string& what) const {
  throw_error("{}: {}", where(key), what);
}

bool ConfigMap::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

std::optional<YAML::Node> ConfigMap::raw(const std::string& key) {
  read_.insert(key);
  if (!has(key)) return std::nullopt;
  return node_[key];
}

ConfigMap ConfigMap::map(const std::string& key) {
  auto node = raw(key);
  const std::string path = key_path_.empty() ? key : key_path_ + "." + key;
  return ConfigMap(node ? *node : YAML::Node(), file_, path);
}

std::vector<ConfigMap> ConfigMap::list_of_maps(const std::string& key) {
  std::vector<ConfigMap> out;
  auto node = raw(key);
  if (!node) return out;
  if (!node->IsSequence()) fail(key, "expected a list");
  const std::string path = key_path_.empty() ? key : key_path_ + "." + key;
  for (size_t i = 0; i < node->size(); ++i)
    out.emplace_back((*node)[i], file_, fmt::format("{}[{}]", path, i));
  return out;
}

void ConfigMap::finish() const {
  if (!node_.IsMap()) return;
  std::vector<std::string> known(read_.begin(), read_.end());
  for (const auto& entry : node_) {
    // as<std::string>() would throw YAML's own exception for a list or mapping used as a key.
    if (entry.first.IsSequence() || entry.first.IsMap())
      throw_error("{}: line {}: a key must be a name, not a list or mapping",
                  key_path_.empty() ? file_ : file_ + ": " + key_path_, entry.first.Mark().line + 1);
    const auto key = entry.first.as<std::string>();
    if (!read_.contains(key)) fail(key, fmt::format("unknown key (known here: {})", fmt::join(known, ", ")));
  }
}

}  // namespace mapsim
