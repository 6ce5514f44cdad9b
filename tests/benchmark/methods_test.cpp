// Every method's output shapes, and the selection modes of When2com.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <set>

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
  o.width = o.key_query_width = 0.0625;
  o.query_size = 4;
  o.key_size = 16;
  return o;
}

torch::Tensor images(int64_t batch, int64_t agents) {
  torch::manual_seed(3);
  return torch::randn({batch, agents, 3, 32, 64});  // (B, N, 3, H, W)
}

// Inputs for the handshake tests, scaled up: an untrained handshake's scores grow about with the square
// of its input, and at unit scale the paper's unbiased, 1/sqrt(K)-scaled scores round to a uniform M.
torch::Tensor strong_images(int64_t batch, int64_t agents) { return 10 * images(batch, agents); }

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
      const std::vector<int64_t> expected = task == Task::kSegmentation
                                                ? std::vector<int64_t>{b, n, 11, 32, 64}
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

// Own-feature dropout zeroes whole agents at about its rate, the same ones for the same seed.
TEST(OwnDropout, ZeroesWholeAgentsAtItsRateAndRepeatsForASeed) {
  const torch::Tensor f = torch::ones({64, 6, 2, 3, 3});  // (B, N, C, h, w)
  EXPECT_TRUE(torch::equal(own_features(f, {Selection::kSoft, 5}), f));
  const torch::Tensor dropped = own_features(f, {Selection::kSoft, 5, true, 0.5});
  const torch::Tensor per_agent = dropped.sum({2, 3, 4});  // (B, N): 18 where kept, 0 where dropped
  EXPECT_TRUE(torch::logical_or(per_agent == 0, per_agent == 18).all().item<bool>());
  const double zeroed = (per_agent == 0).to(torch::kDouble).mean().item<double>();
  EXPECT_NEAR(zeroed, 0.5, 0.1);  // 384 draws: 4 standard deviations
  EXPECT_TRUE(torch::equal(own_features(f, {Selection::kSoft, 5, true, 0.5}), dropped));
  EXPECT_FALSE(torch::equal(own_features(f, {Selection::kSoft, 6, true, 0.5}), dropped));
}

