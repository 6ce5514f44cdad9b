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

  std::string case_name;

  // "airsim-<case>-data": the clean AirSim-MAP compatible root.
  std::string airsim_root() const { return "airsim-" + case_name + "-data"; }
  // <root>/<modality>/async_rotate_fog_000_clear/<edge>/<camera>/<frame>.<ext>
  std::string airsim_file(const std::string& modality, const std::string& edge, const std::string& camera,
                          const std::string& frame, const std::string& ext) const;
  // "<root>/scene/async_rotate_fog_000_clear": the prefix of a label line's path.
  std::string label_prefix() const;
  // native/<edge>/<camera>/<frame>_<name>
  static std::string native_file(const std::string& edge, const std::string& camera, const std::string& frame,
                                 const std::string& name);
  // .mapsim/units/<unit>.json: present once every file of the unit is in place.
  static std::string unit_record(size_t unit);
  static std::string frame_id(int frame);  // 6 digits
};

}  // namespace mapsim
