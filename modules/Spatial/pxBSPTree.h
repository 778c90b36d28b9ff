// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxBSPTree_h
#define pxBSPTree_h

#include "ParallaxSpatialModule.h"
#include "pxMeshInsideTest.h"

#include <array>
#include <cstdint>
#include <vector>

namespace parallax
{
/**
 * A binary space partitioning tree over triangles (seed I.4.2 b) for exact painter's order.
 *
 * Autopartition: the splitting plane of a node is the plane of one of its polygons, chosen
 * among Candidates random polygons by the score SplitWeight * (polygons it splits) +
 * |front - back| (evaluated on at most ScoreSample polygons), which trades the number of
 * split polygons against the depth of the tree. A purely autopartitioning tree of a convex
 * cluster (every polygon in front of all others) degenerates into a chain of O(n^2) work, so
 * with FreePlanes free planes compete as well and win when they score better: with
 * SweepPlanes (default) planes across x, y, z and (PrincipalPlanes) the two main axes of the
 * sampled fragments' centres, each at the offset of least score among all offsets through an
 * extreme vertex of a sampled fragment (a sweep over the sorted extents, exact on the
 * sample: it finds the gaps between the two sides of a thin shell and the planes between rows
 * of a structured mesh); without, axis-aligned planes at the 35, 50 and 65 % quantiles of the
 * node's vertex coordinates (nine planes, the behaviour before 2026-12-12). In nodes of at
 * most SeparatorBelow fragments every polygon plane that splits at most SeparatorSplits
 * fragments is scored exactly (separators, see Options; the cheap cuts of a connected
 * surface, which random candidates miss). Straddling
 * polygons are split and every fragment is kept (convex polygons with the source triangle's id);
 * polygons in a node's plane are stored at the node. Vertices within Tolerance (relative to the
 * bounding-box diagonal; default 1e-6, above float precision, so float meshes' planar quads stay
 * whole) of a plane count as on it.
 *
 * Convex clusters: a node of at most ClusterBelow fragments in which every fragment has all
 * the others on one side of its plane (a piece of a convex or concave surface) is not split
 * further but kept as a cluster leaf. Such fragments need no mutual splitting: seen from any
 * eye, those whose plane has the eye on the others' side cannot hide each other nor any of the
 * rest, and the rest (facing the eye from outside) cannot be hidden by anything in the cluster,
 * so drawing the first group, then the second, is a painter's order (the segment from the eye
 * to a point of a fragment lies in the open half-space in which the occluder is not).
 *
 * Power leaves: a node of at most PowerBelow fragments in which every fragment has an empty
 * ball (see Options::PowerBelow) is kept as a power leaf, its fragments drawn by descending
 * power distance from the eye: each lies in its own cell of the balls' power diagram, and of
 * two fragments on one eye ray the nearer has the smaller power distance.
 *
 * backToFront(eye) walks the tree far side first: for any eye the fragments come out in an
 * order in which no fragment is hidden by one drawn before it (the painter's order).
 */
class PARALLAXSPATIAL_EXPORT BSPTree
{
public:
  struct Options
  {
    /**
     * 12 since the peel chains (8 before): whole turbine blade 1.72 fragments per input
     * instead of 1.80 (with peel chains at 8 candidates), in about the same time.
     */
    int Candidates = 12;
    /** 12 since the sweep planes (8 before): on the turbine blade 1.49 instead of 1.53. */
    double SplitWeight = 12.0;
    int ScoreSample = 200;
    /**
     * Large nodes score on more polygons: max(ScoreSample, SampleGrowth * sqrt(m)) of their
     * m polygons (0: always ScoreSample). A plane through a large smooth mesh splits only a
     * small share of it, which a small sample cannot see. Default 4 since the swept planes
     * (0 before): the sphere of 100,000 triangles then needs 1.018 fragments per triangle
     * instead of 1.031, for 4 % more build time.
     */
    double SampleGrowth = 4.0;
    /** Extra polygon-plane candidates per doubling of m above ScoreSample (0: Candidates). */
    double CandidateGrowth = 0.0;
    /**
     * Nodes with at most this many polygons try every polygon's plane (scored on all of
     * them) instead of Candidates random ones (0: never).
     */
    int ExhaustiveBelow = 0;
    /**
     * Nodes of at most this many fragments in convex position become cluster leaves (see
     * above; 0: never). The test is exact and costs O(m^2) only for nodes that pass a cheap
     * filter (no scored candidate plane has fragments on both sides).
     */
    int ClusterBelow = 256;
    bool FreePlanes = true;
    /**
     * With FreePlanes: the free planes' offsets come from an exact sweep over the sampled
     * fragments' extents (see above) instead of three quantiles of their vertices, and they
     * are scored before the polygon planes, whose counting then stops as soon as a candidate
     * cannot win (the same choice, less work).
     */
    bool SweepPlanes = true;
    /**
     * With FreePlanes: planes across the two main axes (covariance) of the node's sampled
     * fragments compete as well (with SweepPlanes: of their centres, at the swept offset; on
     * by default since then: on the turbine blade 1.49 instead of 1.54 fragments per input;
     * without SweepPlanes: of their vertices at the quantiles, 1.5 % fewer fragments for 40 %
     * more build time).
     */
    bool PrincipalPlanes = true;
    /**
     * Peel chains: when the chosen plane is a polygon's that splits nothing and leaves one
     * side empty (a peel: it takes the polygon and those in its plane off the node, typical
     * for nodes of 16-1,000 fragments of a connected surface, where any cut costs about
     * sqrt(m) splits), the child's other peels are found (a test stops at the first fragment
     * on each side) and become the planes of the next nodes without a search (a subset keeps
     * the property). Default on since 2026-12-13: whole turbine blade 1.72 instead of 1.74
     * fragments per input at 12 candidates, in two thirds of the time (2.0 s CPU, not 3.2).
     */
    bool PeelChains = true;
    /**
     * Separators (since 2026-12-13, round 3): nodes of at most this many fragments score the
     * plane of every polygon that splits at most SeparatorSplits fragments exactly (a count
     * stops at the next split fragment or when the plane cannot win; planes whose split
     * fragments reached the node whole are not counted again), instead of Candidates random
     * ones; random polygon candidates are then scored only if they split more, and the swept
     * planes only while no plane without a split and of imbalance <= SplitWeight is known.
     * On a connected surface these cheap cuts are rare and random candidates miss them:
     * blade decimated to 100,000 triangles 1.70 fragments per input instead of 1.77
     * (quadric) and 1.59 instead of 1.67 (DecimatePro), whole blade 1.65 instead of 1.72,
     * in about the same build time (0: never). 128 since round 4 (64 before; with
     * SeparatorSplits 1 and SeparatorSettleBelow): 1.64 and 1.52, whole blade 1.60.
     */
    int SeparatorBelow = 128;
    /**
     * Separators may split up to this many fragments (0 to 2). 1: 1.68 and 1.57 on the
     * decimated blades (whole blade 1.63) for 5-10 % more build time; 1 with SeparatorBelow
     * 128: 1.65 and 1.52 for 15-20 % more (round 3). Default 1 since round 4 (0 before),
     * which SeparatorSettleBelow made affordable; 2: 1.63 and 1.50 for 5-15 % more time.
     */
    int SeparatorSplits = 1;
    /**
     * In nodes with separators a swept free plane that splits fragments competes with its
     * score plus this (the greedy score overrates such cuts on a connected surface: 1 % fewer
     * fragments on the decimated blades at 8; the holes of blade-100k need the swept
     * planes, larger values lose there; 0: none).
     */
    double SeparatorFreeBias = 8.0;
    /**
     * Round 4 (2026-12-13): in nodes with separators of at most this many fragments, a
     * separator that splits nothing ends the search whatever its imbalance (before, and in
     * larger nodes: only with an imbalance of at most SplitWeight; the swept planes were tried
     * otherwise). On a connected surface the balanced free plane such a search found split
     * fragments or cut where later cuts cost more, and the sweeps were a quarter of the build
     * time: with the default separators (128, 1 split) the decimated blades need 1.64 and
     * 1.52 fragments per input instead of 1.65 and 1.52, blade-100k 1.43 instead of 1.44,
     * the decimated blades in 10-25 % less build time (blade-100k: none saved). In larger
     * nodes the balance matters more (separators and this rule in every node of the twisted
     * shell of the tests: 1,919 fragments, 43 % more than without separators; 0: never).
     */
    int SeparatorSettleBelow = 256;
    /**
     * Power leaves (2026-12-13): a node of at most this many fragments that is not a convex
     * cluster becomes a leaf drawn in order of power distance when every fragment has an
     * empty ball: a sphere through its source triangle's corners (with PowerWeightSweeps: in
     * which they have the power of their weights; centre on the triangle's axis, at most
     * PowerReach circumradii from its circumcentre) that no other fragment of
     * the node reaches into (exactly: power(v) >= the power of v with respect to its own
     * fragment's circle, the circumcircle without weights, for every vertex v of every other
     * fragment; within the tolerance: by at most 2 Tolerance r0 in power). Then each
     * fragment lies in its own cell of the power diagram of the balls, and a fragment that
     * hides another from an eye has the smaller power distance to it, so drawing the largest
     * power distance first is a painter's order (see backToFront). On a connected, nearly
     * Delaunay surface mesh most patches qualify, so the bumps of such a surface, which no
     * plane cuts cheaply, need no split (0: never).
     */
    int PowerBelow = 1024;
    /** The balls' centres lie at most this many circumradii from the circumcentre (> 0). */
    double PowerReach = 1e5;
    /**
     * Power weights (2026-12-13): sweeps of a local scheme that gives every mesh
     * point a weight w (|w| at most PowerWeightBound times its shortest edge squared) before
     * the build; each power leaf's ball then cuts its triangle's plane in the circle in which
     * the corners have the power w_i (a regular, weighted Delaunay, triangulation instead of
     * the Delaunay one; the circle's squared radius may be negative), so that triangles with
     * no empty ball through their corners get one. The scheme: diagonal Newton steps on the
     * squared violations of each triangle's constraints against the points near it (see
     * PowerWeightRing; a margin of 0.1 of its mean squared edge for those without a ball at
     * the start), each triangle's centre offset minimised first. The build checks every pair
     * exactly, whatever the weights. Default 10 sweeps: blade decimated to 100,000 triangles
     * 1.41 fragments per input instead of 1.53 (quadric) and 1.44 instead of 1.48
     * (DecimatePro), whole blade 1.30 instead of 1.46, blade-100k 1.31 instead of 1.32, the
     * sphere unchanged (1.009), for 30-70 ms of weights per 100,000 triangles, which the
     * smaller trees (half the nodes) about pay for (0: no weights, the balls through the
     * corners).
     */
    int PowerWeightSweeps = 10;
    double PowerWeightBound = 1;
    /**
     * The points each triangle's weight constraints take: 0 the corners opposite its edges
     * (default), 1 the points of all triangles around its corners (decimated blades 1.38 and
     * 1.44 at 5 sweeps, for twice the time of the weights), 2 those around these points as
     * well (no better, 5 times slower).
     */
    int PowerWeightRing = 0;
    double Tolerance = 1e-6;
    unsigned Seed = 1;
  };

