// Metrics on hand-made confusion and selection matrices, and the bandwidth formula on hand-computed cases.
#include "mapsim/benchmark/metrics.hpp"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

namespace mapsim::bench {
namespace {

TEST(ConfusionMatrix, MeanIouOfAHandMadeMatrix) {
  // truth 0: 3 right, 1 taken for 1; truth 1: 2 right; truth 2 never occurs but is predicted once.
  ConfusionMatrix m(4);
  m.add(0, 0, 3);
  m.add(0, 1, 1);
  m.add(1, 1, 2);
  m.add(1, 2, 1);
  // IoU0 = 3 / (4 + 3 - 3) = 3/4; IoU1 = 2 / (3 + 3 - 2) = 1/2; IoU2 = 0 / (0 + 1 - 0) = 0; class 3 absent.
  EXPECT_NEAR(m.mean_iou(), (0.75 + 0.5 + 0.0) / 3, 1e-12);
  EXPECT_DOUBLE_EQ(m.iou(0), 0.75);
  EXPECT_DOUBLE_EQ(m.iou(1), 0.5);
  EXPECT_DOUBLE_EQ(m.iou(2), 0.0);
  EXPECT_TRUE(std::isnan(m.iou(3)));
  EXPECT_NEAR(m.accuracy(), 5.0 / 7.0, 1e-12);
  EXPECT_EQ(m.total(), 7);
}

TEST(ConfusionMatrix, PerfectPredictionGivesOne) {
  ConfusionMatrix m(11);
  const torch::Tensor labels = torch::tensor({0, 3, 3, 10, 5}, torch::kInt64);
  m.add(labels, labels);
  EXPECT_DOUBLE_EQ(m.mean_iou(), 1.0);
  EXPECT_DOUBLE_EQ(m.accuracy(), 1.0);
}

TEST(ConfusionMatrix, TensorsCountLikePairs) {
  ConfusionMatrix a(3), b(3);
  const torch::Tensor truth = torch::tensor({{0, 1}, {2, 2}}, torch::kInt64),
                      predicted = torch::tensor({{0, 2}, {2, 1}}, torch::kInt64);
  a.add(truth, predicted);
  b.add(0, 0);
  b.add(1, 2);
  b.add(2, 2);
  b.add(2, 1);
  for (int t = 0; t < 3; ++t)
    for (int p = 0; p < 3; ++p) EXPECT_EQ(a.at(t, p), b.at(t, p));
}

TEST(ConfusionMatrix, EmptyGivesNan) {
  ConfusionMatrix m(5);
  EXPECT_TRUE(std::isnan(m.mean_iou()));
  EXPECT_TRUE(std::isnan(m.accuracy()));
}

TEST(Bandwidth, OnePaperSizedLinkIsHalfAMebibyte) {
  EXPECT_DOUBLE_EQ(megabytes_per_frame(1.0, 512 * 16 * 16, MessageCost{}, 6), 0.5);
  // Fully connected with 6 agents: 5 links, the paper's 2.5 MBpf.
  EXPECT_DOUBLE_EQ(megabytes_per_frame(5.0, 512 * 16 * 16, MessageCost{}, 6), 2.5);
}

TEST(Bandwidth, HandshakeAddsQueriesAndRepliesToEveryOther) {
  // 0.77 links of 512x16x16, plus a 32-float query to and a 1-float score from each of 5 others.
  const MessageCost cost{.rounds = 1, .floats_per_link = 0, .query_floats = 32, .reply_floats = 1};
  const double expected = (0.77 * 131072.0 + 5 * 33.0) * 4 / 1048576.0;
  EXPECT_DOUBLE_EQ(megabytes_per_frame(0.77, 512 * 16 * 16, cost, 6), expected);
  EXPECT_NEAR(expected, 0.3856, 1e-4);  // the paper's 0.385 at 0.77 links
}

TEST(Bandwidth, RoundsAndSignaturesMultiplyEachLink) {
  const MessageCost cost{.rounds = 2, .floats_per_link = 32};
  EXPECT_DOUBLE_EQ(megabytes_per_frame(3.0, 1000, cost, 4), 3.0 * 2 * 1032 * 4 / 1048576.0);
}

// One frame, 4 agents. Agent 0 is degraded and its clean copy is at agent 2; agent 3 is degraded, copy at 1.
struct SelectionCase {
  torch::Tensor degraded = torch::tensor({{true, false, false, true}});
  torch::Tensor supporters = torch::tensor({{{false, false, true, false},
                                             {false, false, false, false},
                                             {false, false, false, false},
                                             {false, true, false, false}}});
  std::vector<bool> scored = std::vector<bool>(4, true);
};

TEST(SelectionStats, WhenToComAndGroupingOnAHandMadeMatrix) {
  SelectionCase c;
  // Row 0 talks to 2 (right group); row 1 keeps itself (right: clean); row 2 talks to 0 (wrong: clean);
  // row 3 talks to 0 (wrong group).
  const torch::Tensor m = torch::tensor({{{0.1f, 0.1f, 0.7f, 0.1f},
                                          {0.0f, 0.9f, 0.1f, 0.0f},
                                          {0.6f, 0.0f, 0.4f, 0.0f},
                                          {0.5f, 0.2f, 0.0f, 0.3f}}});
  const torch::Tensor kept = m * (m > 0.25f);
  SelectionStats s;
  s.add(m, kept, c.degraded, c.supporters, c.scored);
  EXPECT_DOUBLE_EQ(s.when2com_acc(), 3.0 / 4.0);       // rows 0, 1, 3 right; row 2 talks without need
  EXPECT_DOUBLE_EQ(s.grouping_acc(), 1.0 / 2.0);       // of the degraded that talk (0, 3), row 0 picks right
  EXPECT_DOUBLE_EQ(s.grouping_chance(), 1.0 / 3.0);    // one supporter among 3 others, for both
  EXPECT_DOUBLE_EQ(s.links(), (1 + 0 + 1 + 1) / 4.0);  // off-diagonal entries above 0.25
  EXPECT_DOUBLE_EQ(s.links_noisy(), (1 + 1) / 2.0);    // rows 0 and 3
  EXPECT_DOUBLE_EQ(s.links_normal(), (0 + 1) / 2.0);   // rows 1 and 2
  // Half the L1 distance of each pair of rows: (01) 0.8, (02) 0.5, (03) 0.7, (12) 0.9, (13) 0.8, (23) 0.5.
  EXPECT_NEAR(s.row_spread(), 4.2 / 6, 1e-6);
}

// A 3D-shape-like view with two valid supporters: either pick is right, and chance is 2 of the others.
TEST(SelectionStats, AnyOfSeveralSupportersIsARightPick) {
  SelectionCase c;
  c.supporters[0][3][2] = true;  // agent 3 needs agent 1's or agent 2's view
  const torch::Tensor m = torch::tensor({{{0.1f, 0.1f, 0.7f, 0.1f},
                                          {0.0f, 0.9f, 0.1f, 0.0f},
                                          {0.0f, 0.1f, 0.9f, 0.0f},
                                          {0.1f, 0.0f, 0.6f, 0.3f}}});  // row 3 takes agent 2
  SelectionStats s;
  s.add(m, m, c.degraded, c.supporters, c.scored);
  EXPECT_DOUBLE_EQ(s.grouping_acc(), 1.0);
  EXPECT_DOUBLE_EQ(s.grouping_chance(), (1.0 / 3 + 2.0 / 3) / 2);
}

TEST(SelectionStats, EqualRowsHaveNoSpreadWhateverTheyWeight) {
  SelectionCase c;
  const torch::Tensor row = torch::tensor({0.4f, 0.0f, 0.3f, 0.3f});
  const torch::Tensor m = row.expand({1, 4, 4}).contiguous();  // every requester weights the supporters alike
  SelectionStats s;
  s.add(m, m, c.degraded, c.supporters, c.scored);
  EXPECT_DOUBLE_EQ(s.row_spread(), 0.0);
}

TEST(SelectionStats, OnlyScoredAgentsCount) {
  SelectionCase c;
  c.scored = {true, false, false, false};
  const torch::Tensor m = torch::tensor({{{0.1f, 0.1f, 0.7f, 0.1f},
                                          {1.0f, 0.0f, 0.0f, 0.0f},
                                          {1.0f, 0.0f, 0.0f, 0.0f},
                                          {1.0f, 0.0f, 0.0f, 0.0f}}});
  SelectionStats s;
  s.add(m, m, c.degraded, c.supporters, c.scored);
  EXPECT_DOUBLE_EQ(s.when2com_acc(), 1.0);
  EXPECT_DOUBLE_EQ(s.grouping_acc(), 1.0);
  EXPECT_DOUBLE_EQ(s.links(), 3.0);
  EXPECT_TRUE(std::isnan(s.row_spread()));  // one requester: no pair of rows
}

// The oracle's links: each degraded agent shares its row among its supporters, the others keep themselves.
TEST(TruthLinks, DegradedAgentsWeightTheirSupportersAlike) {
  SelectionCase c;
  c.supporters[0][3][2] = true;  // agent 3: agents 1 and 2
  c.supporters[0][1][0] = true;  // agent 1 is normal: its supporter is not asked for
  const torch::Tensor expected = torch::tensor({{{0.0f, 0.0f, 1.0f, 0.0f},
                                                 {0.0f, 1.0f, 0.0f, 0.0f},
                                                 {0.0f, 0.0f, 1.0f, 0.0f},
                                                 {0.0f, 0.5f, 0.5f, 0.0f}}});
  EXPECT_TRUE(torch::equal(truth_links(c.degraded, c.supporters), expected));
  // A degraded agent with no supporter keeps itself.
  c.supporters[0][0][2] = false;
  EXPECT_EQ(truth_links(c.degraded, c.supporters)[0][0][0].item<float>(), 1.0f);
}

TEST(SelectionStats, WithoutALearnedMatrixOnlyLinksApply) {
  SelectionCase c;
  SelectionStats s;
  s.add({}, 1 - torch::eye(4).unsqueeze(0), c.degraded, c.supporters, c.scored);
  EXPECT_DOUBLE_EQ(s.links(), 3.0);
  EXPECT_TRUE(std::isnan(s.when2com_acc()));
  EXPECT_TRUE(std::isnan(s.grouping_acc()));
  EXPECT_TRUE(std::isnan(s.row_spread()));
}

}  // namespace
}  // namespace mapsim::bench
