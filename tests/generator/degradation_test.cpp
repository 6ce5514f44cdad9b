// The degradations of SPEC section 7, each measured against the definition in its source file.
#include "mapsim/generator/degradation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "mapsim/common/error.hpp"
#include "test_support.hpp"

namespace mapsim {
namespace {

using test::error_of;

constexpr float kSky = std::numeric_limits<float>::infinity();

Image<Rgb8> grey(int width, int height, uint8_t level) {
  return Image<Rgb8>(width, height, Rgb8{level, level, level});
}

// Gradients and waves a few pixels long, like a render's detail (finer stripes would be lost to JPEG's
// chroma subsampling at any quality); no pixel is black.
Image<Rgb8> textured(int width, int height) {
  Image<Rgb8> image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image(x, y) =
          Rgb8{static_cast<uint8_t>(20 + (x * 200) / width), static_cast<uint8_t>(20 + (y * 200) / height),
               static_cast<uint8_t>(std::lround(100 + 80 * std::sin(x / 5.0) * std::cos(y / 7.0)))};
  return image;
}

Image<Rgb8> apply(const Image<Rgb8>& clean, const std::string& name, double severity, uint64_t seed = 7) {
  return degrade(clean, Image<float>(clean.width(), clean.height(), 10.0f), {name, severity}, seed);
}

double psnr(const Image<Rgb8>& a, const Image<Rgb8>& b) {
  double squared = 0;
  for (size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) squared += std::pow(a.data()[i][c] - b.data()[i][c], 2);
  return 10 * std::log10(255.0 * 255.0 / (squared / (3.0 * a.size())));
}

double channel_variance(const Image<Rgb8>& image, int c) {
  double sum = 0, sum2 = 0;
  for (const Rgb8& p : image.pixels()) {
    sum += p[c];
    sum2 += p[c] * p[c];
  }
  const double mean = sum / image.size();
  return sum2 / image.size() - mean * mean;
}

ConfigMap yaml(const std::string& text) { return ConfigMap(YAML::Load(text), "case.yaml", "degradation"); }

TEST(Degradation, GaussianNoiseHasItsSigmaInTheNormalisedDomain) {
  // At severity 0.05 sigma is 0.04 (10 levels): a mid-grey image never clamps, so the std of
  // (out - in) / 255 is sigma, plus 8-bit rounding (1 / (255 sqrt 12) = 0.0011, negligible in quadrature).
  const Image<Rgb8> clean = grey(256, 256, 128);
  const Image<Rgb8> noisy = apply(clean, "gaussian_noise", 0.05);
  double sum = 0, sum2 = 0;
  for (const Rgb8& p : noisy.pixels())
    for (int c = 0; c < 3; ++c) {
      const double d = (p[c] - 128) / 255.0;
      sum += d;
      sum2 += d * d;
    }
  const double n = 3.0 * noisy.size();
  EXPECT_NEAR(sum / n, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 0.04, 0.04 * 0.02);
}

TEST(Degradation, GaussianNoiseAtSeverityOneClampsAsSigmaPointEightPredicts) {
  // sigma 0.8 is 204 levels: about half the pixels clamp, so the std of the output is not sigma. What is
  // true: out = 0 exactly when 128 + 255 n < 0.5, and out = 255 when 128 + 255 n >= 254.5, so each clamped
  // fraction p gives sigma = distance / (-Phi^-1(p)); both estimates must be 0.8 within 2%.
  const Image<Rgb8> noisy = apply(grey(256, 256, 128), "gaussian_noise", 1.0);
  double zeros = 0, whites = 0;
  for (const Rgb8& p : noisy.pixels())
    for (int c = 0; c < 3; ++c) {
      zeros += p[c] == 0;
      whites += p[c] == 255;
    }
  const auto sigma_from_tail = [](double fraction, double distance) {
    double lo = 1e-3, hi = 10;  // P(n > distance) for n ~ N(0, sigma) grows with sigma
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(distance / (mid * std::sqrt(2.0))) < fraction ? lo : hi) = mid;
    }
    return lo;
  };
  const double n = 3.0 * noisy.size();
  EXPECT_NEAR(sigma_from_tail(zeros / n, 127.5 / 255), 0.8, 0.8 * 0.02);
  EXPECT_NEAR(sigma_from_tail(whites / n, 126.5 / 255), 0.8, 0.8 * 0.02);
}

