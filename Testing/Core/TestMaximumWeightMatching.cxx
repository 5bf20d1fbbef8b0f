#include "MaximumWeightMatching.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

using namespace tqm;

namespace
{
struct Score
{
  int Size = 0;
  std::int64_t Weight = 0;
};

/// Checks that mate is a matching of the graph and returns its size and weight.
Score score(int n, const std::vector<WeightedEdge>& edges, const std::vector<int>& mate)
{
  EXPECT_EQ(static_cast<int>(mate.size()), n);
  std::map<std::pair<int, int>, std::int64_t> heaviest; // parallel edges: the matching may use any
  for (const WeightedEdge& e : edges)
  {
    const auto key = std::minmax(e.U, e.V);
    const auto it = heaviest.find(key);
    heaviest[key] = it == heaviest.end() ? e.Weight : std::max(it->second, e.Weight);
  }
  Score s;
  for (int v = 0; v < n; ++v)
  {
    if (mate[v] < 0)
    {
      continue;
    }
    EXPECT_EQ(mate[mate[v]], v) << "vertex " << v;
    const auto it = heaviest.find(std::minmax(v, mate[v]));
    EXPECT_NE(it, heaviest.end()) << "vertex " << v << " is matched along no edge";
    if (v < mate[v] && it != heaviest.end())
    {
      ++s.Size;
      s.Weight += it->second;
    }
  }
  return s;
}

/// The best matching by exhaustive search: heaviest, or largest then heaviest.
void bruteForce(const std::vector<WeightedEdge>& edges,
  size_t next,
  std::vector<char>& used,
  Score current,
  bool cardinalityFirst,
  Score& best)
{
  const bool better = cardinalityFirst
    ? (current.Size > best.Size || (current.Size == best.Size && current.Weight > best.Weight))
    : current.Weight > best.Weight;
  if (better)
  {
    best = current;
  }
  for (size_t k = next; k < edges.size(); ++k)
  {
    const WeightedEdge& e = edges[k];
    if (!used[e.U] && !used[e.V])
    {
      used[e.U] = used[e.V] = 1;
      bruteForce(edges,
        k + 1,
        used,
        { current.Size + 1, current.Weight + e.Weight },
        cardinalityFirst,
        best);
      used[e.U] = used[e.V] = 0;
    }
  }
}

std::vector<WeightedEdge> randomGraph(std::mt19937& random, int n, int m, int maxWeight)
{
  std::uniform_int_distribution<int> vertex(0, n - 1), weight(-maxWeight / 4, maxWeight);
  std::vector<WeightedEdge> edges;
  while (static_cast<int>(edges.size()) < m)
  {
    const int u = vertex(random), v = vertex(random);
    if (u != v)
    {
      edges.push_back({ u, v, weight(random) });
    }
  }
  return edges;
}
} // namespace

TEST(MaximumWeightMatching, SmallCases)
{
  // A path a-b-c-d: the heaviest matching takes the two outer edges, 2 + 2 > 3.
  const std::vector<WeightedEdge> path = { { 0, 1, 2 }, { 1, 2, 3 }, { 2, 3, 2 } };
  EXPECT_EQ(maximumWeightMatching(4, path, MatchingObjective::MaximumWeight),
    (std::vector<int>{ 1, 0, 3, 2 }));
  // A heavy middle edge: alone it is the heaviest matching, but the largest matchings take the two
  // light outer edges.
  const std::vector<WeightedEdge> heavyMiddle = { { 0, 1, 1 }, { 1, 2, 10 }, { 2, 3, 1 } };
  EXPECT_EQ(maximumWeightMatching(4, heavyMiddle, MatchingObjective::MaximumWeight),
    (std::vector<int>{ -1, 2, 1, -1 }));
  EXPECT_EQ(
    maximumWeightMatching(4, heavyMiddle, MatchingObjective::MaximumWeightMaximumCardinality),
    (std::vector<int>{ 1, 0, 3, 2 }));
  // Negative weights are never taken without the cardinality objective.
  const std::vector<WeightedEdge> negative = { { 0, 1, -3 } };
  EXPECT_EQ(maximumWeightMatching(2, negative, MatchingObjective::MaximumWeight),
    (std::vector<int>{ -1, -1 }));
  EXPECT_EQ(maximumWeightMatching(2, negative, MatchingObjective::MaximumWeightMaximumCardinality),
    (std::vector<int>{ 1, 0 }));
  EXPECT_TRUE(maximumWeightMatching(0, {}, MatchingObjective::MaximumWeight).empty());
}

TEST(MaximumWeightMatching, AgreesWithBruteForceOnRandomGraphs)
{
  std::mt19937 random(20261213);
  int cases = 0;
  for (int n = 2; n <= 10; ++n)
  {
    for (int trial = 0; trial < 400; ++trial, ++cases)
    {
      std::uniform_int_distribution<int> density(n / 2, std::min(3 * n, n * (n - 1) / 2 + 2));
      // Few distinct weights make many ties and many blossoms; many make general positions.
      const int maxWeight = trial % 3 == 0 ? 3 : 1000;
      const std::vector<WeightedEdge> edges = randomGraph(random, n, density(random), maxWeight);
      for (const MatchingObjective objective :
        { MatchingObjective::MaximumWeight, MatchingObjective::MaximumWeightMaximumCardinality })
      {
        const bool cardinalityFirst =
          objective == MatchingObjective::MaximumWeightMaximumCardinality;
        std::vector<char> used(n, 0);
        Score best;
        bruteForce(edges, 0, used, Score(), cardinalityFirst, best);
        const Score got = score(n, edges, maximumWeightMatching(n, edges, objective));
        ASSERT_EQ(got.Weight, best.Weight) << "case " << cases << ", n " << n;
        if (cardinalityFirst)
        {
          ASSERT_EQ(got.Size, best.Size) << "case " << cases << ", n " << n;
        }
      }
    }
  }
  EXPECT_EQ(cases, 3600);
}

TEST(MaximumWeightMatching, PerfectOnTheDualOfASubdividedIcosahedron)
{
  // The dual of a closed triangle mesh is cubic and bridgeless, so it has a perfect matching
  // (Petersen); the cardinality objective must find one whatever the weights.
  const test::MeshData sphere = test::icosphere(3); // 1280 faces
  std::map<std::pair<int, int>, int> edgeFace;
  std::vector<WeightedEdge> edges;
  std::mt19937 random(7);
  std::uniform_int_distribution<int> weight(0, 1000);
  for (int f = 0; f < sphere.F.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const auto key = std::minmax(sphere.F(f, c), sphere.F(f, (c + 1) % 3));
      const auto [it, inserted] = edgeFace.emplace(key, f);
      if (!inserted)
      {
        edges.push_back({ it->second, f, weight(random) });
      }
    }
  }
  const int n = static_cast<int>(sphere.F.rows());
  ASSERT_EQ(edges.size(), 3u * n / 2);
  const Score s = score(
    n, edges, maximumWeightMatching(n, edges, MatchingObjective::MaximumWeightMaximumCardinality));
  EXPECT_EQ(s.Size, n / 2);
}
