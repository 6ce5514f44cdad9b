#pragma once
// The network parts every method shares (SPEC section 9): a ResNet18 encoder and the squeezer, the
// segmentation decoder, the 3D-shape classifier, and When2com's key/query generator. `width` scales
// every channel count, so the CPU presets run a smaller copy of the same architecture.
#include <torch/torch.h>

namespace mapsim::bench {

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

// ResNet18 trunk, randomly initialised: (M, 3, H, W) -> (M, 512 w, H/s, W/s) for output stride s.
// s = 32 is ResNet18 itself; 16 and 8 replace the strides of the last one or two stages by dilation
// (DeepLab), which keeps every weight's shape and gives the small inputs of the CPU presets a finer
// feature grid.
class ResNet18Impl : public torch::nn::Module {
 public:
  explicit ResNet18Impl(double width, int64_t output_stride = 32);
  torch::Tensor forward(const torch::Tensor& x);
  int64_t out_channels() const { return out_channels_; }

 private:
  torch::nn::Sequential stem_{nullptr}, layers_{nullptr};
  int64_t out_channels_ = 0;
};
TORCH_MODULE(ResNet18);

// Side of the feature grid for an input side and an output stride (every stride-2 step rounds up).
int64_t feature_size(int64_t input, int64_t output_stride);

// The encoder E: ResNet18 then the squeezer (3x3 conv C -> C + BN + ReLU).
class EncoderImpl : public torch::nn::Module {
 public:
  EncoderImpl(double width, int64_t output_stride);
  torch::Tensor forward(const torch::Tensor& x);  // (M, 3, H, W) -> (M, C, H/s, W/s)
  int64_t channels() const { return channels_; }

 private:
  ResNet18 trunk_{nullptr};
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

// When2com's key and query generators G_k, G_q: a second ResNet18 trunk, five conv-BN-ReLU layers
// (C -> C, C -> C/2, C/2 -> C/2 stride 2, C/2 -> C/2, C/2 -> C/2 stride 2), flattened, then two MLP heads
// (-> 256 -> 128 -> Q and -> 256 -> 128 -> K) on one trunk. The trunk takes the encoder's output stride,
// so that a smaller input keeps the paper's grid (4 x 4 before flattening at 512 x 512 and stride 32);
// at stride 32 a 128 x 128 input is flattened from 1 x 1, one descriptor with no layout to match.
class KeyQueryImpl : public torch::nn::Module {
 public:
  KeyQueryImpl(double width, int64_t output_stride, int64_t input_height, int64_t input_width, int64_t query_size,
               int64_t key_size);
  // (M, 3, H, W) -> query (M, Q), key (M, K)
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x);

 private:
  ResNet18 trunk_{nullptr};
  torch::nn::Sequential convs_{nullptr}, query_{nullptr}, key_{nullptr};
};
TORCH_MODULE(KeyQuery);

}  // namespace mapsim::bench