TEST(Degradation, OcclusionBlacksOutExactlyTheRowsFromAFifthDown) {
  for (int height : {256, 101}) {
    const Image<Rgb8> clean = textured(64, height);
    const Image<Rgb8> occluded = apply(clean, "occlusion", 1.0);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < 64; ++x) {
        const Rgb8 expected = y >= height / 5 ? Rgb8{0, 0, 0} : clean(x, y);
        ASSERT_EQ(occluded(x, y), expected) << "row " << y << " of " << height;
      }
  }
}

TEST(Degradation, OcclusionAtHalfSeverityBlacksOutHalfTheBand) {
  const Image<Rgb8> occluded = apply(textured(8, 256), "occlusion", 0.5);
  const int first_black = 256 - static_cast<int>(std::lround(0.5 * (256 - 256 / 5)));  // 154
  EXPECT_NE(occluded(0, first_black - 1), (Rgb8{0, 0, 0}));
  EXPECT_EQ(occluded(0, first_black), (Rgb8{0, 0, 0}));
}

TEST(Degradation, FogIsTheFogColourAtTheSkyUnchangedAtZeroDepthAndMonotoneBetween) {
  constexpr int kWidth = 40;
  const Image<Rgb8> clean(kWidth, 1, Rgb8{30, 90, 250});
  Image<float> depth(kWidth, 1);
  for (int x = 0; x < kWidth; ++x) depth(x, 0) = 10.0f * static_cast<float>(x);
  depth(kWidth - 1, 0) = kSky;
  const Image<Rgb8> fogged = degrade(clean, depth, {"fog", 1.0}, 1);
  EXPECT_EQ(fogged(0, 0), clean(0, 0));
  EXPECT_EQ(fogged(kWidth - 1, 0), (Rgb8{200, 200, 200}));  // the fog colour of fog.cpp
  for (int x = 1; x < kWidth; ++x) {
    EXPECT_GE(fogged(x, 0)[0], fogged(x - 1, 0)[0]) << x;  // R, G below the fog's 200 rise towards it
    EXPECT_GE(fogged(x, 0)[1], fogged(x - 1, 0)[1]) << x;
    EXPECT_LE(fogged(x, 0)[2], fogged(x - 1, 0)[2]) << x;  // B above it falls
  }
  EXPECT_GT(fogged(10, 0)[0], clean(0, 0)[0]);  // 100 m, the visibility at severity 1: clearly changed
}

TEST(Degradation, BlurKeepsAUniformImageAndSmoothsACheckerboard) {
  const Image<Rgb8> uniform(64, 48, Rgb8{77, 140, 201});
  EXPECT_EQ(apply(uniform, "blur", 1.0), uniform);

  Image<Rgb8> checker(256, 256);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x)
      checker(x, y) = ((x / 4 + y / 4) % 2) ? Rgb8{220, 220, 220} : Rgb8{30, 30, 30};
  const Image<Rgb8> blurred = apply(checker, "blur", 0.5);
  EXPECT_LT(channel_variance(blurred, 0), 0.25 * channel_variance(checker, 0));
}

