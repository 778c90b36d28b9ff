// SPDX-License-Identifier: GPL-3.0-or-later
// Every broad phase must return exactly the pairs of the all-pairs baseline.
#include "pxBroadPhase.h"
#include "pxError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace parallax;

namespace
{
std::vector<Aabb> randomBoxes(std::size_t n, unsigned seed, double world, double size)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> position(0.0, world);
  std::uniform_real_distribution<double> extent(0.0, size);
  std::vector<Aabb> boxes(n);
  for (auto& b : boxes)
  {
    for (int k = 0; k < 3; ++k)
    {
      b.Min[k] = position(random);
      b.Max[k] = b.Min[k] + extent(random);
    }
  }
  return boxes;
}

void expectAllAgree(const std::vector<Aabb>& boxes, const std::string& what)
{
  const auto expected = findOverlappingPairs(boxes, BroadPhase::AllPairs);
  for (BroadPhase method : allBroadPhases())
  {
    BroadPhaseStats stats;
    const auto pairs = findOverlappingPairs(boxes, method, &stats);
    EXPECT_EQ(pairs, expected) << what << ": " << broadPhaseName(method);
  }
}
} // namespace

TEST(CollisionBroadPhase, AllPairsIsTheDefinition)
{
  std::vector<Aabb> boxes(3);
  boxes[0].Min = { 0, 0, 0 };
  boxes[0].Max = { 1, 1, 1 };
  boxes[1].Min = { 1, 1, 1 }; // touches box 0 at a corner: overlapping (closed boxes)
  boxes[1].Max = { 2, 2, 2 };
  boxes[2].Min = { std::nextafter(2.0, 3.0), 0, 0 }; // one ulp beyond box 1
  boxes[2].Max = { 3, 3, 3 };
  EXPECT_EQ(findOverlappingPairs(boxes, BroadPhase::AllPairs),
    (std::vector<std::pair<int, int>>{ { 0, 1 } }));
}

TEST(CollisionBroadPhase, RandomScenesMatchAllPairs)
{
  for (unsigned seed = 1; seed <= 6; ++seed)
  {
    for (std::size_t n : { 0, 1, 2, 17, 300, 2000 })
    {
      const double world = 10.0 * std::cbrt(static_cast<double>(n) + 1.0);
      expectAllAgree(randomBoxes(n, seed, world, 1.5 + seed % 3),
        "seed " + std::to_string(seed) + " n " + std::to_string(n));
    }
  }
}

TEST(CollisionBroadPhase, DegenerateScenesMatchAllPairs)
{
  // Integer lattice boxes touching face to face, edge to edge and corner to corner.
  std::vector<Aabb> lattice;
  for (int x = 0; x < 6; ++x)
  {
    for (int y = 0; y < 6; ++y)
    {
      for (int z = 0; z < 6; ++z)
      {
        Aabb b;
        b.Min = { double(x), double(y), double(z) };
        b.Max = { x + 1.0, y + 1.0, z + 1.0 };
        lattice.push_back(b);
      }
    }
  }
  expectAllAgree(lattice, "lattice");
  const auto touching = findOverlappingPairs(lattice, BroadPhase::AllPairs);
  // Each of the 216 cubes touches its 26 neighbours (fewer at the border): 3 * 5 * 6 * 6 face
  // pairs + 6 * 5 * 5 * 6 edge pairs + 4 * 5 * 5 * 5 corner pairs.
  EXPECT_EQ(touching.size(), 540U + 900U + 500U);

  // Points (zero-size boxes), duplicates, a flat scene and a few huge boxes.
  std::vector<Aabb> mixed = randomBoxes(500, 3, 20.0, 2.0);
  for (int i = 0; i < 50; ++i)
  {
    Aabb p;
    p.Min = p.Max = mixed[static_cast<std::size_t>(i)].Min;
    mixed.push_back(p);
    mixed.push_back(mixed[static_cast<std::size_t>(i)]);
  }
  Aabb huge;
  huge.Min = { -5, -5, -5 };
  huge.Max = { 12, 30, 8 };
  mixed.push_back(huge);
  mixed.push_back(huge);
  mixed.push_back(Aabb{}); // empty: never in a pair
  expectAllAgree(mixed, "mixed");

  std::vector<Aabb> flat = randomBoxes(800, 5, 40.0, 2.0);
  for (auto& b : flat)
  {
    b.Min[2] = 0.0;
    b.Max[2] = 0.0;
  }
  expectAllAgree(flat, "flat");

  std::vector<Aabb> same(40);
  for (auto& b : same)
  {
    b.Min = { 1, 2, 3 };
    b.Max = { 1, 2, 3 };
  }
  expectAllAgree(same, "one point");
  EXPECT_EQ(findOverlappingPairs(same, BroadPhase::Grid).size(), 40U * 39U / 2U);
}

TEST(CollisionBroadPhase, NamesRoundTripAndUnknownIsAnError)
{
  for (BroadPhase method : allBroadPhases())
  {
    EXPECT_EQ(parseBroadPhase(broadPhaseName(method)), method);
  }
  try
  {
    parseBroadPhase("quadtree");
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("unknown broad phase 'quadtree'"), std::string::npos);
  }
}
