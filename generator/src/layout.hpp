#pragma once
// Where every file of a dataset lives (docs/dataset-format.md), relative to the dataset folder.
#include <cstddef>
#include <filesystem>
#include <string>

namespace mapsim {

struct DatasetLayout {
  static constexpr const char* kWeather = "async_rotate_fog_000_clear";
  static constexpr const char* kMeta = "meta.json";
  static constexpr const char* kFrames = "frames.jsonl";

  // The two AirSim-MAP compatible roots: every agent's own clean view, and what each holds when some
  // are degraded (SPEC section 8).
  enum class Root { kClean, kNoise };

  std::string case_name;

  // "airsim-<case>-data" or "airsim-<case>-noise-data".
  std::string airsim_root(Root root = Root::kClean) const;
  // <root>/<modality>/async_rotate_fog_000_clear/<edge>/<camera>/<frame>.<ext>
  std::string airsim_file(const std::string& modality, const std::string& edge, const std::string& camera,
                          const std::string& frame, const std::string& ext, Root root = Root::kClean) const;
  // "<root>/scene/async_rotate_fog_000_clear": the prefix of a label line's path.
  std::string label_prefix(Root root = Root::kClean) const;
  // native/<edge>/<camera>/<frame>_<name>
  static std::string native_file(const std::string& edge, const std::string& camera, const std::string& frame,
                                 const std::string& name);
  // .mapsim/units/<unit>.json: present once every file of the unit is in place.
  static std::string unit_record(size_t unit);
  static std::string frame_id(int frame);  // 6 digits
};

}  // namespace mapsim
