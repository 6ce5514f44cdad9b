// The shared network parts: the encoder's output stride, the key/query grid, the classifier head.
#include "mapsim/benchmark/network.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "mapsim/benchmark/method.hpp"
#include "mapsim/common/error.hpp"

namespace mapsim::bench {
namespace {

int64_t parameter_count(const torch::nn::Module& m) {
  int64_t n = 0;
  for (const torch::Tensor& p : m.parameters()) n += p.numel();
  return n;
}

struct TrunkCase {
  Backbone backbone;
  int64_t stride;
};
std::ostream& operator<<(std::ostream& os, const TrunkCase& c) {
  return os << backbone_name(c.backbone) << "/" << c.stride;
}

class OutputStride : public ::testing::TestWithParam<TrunkCase> {};

TEST_P(OutputStride, GridIsTheInputDividedByTheStrideRoundedUp) {
  const auto [backbone, s] = GetParam();
  Encoder encoder(backbone, 0.0625, s);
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

TEST_P(OutputStride, ResNetDilationKeepsEveryWeight) {
  const auto [backbone, s] = GetParam();
  if (backbone != Backbone::kResNet18) GTEST_SKIP() << "only ResNet18 dilates";
  EXPECT_EQ(parameter_count(*Encoder(backbone, 0.125, s)), parameter_count(*Encoder(backbone, 0.125, 32)));
}

TEST_P(OutputStride, EveryMethodRunsOnTheGrid) {
  NetworkOptions o;
  o.agents = 5;
  o.input_height = o.input_width = 64;
  o.backbone = GetParam().backbone;
  o.width = o.key_query_width = 0.0625;
  o.output_stride = o.key_query_stride = GetParam().stride;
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

INSTANTIATE_TEST_SUITE_P(
    Strides, OutputStride,
    ::testing::Values(TrunkCase{Backbone::kResNet18, 8}, TrunkCase{Backbone::kResNet18, 16},
                      TrunkCase{Backbone::kResNet18, 32}, TrunkCase{Backbone::kConvNet, 4},
                      TrunkCase{Backbone::kConvNet, 16}, TrunkCase{Backbone::kConvNet, 32}),
    [](const auto& info) {
      return std::string(backbone_name(info.param.backbone)) + std::to_string(info.param.stride);
    });

// The cpu preset's ConvNet: five layers of 256 w channels (the first of half that), the first log2(s)
// of them strided, so at 64 x 64 and stride 4 a 32-channel 16 x 16 map.
TEST(ConvNet, FiveLayersTheFirstOnesStrided) {
  ConvNet net(0.125, 4);
  int64_t convs = 0;
  for (const auto& item : net->named_parameters())
    if (item.key().find("conv.weight") != std::string::npos) ++convs;
  EXPECT_EQ(convs, 5);
  EXPECT_EQ(net->out_channels(), 32);
  torch::NoGradGuard no_grad;
  net->eval();
  EXPECT_EQ(net->forward(torch::randn({1, 3, 64, 64})).sizes(), (std::vector<int64_t>{1, 32, 16, 16}));
}

TEST(Backbone, NamesRoundTripAndAnUnknownOneIsRefused) {
  for (Backbone b : {Backbone::kResNet18, Backbone::kConvNet})
    EXPECT_EQ(backbone_from_name(backbone_name(b)), b);
  EXPECT_THROW(backbone_from_name("vgg"), Error);
}

TEST(FeatureSize, RoundsUpLikeEveryStrideTwoStep) {
  EXPECT_EQ(feature_size(512, 32), 16);  // the paper's 512 x 16 x 16 map
  EXPECT_EQ(feature_size(96, 32), 3);
  EXPECT_EQ(feature_size(96, 8), 12);
  EXPECT_EQ(feature_size(100, 8), 13);
}

// The paper's key/query net flattens a 4 x 4 grid (512 x 512 input, stride 32); at the encoder's stride
// 8 a 128 x 128 input keeps that grid instead of collapsing it to 1 x 1.
TEST(KeyQuery, FlattensTheGridOfTheEncodersStride) {
  const auto flattened = [](int64_t output_stride, int64_t size) {
    KeyQuery net(Backbone::kResNet18, 0.125, output_stride, size, size, 4, 16);
    return net->named_parameters()["query.0.weight"].size(1);
  };
  const int64_t half = scaled(512, 0.125) / 2;
  EXPECT_EQ(flattened(32, 512), half * 4 * 4);
  EXPECT_EQ(flattened(8, 128), half * 4 * 4);
  EXPECT_EQ(flattened(32, 128), half * 1 * 1);
  EXPECT_EQ(flattened(8, 64), half * 2 * 2);  // the 3D-shape case's, as the paper's 224 x 224 at stride 32

  EXPECT_EQ(flattened(16, 128), half * 2 * 2);

  // The layers built give the grid the heads were sized for, at every stride.
  torch::NoGradGuard no_grad;
  for (int64_t output_stride : {8, 16, 32}) {
    KeyQuery net(Backbone::kResNet18, 0.125, output_stride, 64, 96, 4, 16);
    net->eval();
    const auto [query, key] = net->forward(torch::randn({3, 3, 64, 96}));
    EXPECT_EQ(query.sizes(), (std::vector<int64_t>{3, 4})) << output_stride;
    EXPECT_EQ(key.sizes(), (std::vector<int64_t>{3, 16})) << output_stride;
  }
}

// When2com's key/query trunk may run at a stride and width of its own; the encoder's is unchanged by them.
TEST(KeyQuery, When2comTakesTheKeyQueryStrideAndWidth) {
  NetworkOptions o;
  o.input_height = o.input_width = 128;
  o.width = o.key_query_width = 0.125;
  o.output_stride = 8;
  o.query_size = 4;
  o.key_size = 16;
  const int64_t half = scaled(512, 0.125) / 2;
  for (const auto& [stride, grid] : {std::pair<int64_t, int64_t>{8, 4}, {32, 1}}) {
    o.key_query_stride = stride;
    const auto parameters = make_method("when2com", o)->named_parameters();
    EXPECT_EQ(parameters["key_query.query.0.weight"].size(1), half * grid * grid) << stride;
  }
  // And a width of its own.
  o.key_query_width = 0.0625;
  const auto parameters = make_method("when2com", o)->named_parameters();
  EXPECT_EQ(parameters["key_query.query.0.weight"].size(1), scaled(512, 0.0625) / 2);
  EXPECT_EQ(parameters["encoder.squeezer.conv.weight"].size(0), scaled(512, 0.125));
}

// Features fused over many views (an element-wise max, a concatenation) share a large offset and vary
// little around it. Without normalisation that offset alone decides each hidden unit's sign, so a unit
// is on for every input or off for every input: the second kind never gets a gradient again, and that is
// how CatAll's and MVCNN's heads died on the 3D-shape case. Each unit must tell inputs apart.
TEST(Classifier, ASharedOffsetSwitchesNoHiddenUnitOffForTheWholeBatch) {
  torch::manual_seed(5);
  Classifier head(16, 40, 0.125);
  head->train();
  const torch::Tensor features = 50.0 + 0.1 * torch::randn({18, 16, 2, 2});  // (M, C, h, w)
  const torch::Tensor on = (head->hidden(features) > 0).sum(0);  // (256 w,) inputs a unit is on for
  ASSERT_EQ(on.size(0), scaled(256, 0.125));
  for (int64_t unit = 0; unit < on.size(0); ++unit) {
    EXPECT_GT(on[unit].item<int64_t>(), 0) << "hidden unit " << unit << " is off for every input";
    EXPECT_LT(on[unit].item<int64_t>(), 18) << "hidden unit " << unit << " is on for every input";
  }
  EXPECT_EQ(head->forward(features).sizes(), (std::vector<int64_t>{18, 40}));
}

}  // namespace
}  // namespace mapsim::bench
