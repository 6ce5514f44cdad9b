#pragma once
// The reference (AirSim-MAP) semantic label set; ids are fixed (SPEC section 3).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "mapsim/common/image.hpp"

namespace mapsim {

enum class SemanticClass : uint8_t {
  kUnlabeled = 0,
  kPerson = 1,
  kSidewalk = 2,
  kRoad = 3,
  kSky = 4,
  kPole = 5,
  kBuilding = 6,
  kCar = 7,
  kBus = 8,
  kTruck = 9,
  kVegetation = 10,
};

constexpr int kNumClasses = 11;

constexpr std::array<std::string_view, kNumClasses> kClassNames = {"unlabeled", "person", "sidewalk",  "road",
                                                                   "sky",       "pole",   "building",  "car",
                                                                   "bus",       "truck",  "vegetation"};

constexpr std::array<Rgb8, kNumClasses> kClassPalette = {{{0, 0, 0},
                                                          {135, 169, 180},
                                                          {242, 107, 146},
                                                          {156, 198, 23},
                                                          {209, 247, 202},
                                                          {249, 79, 73},
                                                          {161, 171, 27},
                                                          {153, 108, 6},
                                                          {190, 225, 64},
                                                          {112, 105, 191},
                                                          {29, 26, 199}}};

constexpr uint8_t class_id(SemanticClass c) { return static_cast<uint8_t>(c); }

// The id of a class given by name ("car"), or nullopt.
std::optional<uint8_t> class_id_from_name(std::string_view name);

// Class ids coloured with kClassPalette; ids beyond the table are drawn white.
Image<Rgb8> colorize_labels(const Image<uint8_t>& labels);

}  // namespace mapsim
