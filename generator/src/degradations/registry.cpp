// The degradations by name (one table: a new degradation is one file plus one line here), the seeding,
// and the strict config reading of a degradation and of a mix.
#include <fmt/ranges.h>

#include <numeric>

#include "kernels.hpp"
#include "mapsim/generator/degradation.hpp"

namespace mapsim {

namespace {

struct Entry {
  const char* name;
  degradations::Kernel apply;
};

constexpr Entry kRegistry[] = {
    {"none", degradations::none},
    {"gaussian_noise", degradations::gaussian_noise},
    {"occlusion", degradations::occlusion},
    {"blur", degradations::blur},
    {"fog", degradations::fog},
    {"low_light", degradations::low_light},
    {"salt_and_pepper", degradations::salt_and_pepper},
    {"jpeg", degradations::jpeg},
    {"dead_sensor", degradations::dead_sensor},
};

const Entry* find(const std::string& name) {
  for (const Entry& e : kRegistry)
    if (name == e.name) return &e;
  return nullptr;
}

// Independent streams from one seed: the degradation's own draws, and the mix's choice.
enum Stream : uint32_t { kDegradeStream = 1, kMixStream = 2 };

std::mt19937_64 seeded_rng(uint64_t seed, Stream stream) {
  std::seed_seq sequence{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                         static_cast<uint32_t>(stream)};
  return std::mt19937_64(sequence);
}

}  // namespace

std::vector<std::string> degradation_names() {
  std::vector<std::string> names;
  for (const Entry& e : kRegistry) names.emplace_back(e.name);
  return names;
}

Image<Rgb8> degrade(const Image<Rgb8>& clean, const Image<float>& depth, const DegradationSpec& spec,
                    uint64_t seed) {
  const Entry* entry = find(spec.name);
  if (!entry)
    throw_error("degradation {}: unknown (known: {})", spec.name, fmt::join(degradation_names(), ", "));
  MAPSIM_CHECK(spec.severity >= 0 && spec.severity <= 1);
  Image<Rgb8> image = clean;
  if (spec.severity == 0 || image.empty()) return image;
  std::mt19937_64 rng = seeded_rng(seed, kDegradeStream);
  entry->apply(image, depth, spec.severity, rng);
  return image;
}

DegradationSpec parse_degradation(ConfigMap& map) {
  DegradationSpec spec;
  spec.name = map.require<std::string>("name");
  if (!find(spec.name))
    map.fail("name", fmt::format("unknown degradation '{}' (known: {})", spec.name,
                                 fmt::join(degradation_names(), ", ")));
  map.get("severity", spec.severity, 0.0, 1.0);
  map.finish();
  return spec;
}

const DegradationSpec& DegradationMix::pick(uint64_t seed) const {
  MAPSIM_CHECK(!options.empty());
  MAPSIM_CHECK_EQ(options.size(), weights.size());
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  MAPSIM_CHECK(total > 0);
  std::mt19937_64 rng = seeded_rng(seed, kMixStream);
  const double target = uniform_open01(rng) * total;
  double cumulative = 0;
  for (size_t i = 0; i < options.size(); ++i) {
    cumulative += weights[i];
    if (target < cumulative) return options[i];
  }
  // Rounding can leave `target` just above the last sum: that belongs to the last option of weight > 0.
  size_t last = options.size() - 1;
  while (weights[last] == 0) --last;
  return options[last];
}

DegradationMix parse_degradation_mix(ConfigMap& map) {
  DegradationMix mix;
  for (ConfigMap& option : map.list_of_maps("options")) {
    double weight = 1.0;
    option.get("weight", weight, 0.0, 1e9);
    mix.weights.push_back(weight);
    mix.options.push_back(parse_degradation(option));
  }
  map.finish();  // first, so that a misspelt `options` is reported as such
  if (mix.options.empty()) map.fail("options", "needs at least one degradation");
  if (std::accumulate(mix.weights.begin(), mix.weights.end(), 0.0) <= 0)
    map.fail("options", "all weights are 0");
  return mix;
}

}  // namespace mapsim