// Every method whose decoder reads the agent's own features beside a fused map drops them (its output
// changes when all are zeroed); the ones that read no such copy are unchanged.
TEST(OwnDropout, ReachesEveryDecoderThatReadsOwnFeaturesBesideAFusedMap) {
  const int64_t n = 5;
  const torch::Tensor x = images(2, n);
  const auto logits = [&](const MethodInfo& info, Variant v, double own_dropout) {
    NetworkOptions o = tiny(n, info.shapes_only ? Task::kClassification : Task::kSegmentation);
    o.variant = v;
    torch::manual_seed(13);
    const std::shared_ptr<Method> m = info.make(o);
    m->eval();
    torch::NoGradGuard no_grad;
    return m->forward(x, {Selection::kSoft, 7, true, own_dropout}).logits;
  };
  const std::set<std::string> no_copy = {"nocom", "allnorm", "mvcnn"};
  for (const MethodInfo& info : method_registry()) {
    for (Variant v : {Variant::kPaper, Variant::kReference}) {
      const bool reads_copy =
          !no_copy.count(info.name) && !(info.name == "when2com" && v == Variant::kReference);
      EXPECT_EQ(!torch::equal(logits(info, v, 1.0), logits(info, v, 0)), reads_copy)
          << info.name << " " << variant_name(v);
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
    return m->forward(strong_images(3, GetParam()), {s, 0, self_candidate});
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

TEST_P(When2comSelection, GivenLinksReplaceTheSelection) {
  const int64_t n = GetParam();
  // Agent 0 takes agent 1 alone, the others keep themselves: the given matrix, whatever M says.
  const torch::Tensor given = torch::eye(n).expand({3, n, n}).contiguous();
  given.select(1, 0).zero_();
  given.select(1, 0).select(1, 1).fill_(1);
  NetworkOptions o = tiny(n, Task::kSegmentation);
  torch::manual_seed(11);
  const std::shared_ptr<Method> m = make_method("when2com", o);
  m->eval();
  torch::NoGradGuard no_grad;
  ForwardOptions options;
  options.selection = Selection::kGiven;
  options.given = given;
  const torch::Tensor x = strong_images(3, n);
  const MethodOutput out = m->forward(x, options);
  EXPECT_TRUE(torch::equal(out.kept, given));
  EXPECT_TRUE(out.attention.defined());
  // Against every agent keeping itself, only agent 0's prediction changes.
  options.given = torch::eye(n).expand({3, n, n}).contiguous();
  const torch::Tensor alone = m->forward(x, options).logits;  // (B, N, classes, H, W)
  EXPECT_FALSE(torch::allclose(out.logits.select(1, 0), alone.select(1, 0)));
  EXPECT_TRUE(torch::allclose(out.logits.narrow(1, 1, n - 1), alone.narrow(1, 1, n - 1)));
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
    EXPECT_TRUE(
        torch::allclose(without.masked_select(others), renormalised.masked_select(others), 1e-4, 1e-6))
        << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Agents, When2comSelection, ::testing::Values(5, 6, 9));

NetworkOptions tiny_variant(int64_t agents, Variant variant) {
  NetworkOptions o = tiny(agents, Task::kSegmentation);
  o.variant = variant;
  return o;
}

MethodOutput run_variant(const std::string& name, Variant variant, Selection selection, int64_t agents = 5,
                         double delta = 0) {
  NetworkOptions o = tiny_variant(agents, variant);
  o.delta = delta;
  torch::manual_seed(11);
  const std::shared_ptr<Method> m = make_method(name, o);
  m->eval();
  torch::NoGradGuard no_grad;
  return m->forward(strong_images(2, agents), {selection, 5});
}

// The paper's bias-free mu_i^T W_g kappa_j against the released code's W_g q_i + b.
TEST(Variants, MatchBiasOnlyInTheReferenceCode) {
  const auto has_match_bias = [](const std::string& name, Variant v) {
    return make_method(name, tiny_variant(3, v))->named_parameters().contains("match.bias");
  };
  EXPECT_FALSE(has_match_bias("when2com", Variant::kPaper));
  EXPECT_TRUE(has_match_bias("when2com", Variant::kReference));
  // w/o H-Com scores the N slots from the own key: its bias is a prior per slot, kept either way.
  EXPECT_TRUE(has_match_bias("when2com_no_hcom", Variant::kPaper));
}

// The released code's When2com decodes the fused map alone. With delta = 1 nothing is kept, so every
// agent of every frame decodes the same all-zero map; with the paper's [f_i ; fused] each still reads
// its own features. w/o H-Com is not in the released code: the paper's in both variants.
TEST(Variants, ReferenceWhen2comDecodesTheFusedMapAlone) {
  const auto logits = [](const std::string& name, Variant v) {
    return run_variant(name, v, Selection::kActivated, 5, 1.0).logits.flatten(0, 1);  // (B N, classes, H, W)
  };
  const torch::Tensor fused_only = logits("when2com", Variant::kReference);
  EXPECT_TRUE(torch::allclose(fused_only, fused_only[0].expand_as(fused_only)));
  for (Variant v : {Variant::kPaper, Variant::kReference}) {
    const torch::Tensor with_own = logits("when2com_no_hcom", v);
    EXPECT_FALSE(torch::allclose(with_own, with_own[0].expand_as(with_own))) << variant_name(v);
  }
  const torch::Tensor paper = logits("when2com", Variant::kPaper);
  EXPECT_FALSE(torch::allclose(paper, paper[0].expand_as(paper)));
}

// The released code prunes at 0.2 after adding 0.001 I; the paper at 1/N.
TEST(Variants, ActivationThresholdAndSelfTieBreak) {
  const int64_t n = 6;
  const MethodOutput paper = run_variant("when2com", Variant::kPaper, Selection::kActivated, n);
  EXPECT_TRUE(torch::equal(paper.kept != 0, paper.attention > 1.0 / n));
  const MethodOutput ref = run_variant("when2com", Variant::kReference, Selection::kActivated, n);
  const torch::Tensor biased = ref.attention + 0.001 * torch::eye(n);
  EXPECT_TRUE(torch::equal(ref.kept != 0, biased > 0.2));
  EXPECT_TRUE(torch::allclose(ref.kept, biased * (biased > 0.2)));
}

// The released Who2com sends no query: every requester ranks the others by their keys alone, so the
// ratio of two supporters' weights is the same in every row that holds both.
TEST(Variants, ReferenceWho2comRanksByKeysAlone) {
  const auto ratio_spread = [](Variant v) {  // max - min of the ratios, relative to their mean
    const torch::Tensor m = run_variant("who2com", v, Selection::kSoft).attention[0];  // (N, N)
    const torch::Tensor ratios = torch::stack({m[0][3] / m[0][4], m[1][3] / m[1][4], m[2][3] / m[2][4]});
    return (ratios.max() - ratios.min()).item<double>() / ratios.mean().item<double>();
  };
  EXPECT_LT(ratio_spread(Variant::kReference), 1e-4);
  // Nor is a query sent, so none is counted in its bandwidth.
  EXPECT_EQ(make_method("who2com", tiny_variant(5, Variant::kReference))->message_cost().query_floats, 0);
  EXPECT_EQ(make_method("who2com", tiny_variant(5, Variant::kPaper))->message_cost().query_floats, 4);
}

// The released AuxAttend is Who2com's network without a query, its soft attention kept at test.
TEST(Variants, ReferenceAuxAttendKeepsSoftAttentionOverTheOthers) {
  const MethodOutput out = run_variant("auxattend", Variant::kReference, Selection::kSoft);
  ASSERT_TRUE(out.attention.defined());
  EXPECT_TRUE(torch::equal(out.kept, out.attention));
  EXPECT_LT(out.attention.diagonal(0, 1, 2).max().item<double>(), 1e-6);
  EXPECT_FALSE(run_variant("auxattend", Variant::kPaper, Selection::kSoft).attention.defined());
}

// The released CommNet has no weights of its own and one step: [f_i ; mean of the others].
TEST(Variants, ReferenceCommNetIsParameterFreeAndOneRound) {
  const auto make = [](Variant v) { return make_method("commnet", tiny_variant(5, v)); };
  EXPECT_TRUE(make(Variant::kPaper)->named_parameters().contains("self0.weight"));
  EXPECT_FALSE(make(Variant::kReference)->named_parameters().contains("self0.weight"));
  EXPECT_EQ(make(Variant::kPaper)->message_cost().rounds, 2);
  EXPECT_EQ(make(Variant::kReference)->message_cost().rounds, 1);
}

// The released RandCom draws among all agents, itself included; the paper's among the others.
TEST(Variants, ReferenceRandComMayDrawTheAgentItself) {
  const auto self_draws = [](Variant v) {
    int64_t count = 0;
    const std::shared_ptr<Method> m = make_method("randcom", tiny_variant(5, v));
    torch::NoGradGuard no_grad;
    for (uint64_t seed = 0; seed < 20; ++seed)
      count +=
          m->forward(images(2, 5), {Selection::kSoft, seed}).kept.diagonal(0, 1, 2).sum().item<int64_t>();
    return count;
  };
  EXPECT_EQ(self_draws(Variant::kPaper), 0);
  EXPECT_GT(self_draws(Variant::kReference), 0);  // 200 draws, each itself with chance 1/5
}

TEST(Variants, NamesRoundTripAndAnUnknownOneIsRefused) {
  for (Variant v : {Variant::kPaper, Variant::kReference}) EXPECT_EQ(variant_from_name(variant_name(v)), v);
  EXPECT_THROW(variant_from_name("released"), Error);
}

TEST(Variants, OnlyMethodsOfTheReleasedCodeHaveAReferenceVariant) {
  std::vector<std::string> names;
  for (const MethodInfo& m : method_registry())
    if (m.has_reference) names.push_back(m.name);
  EXPECT_EQ(names, (std::vector<std::string>{"auxattend", "commnet", "randcom", "who2com", "when2com"}));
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

TEST(MethodRegistry, EveryMethodHasItsOwnLabelAndSummary) {
  std::set<std::string> labels;
  for (const MethodInfo& m : method_registry()) {
    EXPECT_FALSE(m.summary.empty()) << m.name;
    EXPECT_TRUE(labels.insert(m.label).second) << m.name << " repeats the label '" << m.label << "'";
    EXPECT_EQ(find_method(m.name).label, m.label);
  }
  EXPECT_EQ(find_method("nocom").label, "OccDeg");  // the paper's name for the case's lower reference
  EXPECT_EQ(find_method("when2com_no_hcom").label, "When2com w/o H-Com");
}

TEST(MethodRegistry, HoldsTheTwelveMethods) {
  std::vector<std::string> names;
  for (const MethodInfo& m : method_registry()) names.push_back(m.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"allnorm", "nocom", "catall", "auxattend", "commnet", "vain", "tarmac",
                                      "mvcnn", "randcom", "who2com", "when2com_no_hcom", "when2com"}));
}

}  // namespace
}  // namespace mapsim::bench
