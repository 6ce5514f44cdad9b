#pragma once
// A benchmark method: the shared encoder and decoder (or classifier) around one way of fusing the
// agents' features. Methods are chosen by name from the registry (src/registry.cpp, one line each);
// each lives in its own file under src/methods/, which defines its MethodInfo.
#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

#include "mapsim/benchmark/network.hpp"
#include "mapsim/generator/dataset_index.hpp"

namespace mapsim::bench {

// How a learned selection matrix is turned into links. Training is always soft.
enum class Selection {
  kSoft,       // every agent weighted by its matching score (training)
  kActivated,  // entries of M at most delta are dropped (When2com inference)
  kArgmax,     // exactly one other agent, the best match (Who2com inference)
  kGiven,      // ForwardOptions::given, chosen outside (the test's oracle: the ground truth's links)
};

// Whose formulas a method follows where the paper and the authors' released code differ
// (docs/benchmark.md, "Variants"): the paper's, or the released code's.
enum class Variant { kPaper, kReference };
Variant variant_from_name(const std::string& name);  // paper | reference; throws naming both
const char* variant_name(Variant variant);

struct NetworkOptions {
  Task task = Task::kSegmentation;
  int64_t agents = 6;
  int64_t classes = 11;
  int64_t input_height = 64, input_width = 64;  // pixels
  Backbone backbone = Backbone::kResNet18;      // the trunk of the encoder and of When2com's key/query net
  double width = 1.0;                           // channel multiplier of every layer
  int64_t output_stride = 32;                   // the encoder's: ResNet18 32 (itself), 16 or 8 (dilated)
  int64_t key_query_stride = 32;                // When2com's key/query trunk's, as output_stride
  double key_query_width = 1.0;                 // When2com's key/query trunk's, as width
  int64_t query_size = 32, key_size = 1024;     // When2com's Q and K
  double delta = 0;  // activation threshold; 0: the variant's (1/N paper, 0.2 reference)
  Variant variant = Variant::kPaper;
};

struct ForwardOptions {
  Selection selection = Selection::kSoft;
  uint64_t seed = 0;           // draws of the random methods (RandCom), so a resumed run repeats them
  bool self_candidate = true;  // false: each agent is masked out of its own row of M (self_warmup)
  double own_dropout = 0;      // probability that an agent's own features beside the fused map are zeroed
  torch::Tensor given{};       // (B, N, N) the links of Selection::kGiven
};

struct MethodOutput {
  torch::Tensor logits;     // segmentation (B, N, classes, H, W); shapes (B, N, classes)
  torch::Tensor attention;  // (B, N, N) the learned matching matrix M, rows sum to 1; undefined where none
  // (B, N, N) weight of agent j's features in agent i's fusion; off-diagonal nonzeros are links
  torch::Tensor kept;
};

// What one link and one handshake cost, for the MB-per-frame figure (docs/benchmark.md).
struct MessageCost {
  int rounds = 1;               // feature maps sent per link per frame
  int64_t floats_per_link = 0;  // sent with each feature map besides it (TarMac's signature)
  int64_t query_floats = 0;     // broadcast to each other agent before linking (When2com's query)
  int64_t reply_floats = 0;     // sent back by each other agent (its matching score)
};

class Method : public torch::nn::Module {
 public:
  // The decoder reads `decoder_inputs` feature maps of the encoder's C channels, stacked.
  Method(const NetworkOptions& options, int64_t decoder_inputs);

  MethodOutput forward(const torch::Tensor& images, const ForwardOptions& options);  // images (B, N, 3, H, W)

  virtual Selection inference_selection() const { return Selection::kActivated; }
  // Its links are chosen from a learned M (When2com's family), so it can also be tested with others.
  virtual bool selects_links() const { return false; }
  virtual bool clean_data() const { return false; }  // trained and tested on every agent's clean view
  virtual MessageCost message_cost() const { return {}; }
  int64_t feature_channels() const { return encoder_->channels(); }
  const NetworkOptions& options() const { return options_; }

 protected:
  struct Fusion {
    torch::Tensor features;   // (B, N, decoder_inputs C, h, w)
    torch::Tensor attention;  // (B, N, N) or undefined
    torch::Tensor kept;       // (B, N, N)
  };
  // `f` are the agents' encoded features (B, N, C, h, w); `images` their inputs (B, N, 3, H, W).
  virtual Fusion fuse(const torch::Tensor& images, const torch::Tensor& f, const ForwardOptions& options) = 0;

  NetworkOptions options_;

 private:
  Encoder encoder_{nullptr};
  SegmentationDecoder decoder_{nullptr};
  Classifier classifier_{nullptr};
};

// Helpers for fusions.
// The agents' own features `f` (B, N, C, h, w) as a decoder reads them beside a fused map: in training,
// each agent's are zeroed with probability options.own_dropout, drawn from options.seed.
torch::Tensor own_features(const torch::Tensor& f, const ForwardOptions& options);
// (B, N, N) x (B, N, C, h, w) -> (B, N, C, h, w)
torch::Tensor weighted_sum(const torch::Tensor& weights, const torch::Tensor& f);
// (N, N) bool, true on the diagonal
torch::Tensor self_mask(int64_t agents, const torch::Device& device);
// (B, N, N) ones off the diagonal
torch::Tensor all_others(int64_t batch, int64_t agents, const torch::Device& device);
// (B, N, N) identity
torch::Tensor no_links(int64_t batch, int64_t agents, const torch::Device& device);

struct MethodInfo {
  std::string name;     // as configs and results.json name it: "tarmac"
  std::string label;    // as tables name it: "TarMac" (the paper's name where the paper has the method)
  std::string summary;  // one line for the training log
  std::shared_ptr<Method> (*make)(const NetworkOptions&);
  bool shapes_only = false;  // MVCNN: max over every view only makes sense for one object per agent
  // The released code has this method and it differs from the paper's formula: Variant::kReference
  // changes it. Every other method is the paper's in both variants.
  bool has_reference = false;
  // The method whose training this one's is, step for step, under these options (the same network,
  // loss and validation; only the test's selection differs), or "" for its own. In a run of both, the
  // one named trains and this one tests its checkpoint.
  const char* (*trains_as)(const NetworkOptions&) = nullptr;
};

// MethodInfo::make for a method whose constructor takes the options alone.
template <class M>
std::shared_ptr<Method> construct(const NetworkOptions& options) {
  return std::make_shared<M>(options);
}

const std::vector<MethodInfo>& method_registry();
// Throws mapsim::Error listing the known names.
const MethodInfo& find_method(const std::string& name);
std::shared_ptr<Method> make_method(const std::string& name, const NetworkOptions& options);

}  // namespace mapsim::bench
