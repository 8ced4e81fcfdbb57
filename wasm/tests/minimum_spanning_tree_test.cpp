#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>
#include "rignet_core.h"

namespace {
const float kInf = std::numeric_limits<float>::infinity();

// Euclidean distances between joints (#J x 3) as an edge cost matrix.
std::vector<float> distance_costs(const std::vector<float>& J) {
  const int n = static_cast<int>(J.size() / 3);
  std::vector<float> cost(n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      float dx = J[3 * i] - J[3 * j], dy = J[3 * i + 1] - J[3 * j + 1],
            dz = J[3 * i + 2] - J[3 * j + 2];
      cost[i * n + j] = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
  return cost;
}

// n x n costs of 1, but for the listed edges (a, b, cost), both ways.
std::vector<float> edge_costs(int n, std::initializer_list<std::tuple<int, int, float>> edges) {
  std::vector<float> cost(size_t(n) * n, 1.0f);
  for (const auto& [a, b, c] : edges) cost[a * n + b] = cost[b * n + a] = c;
  return cost;
}
}  // namespace

TEST(MinimumSpanningTree, PointsOnALineFromTheMiddleGiveTheChain) {
  std::vector<float> J;
  for (int i = 0; i < 7; ++i) J.insert(J.end(), {0.1f * i, 0.5f, 0.0f});
  const std::vector<float> cost = distance_costs(J);
  std::vector<int> parents(7);
  ASSERT_EQ(rn_minimum_spanning_tree(cost.data(), 7, 3, nullptr, 0, parents.data()), RN_OK);
  EXPECT_EQ(parents, (std::vector<int>{1, 2, 3, -1, 3, 4, 5}));
}

TEST(MinimumSpanningTree, InfiniteCostsForbidEdges) {
  // Triangle 0-1-2 where 0-1 is forbidden: 1 must hang from 2.
  const std::vector<float> cost = {0, kInf, 2, kInf, 0, 3, 2, 3, 0};
  std::vector<int> parents(3);
  ASSERT_EQ(rn_minimum_spanning_tree(cost.data(), 3, 0, nullptr, 0, parents.data()), RN_OK);
  EXPECT_EQ(parents, (std::vector<int>{-1, 2, 0}));
  // Joint 1 cut off from everything: no tree exists.
  const std::vector<float> cut = {0, kInf, 2, kInf, 0, kInf, 2, kInf, 0};
  EXPECT_EQ(rn_minimum_spanning_tree(cut.data(), 3, 0, nullptr, 0, parents.data()),
            RN_ERR_INVALID_ARGUMENT);
}

TEST(MinimumSpanningTree, TiesTakeTheLowerIndexAndTheFirstTreeJoint) {
  // All costs equal: Prim adds 1, 2, 3 in order, each from the root (keys drop only on <).
  const std::vector<float> cost(16, 1.0f);
  std::vector<int> parents(4);
  ASSERT_EQ(rn_minimum_spanning_tree(cost.data(), 4, 0, nullptr, 0, parents.data()), RN_OK);
  EXPECT_EQ(parents, (std::vector<int>{-1, 0, 0, 0}));
}

TEST(MinimumSpanningTree, SymmetricTGivesMirroredArms) {
  // Root 0 on the plane; left arm 1 -> 2, right arm 3 -> 4, spine 5 below the root.
  const std::vector<float> J = {0,    1, 0, 0.1f, 1, 0, 0.2f, 1,    0,
                                -0.1f, 1, 0, -0.2f, 1, 0, 0,    0.8f, 0};
  const std::vector<float> cost = edge_costs(6, {
      {0, 1, 0.1f},
      {0, 3, 0.1f},
      {1, 2, 0.11f},
      {0, 5, 0.12f},
      {3, 4, 0.3f},  // the right forearm's own bone is dear...
      {4, 5, 0.2f},  // ...and the spine offers a cheaper one (but dearer than the root's 0.12)
  });
  std::vector<int> parents(6);
  ASSERT_EQ(rn_minimum_spanning_tree(cost.data(), 6, 0, J.data(), 0, parents.data()), RN_OK);
  EXPECT_EQ(parents, (std::vector<int>{-1, 0, 1, 0, 5, 0}));  // plain Prim: lopsided
  ASSERT_EQ(rn_minimum_spanning_tree(cost.data(), 6, 0, J.data(), 1, parents.data()), RN_OK);
  EXPECT_EQ(parents, (std::vector<int>{-1, 0, 1, 0, 3, 0}));  // bone 1 -> 2 implies 3 -> 4
}

TEST(MinimumSpanningTree, SymmetricCostsKeepTwinsOnTwinParents) {
  // Root 0 on the plane; thighs 1 (left) and 2 (right), knees 3 and 4 below them. The right
  // knee's own bone is dear and the root offers it a cheap one: with the raw costs it joins from
  // the root before the left knee's bone is added, and the twin rule has nothing left to mirror.
  const std::vector<float> J = {0, 0.6f, 0, 0.1f, 0.5f, 0, -0.1f, 0.5f, 0, 0.1f, 0.3f, 0, -0.1f, 0.3f, 0};
  const std::vector<float> cost = edge_costs(5, {
      {0, 1, 0.1f},
      {0, 2, 0.1f},
      {1, 3, 0.2f},
      {2, 4, 0.5f},
      {0, 4, 0.15f},
  });
  std::vector<int> parents(5);
  ASSERT_EQ(rn_minimum_spanning_tree(cost.data(), 5, 0, J.data(), 0, parents.data()), RN_OK);
  EXPECT_EQ(parents, (std::vector<int>{-1, 0, 0, 1, 0}));  // plain Prim: the right knee off the root
  ASSERT_EQ(rn_minimum_spanning_tree(cost.data(), 5, 0, J.data(), 1, parents.data()), RN_OK);
  EXPECT_EQ(parents, (std::vector<int>{-1, 0, 0, 1, 2}));  // knees on their own thighs
}

TEST(MinimumSpanningTree, JointsOnThePlaneHaveNoTwin) {
  // 1/2 and 3/4 are exact mirror pairs but at x = +-0.015, on the plane: not twins, so adding
  // bone 1 -> 3 must not force 2 -> 4; 4 takes its cheap bone from 3.
  const std::vector<float> J = {0,      1,    0, 0.015f, 0.9f, 0, -0.015f, 0.9f, 0,
                                0.015f, 0.8f, 0, -0.015f, 0.8f, 0};
  const std::vector<float> cost = edge_costs(5, {
      {0, 1, 0.1f},
      {0, 2, 0.1f},
      {1, 3, 0.1f},
      {2, 4, 0.5f},
      {3, 4, 0.05f},
  });
  std::vector<int> parents(5);
  ASSERT_EQ(rn_minimum_spanning_tree(cost.data(), 5, 0, J.data(), 1, parents.data()), RN_OK);
  EXPECT_EQ(parents, (std::vector<int>{-1, 0, 0, 1, 3}));
  // Moved off the plane (x = +-0.05) they are twins and the mirrored bone 2 -> 4 is forced.
  std::vector<float> off = J;
  for (int j = 1; j < 5; ++j) off[3 * j] *= 0.05f / 0.015f;
  ASSERT_EQ(rn_minimum_spanning_tree(cost.data(), 5, 0, off.data(), 1, parents.data()), RN_OK);
  EXPECT_EQ(parents, (std::vector<int>{-1, 0, 0, 1, 2}));
}

TEST(MinimumSpanningTree, RefusesBadArguments) {
  std::vector<float> cost = {0, 1, 1, 0};
  std::vector<int> parents(2);
  EXPECT_EQ(rn_minimum_spanning_tree(cost.data(), 2, 2, nullptr, 0, parents.data()),
            RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_minimum_spanning_tree(cost.data(), 2, 0, nullptr, 1, parents.data()),
            RN_ERR_INVALID_ARGUMENT);  // symmetric needs the joint positions
  cost[1] = NAN;
  EXPECT_EQ(rn_minimum_spanning_tree(cost.data(), 2, 0, nullptr, 0, parents.data()),
            RN_ERR_NON_FINITE);
  const float one = 0;
  EXPECT_EQ(rn_minimum_spanning_tree(&one, 1, 0, nullptr, 0, parents.data()), RN_OK);
  EXPECT_EQ(parents[0], -1);
}
