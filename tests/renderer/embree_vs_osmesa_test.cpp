// The Embree ray caster against the independent OSMesa rasterizer on the grid city: both must see the
// same classes, instances and depths at (almost) every pixel.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mapsim/renderer/render.hpp"
#include "mapsim/scenes/grid_city.hpp"

namespace mapsim {
namespace {

struct Agreement {
  double classes = 0;             // fraction of pixels with the same class
  double instances = 0;           // fraction of pixels with the same instance
  double median_depth_error = 0;  // median |embree - osmesa| / osmesa over pixels that both hit
  double both_hit = 0;            // fraction of pixels that both hit
};

Agreement compare(const RenderOutput& embree, const RenderOutput& osmesa) {
  const size_t pixels = osmesa.labels.size();
  size_t same_class = 0, same_instance = 0;
  std::vector<double> depth_errors;
  for (size_t i = 0; i < pixels; ++i) {
    same_class += embree.labels.data()[i] == osmesa.labels.data()[i];
    same_instance += embree.instances.data()[i] == osmesa.instances.data()[i];
    const float a = embree.depth_planar.data()[i], b = osmesa.depth_planar.data()[i];
    if (std::isfinite(a) && std::isfinite(b)) depth_errors.push_back(std::abs(a - b) / b);
  }
  Agreement agreement;
  agreement.classes = static_cast<double>(same_class) / pixels;
  agreement.instances = static_cast<double>(same_instance) / pixels;
  agreement.both_hit = static_cast<double>(depth_errors.size()) / pixels;
  if (!depth_errors.empty()) {
    const auto middle = depth_errors.begin() + static_cast<std::ptrdiff_t>(depth_errors.size() / 2);
    std::nth_element(depth_errors.begin(), middle, depth_errors.end());
    agreement.median_depth_error = *middle;
  }
  return agreement;
}

// The default grid city, built once for every test here.
const Scene& city() {
  static const Scene scene = [] {
    Scene s;
    add_grid_city(s, GridCityOptions{});
    return s;
  }();
  return scene;
}

// Renders the city from `eye` towards `target` with both backends and records the figures.
Agreement render_and_compare(const Vec3d& eye, const Vec3d& target) {
  const Camera camera{Intrinsics::from_hfov(256, 256, 90.0), look_at(eye, target)};
  RenderOptions options;
  options.shading = false;
  const RenderOutput embree = make_renderer("embree", city())->render(camera, options);
  const RenderOutput osmesa = make_renderer("osmesa", city())->render(camera, options);
  const Agreement agreement = compare(embree, osmesa);
  testing::Test::RecordProperty("class_agreement", fmt::format("{:.6f}", agreement.classes));
  testing::Test::RecordProperty("instance_agreement", fmt::format("{:.6f}", agreement.instances));
  testing::Test::RecordProperty("median_relative_depth_difference",
                                fmt::format("{:.3g}", agreement.median_depth_error));
  fmt::print(
      "class agreement {:.6f}, instance agreement {:.6f}, median relative depth difference {:.3g} over "
      "{:.3f} "
      "of the pixels\n",
      agreement.classes, agreement.instances, agreement.median_depth_error, agreement.both_hit);
  return agreement;
}

TEST(EmbreeVsOsmesa, CityHasEnoughTrianglesForTheComparison) { EXPECT_GE(city().triangle_count(), 10000u); }

TEST(EmbreeVsOsmesa, DroneViewAgreesOnClassesInstancesAndDepth) {
  const Agreement agreement = render_and_compare({-40, -60, 45}, {10, 10, 0});
  EXPECT_GT(agreement.both_hit, 0.5);
  EXPECT_GE(agreement.classes, 0.999);  // measured 1.0; a half-pixel shift gives 0.991
  EXPECT_GE(agreement.instances, 0.998);
  EXPECT_LE(agreement.median_depth_error, 0.001);
}

TEST(EmbreeVsOsmesa, StreetViewAgreesOnClassesInstancesAndDepth) {
  // Eye height on the east-west street south of the middle row of blocks, looking down the street.
  const Agreement agreement = render_and_compare({-100, -38, 1.7}, {100, -35, 2.0});
  EXPECT_GT(agreement.both_hit, 0.3);
  EXPECT_GE(agreement.classes, 0.999);  // measured 1.0; a half-pixel shift gives 0.991
  EXPECT_GE(agreement.instances, 0.998);
  EXPECT_LE(agreement.median_depth_error, 0.001);
}

}  // namespace
}  // namespace mapsim
