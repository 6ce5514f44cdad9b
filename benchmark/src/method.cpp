#include "mapsim/benchmark/method.hpp"

#include "mapsim/common/error.hpp"

namespace mapsim::bench {

Variant variant_from_name(const std::string& name) {
  if (name == "paper") return Variant::kPaper;
  if (name == "reference") return Variant::kReference;
  throw_error("variant '{}' is not paper or reference", name);
}

const char* variant_name(Variant variant) { return variant == Variant::kPaper ? "paper" : "reference"; }

Method::Method(const NetworkOptions& options, int64_t decoder_inputs)
    : options_(options),
      encoder_(register_module("encoder", Encoder(options.backbone, options.width, options.output_stride))) {
  MAPSIM_CHECK(options.agents >= 2);
  const int64_t in = decoder_inputs * encoder_->channels();
  if (options.task == Task::kSegmentation)
    decoder_ = register_module("decoder", SegmentationDecoder(in, options.classes, options.width));
  else
    classifier_ = register_module("classifier", Classifier(in, options.classes, options.width));
}

MethodOutput Method::forward(const torch::Tensor& images, const ForwardOptions& options) {
  MAPSIM_CHECK_EQ(images.dim(), 5);
  const int64_t b = images.size(0), n = images.size(1), height = images.size(3), width = images.size(4);
  MAPSIM_CHECK_EQ(n, options_.agents);
  const torch::Tensor encoded = encoder_(images.flatten(0, 1));  // (B N, C, h, w)
  const torch::Tensor f =
      encoded.view({b, n, encoded.size(1), encoded.size(2), encoded.size(3)});  // (B, N, C, h, w)
  Fusion fusion = fuse(images, f, options);
  const torch::Tensor flat = fusion.features.flatten(0, 1);  // (B N, C', h, w)
  MethodOutput out;
  if (decoder_) {
    const torch::Tensor logits = decoder_->forward(flat, height, width);  // (B N, classes, H, W)
    out.logits = logits.view({b, n, logits.size(1), height, width});      // (B, N, classes, H, W)
  } else {
    out.logits = classifier_(flat).view({b, n, -1});  // (B, N, classes)
  }
  out.attention = fusion.attention;
  out.kept = fusion.kept;
  return out;
}

torch::Tensor own_features(const torch::Tensor& f, const ForwardOptions& options) {
  if (options.own_dropout <= 0) return f;
  // A stream apart from RandCom's draws, which use the same seed.
  torch::Generator generator = at::detail::createCPUGenerator(options.seed ^ 0x9e3779b97f4a7c15ULL);
  const torch::Tensor keep = torch::rand({f.size(0), f.size(1), 1, 1, 1}, generator) >= options.own_dropout;
  return f * keep.to(f.device(), f.scalar_type());  // (B, N, C, h, w)
}

torch::Tensor weighted_sum(const torch::Tensor& weights, const torch::Tensor& f) {
  return torch::einsum("bij,bjchw->bichw", {weights, f});  // (B, N, C, h, w)
}

torch::Tensor self_mask(int64_t agents, const torch::Device& device) {
  return torch::eye(agents, torch::TensorOptions().dtype(torch::kBool).device(device));  // (N, N)
}

torch::Tensor all_others(int64_t batch, int64_t agents, const torch::Device& device) {
  return (1 - torch::eye(agents, torch::TensorOptions().device(device)))
      .expand({batch, agents, agents})
      .contiguous();
}

torch::Tensor no_links(int64_t batch, int64_t agents, const torch::Device& device) {
  return torch::eye(agents, torch::TensorOptions().device(device))
      .expand({batch, agents, agents})
      .contiguous();
}

}  // namespace mapsim::bench