  struct Fragment
  {
    std::uint32_t First = 0; ///< into vertices()
    std::uint32_t Count = 0;
    std::int64_t Source = -1; ///< the input triangle
  };

  struct Node
  {
    std::array<double, 4> Plane{ { 0, 0, 1, 0 } }; ///< n.x + d, n unit; front is > 0
    std::int32_t Front = -1;
    std::int32_t Back = -1;
    std::uint32_t First = 0; ///< into nodeFragments(): the fragments in this plane
    std::uint32_t Count = 0;
    bool FreePlane = false; ///< an axis-aligned plane, not a polygon's
    /**
     * A cluster leaf: no plane of its own (Plane is unused); its fragments' planes, oriented
     * with the other fragments of the cluster on the positive side, are clusterPlanes()[First
     * .. First + Count).
     */
    bool Cluster = false;
    /**
     * A power leaf: no plane of its own; its fragments' keys (2 c, r^2 - |c|^2 of their
     * balls: key(eye) = 2 c . eye + r^2 - |c|^2 = |eye|^2 - power distance) are
     * clusterPlanes()[First .. First + Count), and the fragments are drawn in ascending key.
     */
    bool Sorted = false;
  };

  /** Throws parallax::Error for non-finite points or bad indices. */
  void build(const TriangleMesh& mesh, const Options& options);
  void build(const TriangleMesh& mesh) { this->build(mesh, Options()); }

