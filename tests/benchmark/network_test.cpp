// The shared network parts: the encoder's output stride.
#include "mapsim/benchmark/network.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "mapsim/benchmark/method.hpp"

namespace mapsim::bench {
namespace {

int64_t parameter_count(const torch::nn::Module& m) {
  int64_t n = 0;
  for (const torch::Tensor& p : m.parameters()) n += p.numel();
  return n;
}

class OutputStride : public ::testing::TestWithParam<int64_t> {};

TEST_P(OutputStride, GridIsTheInputDividedByTheStrideRoundedUp) {
  const int64_t s = GetParam();
  Encoder encoder(0.0625, s);
  encoder->eval();
  torch::NoGradGuard no_grad;
  for (const auto& [h, w] : {std::pair<int64_t, int64_t>{64, 96}, {50, 70}}) {
    const torch::Tensor f = encoder->forward(torch::randn({2, 3, h, w}));  // (M, C, h', w')
    EXPECT_EQ(f.size(0), 2);
    EXPECT_EQ(f.size(1), encoder->channels());
    EXPECT_EQ(f.size(2), feature_size(h, s)) << h << " / " << s;
    EXPECT_EQ(f.size(3), feature_size(w, s)) << w << " / " << s;
  }
}

TEST_P(OutputStride, DilationKeepsEveryWeight) {
  EXPECT_EQ(parameter_count(*Encoder(0.125, GetParam())), parameter_count(*Encoder(0.125, 32)));
}

TEST_P(OutputStride, EveryMethodRunsOnTheFinerGrid) {
  NetworkOptions o;
  o.agents = 5;
  o.input_height = o.input_width = 64;
  o.width = 0.0625;
  o.output_stride = GetParam();
  o.query_size = 4;
  o.key_size = 16;
  torch::NoGradGuard no_grad;
  const torch::Tensor images = torch::randn({1, 5, 3, 64, 64});  // (B, N, 3, H, W)
  for (const MethodInfo& info : method_registry()) {
    if (info.shapes_only) continue;
    const std::shared_ptr<Method> method = info.make(o);
    method->eval();
    const MethodOutput out = method->forward(images, {method->inference_selection(), 7});
    EXPECT_EQ(out.logits.sizes(), (std::vector<int64_t>{1, 5, 11, 64, 64})) << info.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Strides, OutputStride, ::testing::Values(8, 16, 32));

TEST(FeatureSize, RoundsUpLikeEveryStrideTwoStep) {
  EXPECT_EQ(feature_size(512, 32), 16);  // the paper's 512 x 16 x 16 map
  EXPECT_EQ(feature_size(96, 32), 3);
  EXPECT_EQ(feature_size(96, 8), 12);
  EXPECT_EQ(feature_size(100, 8), 13);
}

}  // namespace
}  // namespace mapsim::bench
