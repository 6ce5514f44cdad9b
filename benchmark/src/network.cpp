#include "mapsim/benchmark/network.hpp"

#include <algorithm>
#include <cmath>

#include "mapsim/common/error.hpp"

namespace mapsim::bench {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

int64_t scaled(int64_t channels, double width) {
  return std::max<int64_t>(4, static_cast<int64_t>(std::lround(static_cast<double>(channels) * width)));
}

namespace {

nn::Conv2d conv3x3(int64_t in, int64_t out, int64_t stride, bool bias, int64_t dilation = 1) {
  return nn::Conv2d(
      nn::Conv2dOptions(in, out, 3).stride(stride).padding(dilation).dilation(dilation).bias(bias));
}

// Spatial size after a 3x3 (or 7x7) stride-2 conv with padding k/2, or a 3x3 stride-2 max pool.
int64_t halved(int64_t size) { return (size - 1) / 2 + 1; }

}  // namespace

int64_t feature_size(int64_t input, int64_t output_stride) { return (input - 1) / output_stride + 1; }

Backbone backbone_from_name(const std::string& name) {
  if (name == "resnet18") return Backbone::kResNet18;
  if (name == "convnet") return Backbone::kConvNet;
  throw_error("backbone '{}' is not resnet18 or convnet", name);
}

const char* backbone_name(Backbone backbone) {
  return backbone == Backbone::kResNet18 ? "resnet18" : "convnet";
}

ConvBnReluImpl::ConvBnReluImpl(int64_t in, int64_t out, int64_t stride)
    : conv_(register_module("conv", conv3x3(in, out, stride, false))),
      bn_(register_module("bn", nn::BatchNorm2d(out))) {}

torch::Tensor ConvBnReluImpl::forward(const torch::Tensor& x) { return torch::relu(bn_(conv_(x))); }

BasicBlockImpl::BasicBlockImpl(int64_t in, int64_t out, int64_t stride, int64_t dilation)
    : conv1_(register_module("conv1", conv3x3(in, out, stride, false, dilation))),
      conv2_(register_module("conv2", conv3x3(out, out, 1, false, dilation))),
      bn1_(register_module("bn1", nn::BatchNorm2d(out))),
      bn2_(register_module("bn2", nn::BatchNorm2d(out))) {
  if (stride != 1 || in != out)
    downsample_ = register_module(
        "downsample", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in, out, 1).stride(stride).bias(false)),
                                     nn::BatchNorm2d(out)));
}

torch::Tensor BasicBlockImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = bn2_(conv2_(torch::relu(bn1_(conv1_(x)))));
  return torch::relu(y + (downsample_ ? downsample_->forward(x) : x));
}

ResNet18Impl::ResNet18Impl(double width, int64_t output_stride) {
  MAPSIM_CHECK(output_stride == 8 || output_stride == 16 || output_stride == 32);
  const int64_t c[4] = {scaled(64, width), scaled(128, width), scaled(256, width), scaled(512, width)};
  stem_ = register_module(
      "stem", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(3, c[0], 7).stride(2).padding(3).bias(false)),
                             nn::BatchNorm2d(c[0]), nn::ReLU(),
                             nn::MaxPool2d(nn::MaxPool2dOptions(3).stride(2).padding(1))));
  nn::Sequential layers;
  int64_t in = c[0], stride = 4, dilation = 1;  // the stem divides by 4
  for (int stage = 0; stage < 4; ++stage) {
    int64_t step = stage == 0 ? 1 : 2;
    // The first block of a dilated stage keeps the previous stage's dilation (DeepLab's multi-grid
    // off), so the receptive field grows as in the strided network.
    const int64_t first_dilation = dilation;
    if (step == 2 && stride == output_stride) {
      dilation *= 2;
      step = 1;
    }
    stride *= step;
    layers->push_back(BasicBlock(in, c[stage], step, first_dilation));
    layers->push_back(BasicBlock(c[stage], c[stage], 1, dilation));
    in = c[stage];
  }
  layers_ = register_module("layers", layers);
  out_channels_ = c[3];
}

torch::Tensor ResNet18Impl::forward(const torch::Tensor& x) { return layers_->forward(stem_->forward(x)); }