  const std::vector<Node>& nodes() const { return this->Nodes; }
  const std::vector<Fragment>& fragments() const { return this->Fragments; }
  const std::vector<std::array<double, 3>>& vertices() const { return this->Vertices; }
  const std::vector<std::uint32_t>& nodeFragments() const { return this->NodeFragments; }
  /**
   * Parallel to nodeFragments(): for fragments of cluster leaves their oriented plane, for
   * those of power leaves their key (see Node::Sorted).
   */
  const std::vector<std::array<double, 4>>& clusterPlanes() const { return this->ClusterPlanes; }
  /** Cluster leaves and the fragments in them. */
  std::size_t numberOfClusters() const { return this->Clusters; }
  std::size_t numberOfClusterFragments() const { return this->ClusterFragments; }
  /** Power leaves and the fragments in them. */
  std::size_t numberOfPowerLeaves() const { return this->PowerLeaves; }
  std::size_t numberOfPowerFragments() const { return this->PowerFragments; }
  /**
   * Power weights (see Options::PowerWeightSweeps): triangles with a feasible ball against the
   * points of their neighbourhood before and after the weights, and the seconds they took.
   */
  std::size_t numberOfLocallyFeasible(bool weighted) const
  {
    return weighted ? this->LocalFeasibleAfter : this->LocalFeasibleBefore;
  }
  double weightSeconds() const { return this->WeightSeconds; }
  /** Input triangles that were split at least once. */
  std::int64_t numberOfSplitPolygons() const { return this->SplitPolygons; }
  std::int64_t numberOfInputPolygons() const { return this->InputPolygons; }
  /** Deepest node level (root = 1; 0 for an empty tree). */
  int depth() const { return this->Depth; }

  /** Fragment ids, far to near as seen from eye (each fragment once). */
  void backToFront(const double eye[3], std::vector<std::uint32_t>& order) const;

private:
  std::vector<Node> Nodes;
  std::vector<Fragment> Fragments;
  std::vector<std::array<double, 3>> Vertices;
  std::vector<std::uint32_t> NodeFragments;
  std::vector<std::array<double, 4>> ClusterPlanes;
  std::size_t Clusters = 0;
  std::size_t ClusterFragments = 0;
  std::size_t PowerLeaves = 0;
  std::size_t PowerFragments = 0;
  std::size_t LocalFeasibleBefore = 0;
  std::size_t LocalFeasibleAfter = 0;
  double WeightSeconds = 0;
  std::int64_t SplitPolygons = 0;
  std::int64_t InputPolygons = 0;
  int Depth = 0;
};
} // namespace parallax

#endif
