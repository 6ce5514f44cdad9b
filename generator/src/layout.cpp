#include "layout.hpp"

#include <fmt/format.h>

namespace mapsim {

std::string DatasetLayout::airsim_root(Root root) const {
  return fmt::format("airsim-{}-{}data", case_name, root == Root::kNoise ? "noise-" : "");
}

std::string DatasetLayout::airsim_file(const std::string& modality, const std::string& edge,
                                       const std::string& camera, const std::string& frame,
                                       const std::string& ext, Root root) const {
  return fmt::format("{}/{}/{}/{}/{}/{}.{}", airsim_root(root), modality, kWeather, edge, camera, frame, ext);
}

std::string DatasetLayout::label_prefix(Root root) const {
  return fmt::format("{}/scene/{}", airsim_root(root), kWeather);
}

std::string DatasetLayout::native_file(const std::string& edge, const std::string& camera,
                                       const std::string& frame, const std::string& name) {
  return fmt::format("native/{}/{}/{}_{}", edge, camera, frame, name);
}

std::string DatasetLayout::unit_record(size_t unit) { return fmt::format(".mapsim/units/{:08}.json", unit); }

std::string DatasetLayout::frame_id(int frame) { return fmt::format("{:06}", frame); }

}  // namespace mapsim