ConvNetImpl::ConvNetImpl(double width, int64_t output_stride) {
  MAPSIM_CHECK(output_stride >= 2 && output_stride <= 32 && (output_stride & (output_stride - 1)) == 0);
  constexpr int kLayers = 5;
  const int64_t c = scaled(256, width);
  nn::Sequential layers;
  int64_t in = 3;
  for (int k = 0, stride = 1; k < kLayers; ++k) {
    const int64_t step = stride < output_stride ? 2 : 1;
    stride *= static_cast<int>(step);
    const int64_t out = k == 0 ? c / 2 : c;
    layers->push_back(ConvBnRelu(in, out, step));
    in = out;
  }
  layers_ = register_module("layers", layers);
  out_channels_ = c;
}

torch::Tensor ConvNetImpl::forward(const torch::Tensor& x) { return layers_->forward(x); }

std::shared_ptr<TrunkImpl> make_trunk(Backbone backbone, double width, int64_t output_stride) {
  if (backbone == Backbone::kResNet18) return ResNet18(width, output_stride).ptr();
  return ConvNet(width, output_stride).ptr();
}

EncoderImpl::EncoderImpl(Backbone backbone, double width, int64_t output_stride)
    : trunk_(register_module("trunk", make_trunk(backbone, width, output_stride))) {
  channels_ = trunk_->out_channels();
  squeezer_ = register_module("squeezer", ConvBnRelu(channels_, channels_));
}

torch::Tensor EncoderImpl::forward(const torch::Tensor& x) { return squeezer_(trunk_->forward(x)); }

SegmentationDecoderImpl::SegmentationDecoderImpl(int64_t in, int64_t classes, double width)
    : conv1_(register_module("conv1", conv3x3(in, scaled(256, width), 1, true))),
      conv2_(register_module("conv2", conv3x3(scaled(256, width), classes, 1, true))) {}

torch::Tensor SegmentationDecoderImpl::forward(const torch::Tensor& features, int64_t height, int64_t width) {
  const torch::Tensor coarse = conv2_(torch::relu(conv1_(features)));  // (M, classes, h, w)
  return F::interpolate(coarse, F::InterpolateFuncOptions()
                                    .size(std::vector<int64_t>{height, width})
                                    .mode(torch::kBilinear)
                                    .align_corners(false));  // (M, classes, H, W)
}

ClassifierImpl::ClassifierImpl(int64_t in, int64_t classes, double width)
    : fc1_(register_module("fc1", nn::Linear(nn::LinearOptions(in, scaled(256, width)).bias(false)))),
      fc2_(register_module("fc2", nn::Linear(scaled(256, width), classes))),
      bn_(register_module("bn", nn::BatchNorm1d(scaled(256, width)))) {}

torch::Tensor ClassifierImpl::hidden(const torch::Tensor& features) {
  const torch::Tensor pooled = features.mean({2, 3});  // (M, C)
  return torch::relu(bn_(fc1_(pooled)));
}

torch::Tensor ClassifierImpl::forward(const torch::Tensor& features) { return fc2_(hidden(features)); }

KeyQueryImpl::KeyQueryImpl(Backbone backbone, double width, int64_t output_stride, int64_t input_height,
                           int64_t input_width, int64_t query_size, int64_t key_size)
    : trunk_(register_module("trunk", make_trunk(backbone, width, output_stride))) {
  const int64_t c = trunk_->out_channels(), half = c / 2;
  convs_ = register_module("convs",
                           nn::Sequential(ConvBnRelu(c, c), ConvBnRelu(c, half), ConvBnRelu(half, half, 2),
                                          ConvBnRelu(half, half), ConvBnRelu(half, half, 2)));
  // The convs divide the trunk's grid by 4 more.
  const int64_t h = halved(halved(feature_size(input_height, output_stride)));
  const int64_t w = halved(halved(feature_size(input_width, output_stride)));
  const int64_t flat = half * h * w;
  const auto mlp = [&](int64_t out) {
    return nn::Sequential(nn::Linear(flat, 256), nn::ReLU(), nn::Linear(256, 128), nn::ReLU(),
                          nn::Linear(128, out));
  };
  query_ = register_module("query", mlp(query_size));
  key_ = register_module("key", mlp(key_size));
}

std::pair<torch::Tensor, torch::Tensor> KeyQueryImpl::forward(const torch::Tensor& x) {
  const torch::Tensor flat = convs_->forward(trunk_->forward(x)).flatten(1);  // (M, C/2 h w)
  return {query_->forward(flat), key_->forward(flat)};
}

}  // namespace mapsim::bench
