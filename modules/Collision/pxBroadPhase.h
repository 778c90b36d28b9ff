// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxBroadPhase_h
#define pxBroadPhase_h

#include "ParallaxCollisionModule.h"
#include "pxAabb.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace parallax
{
/** The selectable broad phases. Every one returns exactly the pairs all-pairs returns. */
enum class BroadPhase
{
  AllPairs,     // "all": every pair tested (the baseline)
  Grid,         // "grid": uniform grid, cell size from the box sizes
  Octree,       // "octree": adaptive octree of half-open cells
  Kd,           // "bsp": BSP by axis-aligned planes (a k-d tree) at the median
  SweepAndPrune // "sap": sort along the axis of largest spread and sweep
};

/** "all", "grid", "octree", "bsp", "sap". */
PARALLAXCOLLISION_EXPORT const char* broadPhaseName(BroadPhase method);
/** The inverse of broadPhaseName; throws parallax::Error naming the choices. */
PARALLAXCOLLISION_EXPORT BroadPhase parseBroadPhase(const std::string& name);
PARALLAXCOLLISION_EXPORT std::vector<BroadPhase> allBroadPhases();

struct BroadPhaseStats
{
  std::size_t BoxTests = 0; // box-box overlap tests made
};

/**
 * The pairs (i, j), i < j, of boxes that overlap (closed boxes: touching counts), sorted.
 *
 * Spatial subdivisions (grid, octree, bsp) put each box into every cell it overlaps and test
 * the pairs in each cell; a pair is reported only in the one cell that contains the lower
 * corner of the two boxes' intersection (the cells are half-open and partition space), so
 * the result has no duplicates and misses nothing. Empty boxes are never in a pair.
 */
PARALLAXCOLLISION_EXPORT std::vector<std::pair<int, int>> findOverlappingPairs(
  const std::vector<Aabb>& boxes,
  BroadPhase method,
  BroadPhaseStats* stats = nullptr);
} // namespace parallax

#endif
