#pragma once
// Tiny datasets written by the tests themselves, in the native format (docs/dataset-format.md) with
// both AirSim-MAP roots: every agent sees one flat-coloured class (plus noise), so a few training steps
// can learn it; degraded agents hold pure noise, their clean copy sits at their supporter.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mapsim::bench::test {

struct FixtureOptions {
  std::string case_name = "mrms";  // mrms | srms | shapes
  int frames = 20;                 // split 3:1:1 into train, val, test
  int size = 32;                   // image width and height, pixels
  int classes_used = 4;            // ids 1..classes_used appear
  uint64_t seed = 1;
  std::vector<std::string> degradations = {"gaussian_noise",
                                           "occlusion"};  // named in turn, frame by degraded frame
};

void write_fixture(const std::filesystem::path& dir, const FixtureOptions& options = {});

}  // namespace mapsim::bench::test
