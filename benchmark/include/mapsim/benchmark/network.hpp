#pragma once
// The network parts every method shares (SPEC section 9): a ResNet18 encoder and the squeezer, the
// segmentation decoder, the 3D-shape classifier, and When2com's key/query generator. `width` scales
// every channel count; the cpu preset swaps ResNet18 for a plain six-layer ConvNet (docs/benchmark.md).
#include <torch/torch.h>

#include <memory>
#include <string>

namespace mapsim::bench {

// The trunk under the encoder and under When2com's key/query generator.
enum class Backbone {
  kResNet18,  // the paper's
  kConvNet,   // conv-BN-ReLU layers, the first log2(stride) of them strided: the cpu preset's
};
Backbone backbone_from_name(const std::string& name);  // resnet18 | convnet; throws naming the known ones
const char* backbone_name(Backbone backbone);

// Channels after scaling by `width`, at least 4.
int64_t scaled(int64_t channels, double width);

// conv3x3 + BN + ReLU
class ConvBnReluImpl : public torch::nn::Module {
 public:
  ConvBnReluImpl(int64_t in, int64_t out, int64_t stride = 1);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Conv2d conv_{nullptr};
  torch::nn::BatchNorm2d bn_{nullptr};
};
TORCH_MODULE(ConvBnRelu);

class BasicBlockImpl : public torch::nn::Module {
 public:
  BasicBlockImpl(int64_t in, int64_t out, int64_t stride, int64_t dilation = 1);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr};
  torch::nn::BatchNorm2d bn1_{nullptr}, bn2_{nullptr};
  torch::nn::Sequential downsample_{nullptr};
};
TORCH_MODULE(BasicBlock);

// A trunk: (M, 3, H, W) -> (M, out_channels, H/s, W/s) for its output stride s.
class TrunkImpl : public torch::nn::Module {
 public:
  virtual torch::Tensor forward(const torch::Tensor& x) = 0;
  int64_t out_channels() const { return out_channels_; }

 protected:
  int64_t out_channels_ = 0;
};

// ResNet18, randomly initialised: 512 w channels out. s = 32 is ResNet18 itself; 16 and 8 replace the
// strides of the last one or two stages by dilation (DeepLab), which keeps every weight's shape and
// gives small inputs a finer feature grid.
class ResNet18Impl : public TrunkImpl {
 public:
  explicit ResNet18Impl(double width, int64_t output_stride = 32);
  torch::Tensor forward(const torch::Tensor& x) override;

 private:
  torch::nn::Sequential stem_{nullptr}, layers_{nullptr};
};
TORCH_MODULE(ResNet18);

// Five 3x3 conv-BN-ReLU layers of 256 w channels (the first of half that), the first log2(s) of them
// stride 2, s = 2..32; with the encoder's squeezer six layers, the small network that the cpu preset's
// 64 x 64 inputs train in minutes.
class ConvNetImpl : public TrunkImpl {
 public:
  ConvNetImpl(double width, int64_t output_stride);
  torch::Tensor forward(const torch::Tensor& x) override;

 private:
  torch::nn::Sequential layers_{nullptr};
};
TORCH_MODULE(ConvNet);

std::shared_ptr<TrunkImpl> make_trunk(Backbone backbone, double width, int64_t output_stride);

// Side of the feature grid for an input side and an output stride (every stride-2 step rounds up).
int64_t feature_size(int64_t input, int64_t output_stride);

// The encoder E: the trunk then the squeezer (3x3 conv C -> C + BN + ReLU).
class EncoderImpl : public torch::nn::Module {
 public:
  EncoderImpl(Backbone backbone, double width, int64_t output_stride);
  torch::Tensor forward(const torch::Tensor& x);  // (M, 3, H, W) -> (M, C, H/s, W/s)
  int64_t channels() const { return channels_; }

 private:
  std::shared_ptr<TrunkImpl> trunk_;
  ConvBnRelu squeezer_{nullptr};
  int64_t channels_ = 0;
};
TORCH_MODULE(Encoder);

// The segmentation decoder D: 3x3 conv -> 256 w, ReLU, 3x3 conv -> classes, bilinear upsampling to the
// input size (x output stride).
class SegmentationDecoderImpl : public torch::nn::Module {
 public:
  SegmentationDecoderImpl(int64_t in, int64_t classes, double width);
  torch::Tensor forward(const torch::Tensor& features, int64_t height, int64_t width);  // (M, classes, H, W)

 private:
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr};
};
TORCH_MODULE(SegmentationDecoder);

// The 3D-shape head: global average pooling, a 256 w hidden layer, class logits. The hidden layer is
// batch-normalised before its ReLU: fused features (a max or a concatenation over 9 views) share a
// large offset, and without the normalisation that offset switched every hidden unit off for good.
class ClassifierImpl : public torch::nn::Module {
 public:
  ClassifierImpl(int64_t in, int64_t classes, double width);
  torch::Tensor forward(const torch::Tensor& features);  // (M, C, h, w) -> (M, classes)
  torch::Tensor hidden(const torch::Tensor& features);   // (M, C, h, w) -> (M, 256 w), after the ReLU

 private:
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr};
  torch::nn::BatchNorm1d bn_{nullptr};
};
TORCH_MODULE(Classifier);

// When2com's key and query generators G_k, G_q: a second trunk of the encoder's backbone, five
// conv-BN-ReLU layers (C -> C, C -> C/2, C/2 -> C/2 stride 2, C/2 -> C/2, C/2 -> C/2 stride 2), flattened,
// then two MLP heads (-> 256 -> 128 -> Q and -> 256 -> 128 -> K) on one trunk. The trunk has its own
// stride (key_query_stride): the paper's 512 x 512 at 32 flattens a 4 x 4 grid, a 64 x 64 input at 16
// flattens 1 x 1, one descriptor with no layout to match.
class KeyQueryImpl : public torch::nn::Module {
 public:
  KeyQueryImpl(Backbone backbone, double width, int64_t output_stride, int64_t input_height,
               int64_t input_width, int64_t query_size, int64_t key_size);
  // (M, 3, H, W) -> query (M, Q), key (M, K)
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x);

 private:
  std::shared_ptr<TrunkImpl> trunk_;
  torch::nn::Sequential convs_{nullptr}, query_{nullptr}, key_{nullptr};
};
TORCH_MODULE(KeyQuery);

}  // namespace mapsim::bench
