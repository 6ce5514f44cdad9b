#pragma once
// Image degradations of SPEC section 7, picked by name: each corrupts a copy of a clean sRGB image
// (the clean one is always kept), with a severity in [0, 1] (0 = unchanged, 1 = the strength of the
// reference or of the documented default) and a seed. Depth is planar, in metres, +inf = sky.
//
// Reproducibility: the random numbers come from std::mt19937_64 (whose sequence the C++ standard fixes)
// seeded through std::seed_seq (also fixed) from the seed and a stream number; normals are made by
// Box-Muller from its bits and integers by rejection, never by the <random> distributions, whose
// output differs between standard libraries. So the bytes depend on the seed only: not on thread
// counts, and across platforms only through the last bits of libm's log/sin/cos/exp/pow.
#include <cstdint>
#include <string>
#include <vector>

#include "mapsim/common/config.hpp"
#include "mapsim/common/image.hpp"

namespace mapsim {

struct DegradationSpec {
  std::string name;       // one of degradation_names()
  double severity = 1.0;  // in [0, 1]
};

// Returns `clean` degraded by `spec`, deterministically for a given `seed`. `depth` must have the image's
// size for "fog" and may be empty for the others.
Image<Rgb8> degrade(const Image<Rgb8>& clean, const Image<float>& depth, const DegradationSpec& spec,
                    uint64_t seed);

std::vector<std::string> degradation_names();

// Reads `name` and `severity` (default 1) from `map`, then rejects any other key. Throws mapsim::Error
// naming the file and key for an unknown name (listing the known ones) or a severity outside [0, 1].
DegradationSpec parse_degradation(ConfigMap& map);

// One of several degradations per image, with probability proportional to its weight (e.g. half the
// images clean, a quarter noisy, a quarter occluded).
struct DegradationMix {
  std::vector<DegradationSpec> options;
  std::vector<double> weights;  // one per option, >= 0, not all 0

  // The option used for the image of `seed`; drawn from a stream of its own, so the choice does not
  // correlate with the noise that degrade() draws from the same seed.
  const DegradationSpec& pick(uint64_t seed) const;
};

// Reads `options`: a list of mappings {name, severity, weight (default 1)}. Errors name file and key.
DegradationMix parse_degradation_mix(ConfigMap& map);

}  // namespace mapsim
