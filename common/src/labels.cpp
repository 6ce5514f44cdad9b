#include "mapsim/common/labels.hpp"

namespace mapsim {

std::optional<uint8_t> class_id_from_name(std::string_view name) {
  for (int id = 0; id < kNumClasses; ++id)
    if (kClassNames[id] == name) return static_cast<uint8_t>(id);
  return std::nullopt;
}

Image<Rgb8> colorize_labels(const Image<uint8_t>& labels) {
  Image<Rgb8> out(labels.width(), labels.height());
  for (size_t i = 0; i < labels.size(); ++i) {
    const uint8_t id = labels.data()[i];
    out.data()[i] = id < kNumClasses ? kClassPalette[id] : Rgb8{255, 255, 255};
  }
  return out;
}

}  // namespace mapsim