TEST(Degradation, SaltAndPepperChangesItsFractionOfPixels) {
  const Image<Rgb8> clean = grey(512, 512, 128);
  const Image<Rgb8> noisy = apply(clean, "salt_and_pepper", 0.5);
  size_t salt = 0, pepper = 0, other_changes = 0;
  for (const Rgb8& p : noisy.pixels()) {
    salt += p == Rgb8{255, 255, 255};
    pepper += p == Rgb8{0, 0, 0};
    other_changes += p != Rgb8{128, 128, 128} && p != Rgb8{255, 255, 255} && p != Rgb8{0, 0, 0};
  }
  EXPECT_EQ(other_changes, 0u);
  EXPECT_EQ(salt + pepper,
            static_cast<size_t>(std::llround(0.2 * 0.5 * clean.size())));  // exact by definition
  EXPECT_NEAR(static_cast<double>(salt) / (salt + pepper), 0.5, 0.02);
}

TEST(Degradation, JpegLosesMoreAsSeverityRises) {
  const Image<Rgb8> clean = textured(128, 128);
  double previous = std::numeric_limits<double>::infinity();
  for (double severity : {0.1, 0.4, 0.7, 1.0}) {
    const double p = psnr(clean, apply(clean, "jpeg", severity));
    EXPECT_LT(p, previous) << severity;
    previous = p;
  }
  EXPECT_GT(psnr(clean, apply(clean, "jpeg", 0.1)), 30.0);
}

TEST(Degradation, DeadSensorKillsItsFractionOfRowsInOneBand) {
  const Image<Rgb8> clean = textured(64, 100);  // no black pixel
  for (uint64_t seed : {1, 2, 3}) {
    const Image<Rgb8> dead = apply(clean, "dead_sensor", 0.3, seed);
    int first = -1, dead_rows = 0;
    for (int y = 0; y < 100; ++y) {
      int black = 0;
      for (int x = 0; x < 64; ++x) black += dead(x, y) == Rgb8{0, 0, 0};
      ASSERT_TRUE(black == 0 || black == 64) << "row " << y;
      if (black == 64) {
        if (first < 0) first = y;
        EXPECT_EQ(y, first + dead_rows) << "the dead rows are one band";
        ++dead_rows;
      }
    }
    EXPECT_EQ(dead_rows, 30);
  }
  EXPECT_EQ(apply(clean, "dead_sensor", 1.0), Image<Rgb8>(64, 100, Rgb8{0, 0, 0}));
}

TEST(Degradation, LowLightDarkensMoreAsSeverityRises) {
  const Image<Rgb8> clean = textured(64, 64);
  double previous = std::numeric_limits<double>::infinity();
  for (double severity : {0.0, 0.3, 0.6, 1.0}) {
    double sum = 0;
    const Image<Rgb8> dark = apply(clean, "low_light", severity);
    for (const Rgb8& p : dark.pixels()) sum += p[0] + p[1] + p[2];
    EXPECT_LT(sum, previous) << severity;
    previous = sum;
  }
}

TEST(Degradation, SameSeedSameBytesOtherSeedOtherBytes) {
  const Image<Rgb8> clean = textured(96, 64);
  Image<float> depth(96, 64, 50.0f);
  for (const std::string& name : degradation_names()) {
    const Image<Rgb8> a = degrade(clean, depth, {name, 0.5}, 11);
    EXPECT_EQ(a, degrade(clean, depth, {name, 0.5}, 11)) << name;
    const bool random =
        name == "gaussian_noise" || name == "low_light" || name == "salt_and_pepper" || name == "dead_sensor";
    if (random) {
      EXPECT_NE(a, degrade(clean, depth, {name, 0.5}, 12)) << name;
    }
  }
}

TEST(Degradation, CleanInputIsNeverModifiedAndSeverityZeroIsIdentity) {
  const Image<Rgb8> original = textured(48, 40);
  const Image<float> depth(48, 40, 30.0f);
  for (const std::string& name : degradation_names()) {
    Image<Rgb8> clean = original;
    degrade(clean, depth, {name, 1.0}, 3);
    EXPECT_EQ(clean, original) << name;
    EXPECT_EQ(degrade(clean, depth, {name, 0.0}, 3), original) << name;
  }
}

