// Every method's output shapes, and the selection modes of When2com.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "mapsim/benchmark/method.hpp"
#include "mapsim/common/error.hpp"

namespace mapsim::bench {
namespace {

NetworkOptions tiny(int64_t agents, Task task) {
  NetworkOptions o;
  o.task = task;
  o.agents = agents;
  o.classes = task == Task::kSegmentation ? 11 : 40;
  o.input_height = 32;
  o.input_width = 64;
  o.width = 0.0625;
  o.query_size = 4;
  o.key_size = 16;
  return o;
}

torch::Tensor images(int64_t batch, int64_t agents) {
  torch::manual_seed(3);
  return torch::randn({batch, agents, 3, 32, 64});  // (B, N, 3, H, W)
}

class EveryMethod : public ::testing::TestWithParam<int64_t> {};

TEST_P(EveryMethod, OutputShapesMatchBatchAgentsAndClasses) {
  const int64_t n = GetParam(), b = 2;
  const torch::Tensor x = images(b, n);
  for (const MethodInfo& info : method_registry()) {
    const Task task = info.shapes_only ? Task::kClassification : Task::kSegmentation;
    const NetworkOptions o = tiny(n, task);
    const std::shared_ptr<Method> m = info.make(o);
    for (Selection s : {Selection::kSoft, m->inference_selection()}) {
      const MethodOutput out = m->forward(x, {s, 7});
      const std::vector<int64_t> expected = task == Task::kSegmentation ? std::vector<int64_t>{b, n, 11, 32, 64}
                                                                         : std::vector<int64_t>{b, n, 40};
      EXPECT_EQ(out.logits.sizes(), expected) << info.name;
      EXPECT_EQ(out.kept.sizes(), (std::vector<int64_t>{b, n, n})) << info.name;
      if (out.attention.defined()) {
        EXPECT_EQ(out.attention.sizes(), (std::vector<int64_t>{b, n, n})) << info.name;
      }
    }
    // Every segmentation method also runs the classifier head.
    if (!info.shapes_only) {
      const MethodOutput out = info.make(tiny(n, Task::kClassification))->forward(x, {});
      EXPECT_EQ(out.logits.sizes(), (std::vector<int64_t>{b, n, 40})) << info.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Agents, EveryMethod, ::testing::Values(5, 6, 9));

class When2comSelection : public ::testing::TestWithParam<int64_t> {
 protected:
  MethodOutput run(const std::string& name, Selection s, double delta = 0, bool self_candidate = true) {
    NetworkOptions o = tiny(GetParam(), Task::kSegmentation);
    o.delta = delta;
    torch::manual_seed(11);
    const std::shared_ptr<Method> m = make_method(name, o);
    m->eval();
    torch::NoGradGuard no_grad;
    return m->forward(images(3, GetParam()), {s, 0, self_candidate});
  }
};

TEST_P(When2comSelection, SoftRowsSumToOne) {
  const MethodOutput out = run("when2com", Selection::kSoft);
  EXPECT_TRUE(torch::allclose(out.attention.sum(2), torch::ones({3, GetParam()}), 1e-5, 1e-6));
  EXPECT_TRUE(torch::equal(out.kept, out.attention));
}

TEST_P(When2comSelection, ActivationKeepsExactlyTheEntriesAboveDelta) {
  // A delta near the scores' median, so both kept and dropped entries occur.
  const MethodOutput soft = run("when2com", Selection::kSoft);
  const double delta = soft.attention.median().item<double>();
  const MethodOutput out = run("when2com", Selection::kActivated, delta);
  const torch::Tensor above = out.attention > delta;
  EXPECT_TRUE(torch::equal(out.kept != 0, above));
  EXPECT_TRUE(torch::equal(out.kept.masked_select(above), out.attention.masked_select(above)));
  EXPECT_GT(above.sum().item<int64_t>(), 0);
  EXPECT_LT(above.sum().item<int64_t>(), above.numel());
}

TEST_P(When2comSelection, DefaultDeltaIsOneOverN) {
  const MethodOutput out = run("when2com", Selection::kActivated);
  EXPECT_TRUE(torch::equal(out.kept != 0, out.attention > 1.0 / static_cast<double>(GetParam())));
}

TEST_P(When2comSelection, ArgmaxKeepsExactlyOneOtherAgent) {
  for (const char* name : {"when2com", "who2com"}) {
    const MethodOutput out = run(name, Selection::kArgmax);
    const int64_t n = GetParam();
    EXPECT_TRUE(torch::equal(out.kept.diagonal(0, 1, 2), torch::zeros({3, n}))) << name;
    EXPECT_TRUE(torch::equal((out.kept != 0).sum(2), torch::ones({3, n}, torch::kInt64))) << name;
    // The one kept is the best match among the others.
    const torch::Tensor best = out.attention.masked_fill(torch::eye(n, torch::kBool), -1).argmax(2);
    EXPECT_TRUE(torch::equal(out.kept.argmax(2), best)) << name;
  }
}

TEST_P(When2comSelection, Who2comNeverChoosesItself) {
  const MethodOutput out = run("who2com", Selection::kSoft);
  EXPECT_LT(out.attention.diagonal(0, 1, 2).max().item<double>(), 1e-6);
}

// The self-entry warm-up (BenchConfig::self_warmup): the others share each row as they would once the
// self entry is dropped from the softmax, M_ij / (1 - M_ii).
TEST_P(When2comSelection, WithoutSelfCandidateTheOthersShareTheRow) {
  const int64_t n = GetParam();
  const torch::Tensor others = ~torch::eye(n, torch::kBool);
  for (const char* name : {"when2com", "when2com_no_hcom"}) {
    const torch::Tensor with_self = run(name, Selection::kSoft).attention;
    const torch::Tensor without = run(name, Selection::kSoft, 0, false).attention;
    EXPECT_LT(without.diagonal(0, 1, 2).max().item<double>(), 1e-6) << name;
    EXPECT_GT(with_self.diagonal(0, 1, 2).min().item<double>(), 1e-6) << name;
    const torch::Tensor renormalised = with_self / (1 - with_self.diagonal(0, 1, 2)).unsqueeze(2);
    EXPECT_TRUE(torch::allclose(without.masked_select(others), renormalised.masked_select(others), 1e-4, 1e-6))
        << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Agents, When2comSelection, ::testing::Values(5, 6, 9));

// The reference code's W_g q_i + b against the paper's bias-free mu_i^T W_g kappa_j.
TEST(When2comMatch, BiasOnlyWhereMatchBiasAsksForIt) {
  const auto has_match_bias = [](const NetworkOptions& o) {
    return make_method("when2com", o)->named_parameters().contains("match.bias");
  };
  NetworkOptions o = tiny(3, Task::kSegmentation);
  EXPECT_TRUE(has_match_bias(o));
  o.match_bias = false;
  EXPECT_FALSE(has_match_bias(o));
  // w/o H-Com scores the N slots from the own key: its bias is a prior per slot, kept either way.
  EXPECT_TRUE(make_method("when2com_no_hcom", o)->named_parameters().contains("match.bias"));
}

// concat_own off (the reference code): the decoder reads only the kept agents' features. With delta = 1
// nothing is kept, so every agent of every frame decodes the same all-zero map; with the paper's
// concatenation each still reads its own features.
TEST(When2comDecoderInput, WithoutConcatOwnAnAgentThatKeepsNothingDecodesNothing) {
  const auto logits = [](const std::string& name, bool concat_own) {
    NetworkOptions o = tiny(5, Task::kSegmentation);
    o.delta = 1.0;
    o.concat_own = concat_own;
    torch::manual_seed(11);
    const std::shared_ptr<Method> m = make_method(name, o);
    m->eval();
    torch::NoGradGuard no_grad;
    return m->forward(images(2, 5), {Selection::kActivated}).logits.flatten(0, 1);  // (B N, classes, H, W)
  };
  for (const char* name : {"when2com", "when2com_no_hcom"}) {
    const torch::Tensor fused_only = logits(name, false), with_own = logits(name, true);
    EXPECT_TRUE(torch::allclose(fused_only, fused_only[0].expand_as(fused_only))) << name;
    EXPECT_FALSE(torch::allclose(with_own, with_own[0].expand_as(with_own))) << name;
  }
}

// Who2com never keeps an agent's own features, so it reads them beside the fused map either way.
TEST(When2comDecoderInput, Who2comAlwaysReadsItsOwnFeatures) {
  const auto parameters = [](const std::string& name, bool concat_own) {
    NetworkOptions o = tiny(5, Task::kSegmentation);
    o.concat_own = concat_own;
    int64_t count = 0;
    for (const torch::Tensor& p : make_method(name, o)->parameters()) count += p.numel();
    return count;
  };
  EXPECT_EQ(parameters("who2com", false), parameters("who2com", true));
  EXPECT_LT(parameters("when2com", false), parameters("when2com", true));
}

TEST(MethodRegistry, UnknownNameListsTheKnownOnes) {
  try {
    find_method("when3com");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("when3com"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("when2com_no_hcom"), std::string::npos);
  }
}

TEST(MethodRegistry, HoldsTheTwelveMethods) {
  std::vector<std::string> names;
  for (const MethodInfo& m : method_registry()) names.push_back(m.name);
  EXPECT_EQ(names, (std::vector<std::string>{"allnorm", "nocom", "catall", "auxattend", "commnet", "vain", "tarmac", "mvcnn",
                                             "randcom", "who2com", "when2com_no_hcom", "when2com"}));
}

}  // namespace
}  // namespace mapsim::bench
