// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxRegionOctree_h
#define pxRegionOctree_h

#include "ParallaxSpatialModule.h"
#include "pxMeshInsideTest.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace parallax
{
/** The seed's three marks of a region octree cell (I.4.2 a). */
enum class OctreeState : std::uint8_t
{
  White = 0,  ///< entirely outside the object
  Black = 1,  ///< entirely inside the object
  Partial = 2 ///< on the boundary: subdivided until the maximum depth
};

PARALLAXSPATIAL_EXPORT const char* octreeStateName(OctreeState state);

/** An axis-aligned box (for a quadtree the z range is ignored). */
struct PARALLAXSPATIAL_EXPORT OctreeBox
{
  std::array<double, 3> Min{ { 0, 0, 0 } };
  std::array<double, 3> Max{ { 0, 0, 0 } };
};

/**
 * What a region octree is built from: marks one box white, black or partial. A classifier
 * may pass a list of candidates (e.g. the triangles that meet the parent box) down to the
 * children: parentCandidates is the parent's list (empty at the root: all), and the
 * classifier fills childCandidates for the box it classified.
 */
class PARALLAXSPATIAL_EXPORT RegionClassifier
{
public:
  virtual ~RegionClassifier() = default;
  /** 2 for a quadtree (image with one slice), 3 for an octree. */
  virtual int dimension() const { return 3; }
  virtual OctreeState classify(const OctreeBox& box,
    const std::vector<std::int64_t>* parentCandidates,
    std::vector<std::int64_t>& childCandidates) = 0;
};

/**
 * A closed triangle mesh. A box is partial when a triangle meets its open interior (separating
 * axis test; the three box-axis tests compare coordinates exactly, so faces lying in a cell
 * face do not make it partial, and the nine edge axes and the normal axis keep a tolerance
 * that can only turn a box partial, never hide a boundary). Otherwise the box lies on one side
 * of the surface and its centre decides, with exact predicates (MeshInsideTest).
 */
class PARALLAXSPATIAL_EXPORT MeshRegionClassifier : public RegionClassifier
{
public:
  /** mesh is merged and checked here; throws parallax::Error naming subject if not closed. */
  MeshRegionClassifier(const TriangleMesh& mesh, const std::string& subject);
  ~MeshRegionClassifier() override;
  OctreeState classify(const OctreeBox& box,
    const std::vector<std::int64_t>* parentCandidates,
    std::vector<std::int64_t>& childCandidates) override;
  const TriangleMesh& mesh() const { return this->Mesh; }
  /** The enclosed volume (divergence theorem; orientation-independent magnitude). */
  double enclosedVolume() const;

private:
  TriangleMesh Mesh;
  std::unique_ptr<MeshInsideTest> Inside;
};

/**
 * An image or volume: voxel (i,j,k) is inside when its value is >= Threshold. The octree
 * lives in index space, its cells are unions of voxels (each voxel covers its point +- half a
 * spacing); cells beyond the image are outside. A 3-D prefix sum of the inside voxels makes
 * each classification O(1). One slice (z dimension 1) gives a quadtree.
 */
class PARALLAXSPATIAL_EXPORT ImageRegionClassifier : public RegionClassifier
{
public:
  /** values: dims[0]*dims[1]*dims[2] samples, x fastest. */
  ImageRegionClassifier(const std::array<int, 3>& dims,
    const std::array<double, 3>& origin,
    const std::array<double, 3>& spacing,
    const std::function<double(std::int64_t)>& value,
    double threshold);
  int dimension() const override { return this->Dims[2] == 1 ? 2 : 3; }
  OctreeState classify(const OctreeBox& box,
    const std::vector<std::int64_t>* parentCandidates,
    std::vector<std::int64_t>& childCandidates) override;
  /** The cubic (square) domain of the octree: 2^levels voxels per side. */
  OctreeBox domain() const;
  /** The depth at which every cell is one voxel. */
  int voxelDepth() const { return this->Levels; }
  /** Number of inside voxels times the voxel volume (area in 2-D). */
  double insideMeasure() const;

private:
  std::int64_t count(const std::array<std::int64_t, 3>& lo,
    const std::array<std::int64_t, 3>& hi) const;
  std::array<int, 3> Dims;
  std::array<double, 3> Origin;
  std::array<double, 3> Spacing;
  int Levels = 0;
  std::vector<std::uint32_t> Prefix; // (nx+1)(ny+1)(nz+1) inclusive counts
};

/**
 * An implicit function f (negative inside) with a Lipschitz bound L (|f(a)-f(b)| <= L|a-b|;
 * 1 for signed distance functions): a box with centre c and half diagonal h is white when
 * f(c) > L h, black when f(c) < -L h, partial otherwise, so black cells are certainly inside
 * and white cells certainly outside. Corner samples of different sign also mark it partial.
 */
class PARALLAXSPATIAL_EXPORT ImplicitRegionClassifier : public RegionClassifier
{
public:
  ImplicitRegionClassifier(std::function<double(const double p[3])> f,
    double lipschitz,
    int dimension = 3);
  int dimension() const override { return this->Dimension; }
  OctreeState classify(const OctreeBox& box,
    const std::vector<std::int64_t>* parentCandidates,
    std::vector<std::int64_t>& childCandidates) override;

private:
  std::function<double(const double p[3])> F;
  double Lipschitz;
  int Dimension;
};

/** Leaf counts and measures of a region octree (volumes; areas for a quadtree). */
struct PARALLAXSPATIAL_EXPORT RegionOctreeStatistics
{
  std::int64_t Nodes = 0;
  std::int64_t WhiteLeaves = 0;
  std::int64_t BlackLeaves = 0;
  std::int64_t PartialLeaves = 0;
  int Depth = 0;            ///< deepest level reached (root = 0)
  double BlackVolume = 0;   ///< lower bound of the object's volume
  double PartialVolume = 0; ///< black + partial is the upper bound
  double DomainVolume = 0;
};

/**
 * A point cloud (no inside): a box is partial ("occupied") when it contains at least one point
 * (closed box, so a point on a shared face occupies both cells) and white (empty) otherwise;
 * there are no black cells. The partial leaves at the maximum depth are the cloud's occupancy
 * grid, their volume an upper bound of the space the cloud covers.
 */
class PARALLAXSPATIAL_EXPORT PointRegionClassifier : public RegionClassifier
{
public:
  /** xyz: 3 n coordinates (copied). */
  PointRegionClassifier(const double* xyz, std::size_t n);
  OctreeState classify(const OctreeBox& box,
    const std::vector<std::int64_t>* parentCandidates,
    std::vector<std::int64_t>& childCandidates) override;
  std::size_t size() const { return this->Points.size() / 3; }

private:
  std::vector<double> Points;
};

/**
 * The seed's region octree (quadtree in 2-D): the root box is classified; partial boxes are
 * divided into 2^dimension children, which are classified in turn, until every leaf is white
 * or black or MaxDepth is reached. Nodes are stored breadth-first; children of a node are
 * contiguous, in VTK's hyper tree order (child = ix + 2 iy + 4 iz).
 */
class PARALLAXSPATIAL_EXPORT RegionOctree
{
public:
  struct Node
  {
    OctreeBox Box;
    OctreeState State = OctreeState::White;
    std::uint8_t Level = 0;
    std::int64_t FirstChild = -1; ///< -1 for a leaf
  };

  /** Build over domain (made no smaller than given; for 2-D the z range is kept as is). */
  void build(const OctreeBox& domain, int maxDepth, RegionClassifier& classifier);

  const std::vector<Node>& nodes() const { return this->Nodes; }
  int dimension() const { return this->Dimension; }
  int childrenPerNode() const { return 1 << this->Dimension; }
  const RegionOctreeStatistics& statistics() const { return this->Stats; }
  /** Box measure: volume, or area for a quadtree. */
  double measure(const OctreeBox& box) const;

private:
  std::vector<Node> Nodes;
  int Dimension = 3;
  RegionOctreeStatistics Stats;
};

/** The cube centred on bounds with its largest extent (times 1 + padding). */
PARALLAXSPATIAL_EXPORT OctreeBox cubicDomain(const double bounds[6], double padding = 0.0);
} // namespace parallax

#endif