TEST(Degradation, EveryNameIsRegisteredOnce) {
  const std::vector<std::string> names = degradation_names();
  for (const char* expected : {"gaussian_noise", "occlusion", "blur", "fog", "low_light", "salt_and_pepper",
                               "jpeg", "dead_sensor", "none"})
    EXPECT_EQ(std::count(names.begin(), names.end(), expected), 1) << expected;
  EXPECT_NE(error_of([] { apply(grey(4, 4, 1), "rain", 1.0); }).find("known: none, gaussian_noise"),
            std::string::npos);
}

TEST(DegradationConfig, ParsesNameAndSeverity) {
  ConfigMap map = yaml("{name: blur, severity: 0.25}");
  const DegradationSpec spec = parse_degradation(map);
  EXPECT_EQ(spec.name, "blur");
  EXPECT_DOUBLE_EQ(spec.severity, 0.25);
  ConfigMap defaults = yaml("{name: occlusion}");
  EXPECT_DOUBLE_EQ(parse_degradation(defaults).severity, 1.0);
}

TEST(DegradationConfig, ErrorsNameFileAndKey) {
  const auto parse = [](const std::string& text) {
    return error_of([&] {
      ConfigMap map = yaml(text);
      parse_degradation(map);
    });
  };
  const std::string unknown = parse("{name: rain}");
  EXPECT_NE(unknown.find("case.yaml: degradation.name"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("gaussian_noise, occlusion"), std::string::npos) << unknown;
  const std::string range = parse("{name: fog, severity: 1.5}");
  EXPECT_NE(range.find("case.yaml: degradation.severity: 1.5 is outside [0, 1]"), std::string::npos) << range;
  EXPECT_NE(parse("{name: fog, severity: -0.1}").find("degradation.severity"), std::string::npos);
  EXPECT_NE(parse("{name: fog, strength: 1}").find("degradation.strength: unknown key"), std::string::npos);
  EXPECT_NE(parse("{severity: 1}").find("degradation.name: is required"), std::string::npos);
}

TEST(DegradationMix, PicksOptionsInProportionToTheirWeights) {
  ConfigMap map = yaml(
      "options:\n"
      "  - {name: none, weight: 1}\n"
      "  - {name: gaussian_noise, severity: 0.5, weight: 3}\n"
      "  - {name: occlusion, weight: 0}\n");
  const DegradationMix mix = parse_degradation_mix(map);
  ASSERT_EQ(mix.options.size(), 3u);
  EXPECT_DOUBLE_EQ(mix.options[1].severity, 0.5);
  int noisy = 0;
  constexpr int kImages = 20000;
  for (uint64_t seed = 0; seed < kImages; ++seed) {
    const DegradationSpec& spec = mix.pick(seed);
    ASSERT_NE(spec.name, "occlusion");
    noisy += spec.name == "gaussian_noise";
    ASSERT_EQ(&spec, &mix.pick(seed));
  }
  EXPECT_NEAR(static_cast<double>(noisy) / kImages, 0.75, 0.015);
}

TEST(DegradationMix, ErrorsNameFileAndKey) {
  const auto parse = [](const std::string& text) {
    return error_of([&] {
      ConfigMap map = yaml(text);
      parse_degradation_mix(map);
    });
  };
  EXPECT_NE(parse("{options: [{name: blur, weight: -1}]}").find("degradation.options[0].weight"),
            std::string::npos);
  EXPECT_NE(parse("{options: [{name: blur}, {name: snow}]}").find("degradation.options[1].name"),
            std::string::npos);
  EXPECT_NE(parse("{options: []}").find("degradation.options: needs at least one"), std::string::npos);
  EXPECT_NE(parse("{options: [{name: blur, weight: 0}]}").find("all weights are 0"), std::string::npos);
  EXPECT_NE(parse("{option: []}").find("degradation.option: unknown key"), std::string::npos);
}

}  // namespace
}  // namespace mapsim
