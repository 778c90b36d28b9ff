// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxBSPTree_h
#define vtkPxBSPTree_h

#include "ParallaxSpatialModule.h"

#include <vtkObject.h>

#include <memory>
#include <string>
#include <vector>

class vtkIdList;
class vtkPolyData;

namespace parallax
{
class BSPTree;
}

/**
 * An autopartition BSP tree over the polygons of a vtkPolyData (triangulated first), see
 * parallax::BSPTree for the split heuristic. BuildTree keeps the split fragments;
 * GetFragments writes them as polygons with the cell field "SourceCellId" (the input cell
 * each fragment comes from); BackToFront gives the fragment ids in exact
 * painter's order for an eye point.
 */
class PARALLAXSPATIAL_EXPORT vtkPxBSPTree : public vtkObject
{
public:
  static vtkPxBSPTree* New();
  vtkTypeMacro(vtkPxBSPTree, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Random polygon planes tried per node (default 12 since the peel chains, 8 before). */
  vtkSetClampMacro(Candidates, int, 1, 1000);
  vtkGetMacro(Candidates, int);
  /**
   * Weight of one split polygon against one polygon of imbalance (default 12, the default of
   * parallax::BSPTree::Options since the swept free planes; 8 before).
   */
  vtkSetClampMacro(SplitWeight, double, 0.0, 1e9);
  vtkGetMacro(SplitWeight, double);
  /**
   * Let free planes (axis-aligned and across the main axes, at swept offsets) compete with
   * polygon planes (default on).
   */
  vtkSetMacro(FreePlanes, bool);
  vtkGetMacro(FreePlanes, bool);
  vtkBooleanMacro(FreePlanes, bool);
  /**
   * Nodes of at most this many fragments in convex position become cluster leaves, drawn
   * without splitting (parallax::BSPTree::Options::ClusterBelow; default 256, 0: never).
   */
  vtkSetClampMacro(ClusterBelow, int, 0, VTK_INT_MAX);
  vtkGetMacro(ClusterBelow, int);
  /**
   * Nodes of at most this many fragments score every polygon plane that splits at most one
   * fragment exactly (parallax::BSPTree::Options::SeparatorBelow; default 128 since
   * 2026-12-13 round 4, 64 before; 0: never).
   */
  vtkSetClampMacro(SeparatorBelow, int, 0, VTK_INT_MAX);
  vtkGetMacro(SeparatorBelow, int);
  /**
   * Nodes of at most this many fragments whose fragments all have an empty ball (each lies in
   * its own cell of a power diagram) become power leaves, drawn in order of power distance
   * without splitting (parallax::BSPTree::Options::PowerBelow; default 1024 since
   * 2026-12-13; 0: never).
   */
  vtkSetClampMacro(PowerBelow, int, 0, VTK_INT_MAX);
  vtkGetMacro(PowerBelow, int);
  /**
   * Sweeps of the power weights that give more triangles an empty ball
   * (parallax::BSPTree::Options::PowerWeightSweeps; default 10, 0: the balls through the
   * corners).
   */
  vtkSetClampMacro(PowerWeightSweeps, int, 0, 1000);
  vtkGetMacro(PowerWeightSweeps, int);
  /**
   * Vertices closer to a plane than Tolerance times the bounding-box diagonal count as on it
   * (default 1e-6). Larger values (1e-4) split far fewer nearly coplanar neighbours of smooth
   * meshes, at the price of an order that is exact only up to that depth difference.
   */
  vtkSetClampMacro(Tolerance, double, 0.0, 0.1);
  vtkGetMacro(Tolerance, double);
  /** Seed of the candidate sampling (default 1: builds are reproducible). */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);

  /**
   * Build from the polygons (and strips) of input; returns false otherwise, with the reason in
   * GetErrorMessage() (no VTK error event: callers report it).
   */
  bool BuildTree(vtkPolyData* input);

  vtkIdType GetNumberOfNodes() const;
  vtkIdType GetNumberOfFragments() const;
  vtkIdType GetNumberOfInputPolygons() const;
  /** Input triangles split at least once. */
  vtkIdType GetNumberOfSplitPolygons() const;
  int GetDepth() const;
  /** Seconds the last build took. */
  double GetBuildTime() const { return this->BuildSeconds; }

  /** Fragment ids, far to near from eye. */
  void BackToFront(const double eye[3], vtkIdList* fragments) const;
  /** The fragments as polygons (point ids per fragment in fragment order). */
  void GetFragments(vtkPolyData* output) const;
  /** The input cell of a fragment (after triangulation: the original polygon id). */
  vtkIdType GetSourceCell(vtkIdType fragment) const;

  const parallax::BSPTree& GetTree() const { return *this->Tree; }
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkPxBSPTree();
  ~vtkPxBSPTree() override;

  int Candidates = 12;
  double SplitWeight = 12.0;
  bool FreePlanes = true;
  int ClusterBelow = 256;
  int SeparatorBelow = 128;
  int PowerBelow = 1024;
  int PowerWeightSweeps = 10;
  unsigned int Seed = 1;
  double Tolerance = 1e-6;

private:
  vtkPxBSPTree(const vtkPxBSPTree&) = delete;
  void operator=(const vtkPxBSPTree&) = delete;

  std::unique_ptr<parallax::BSPTree> Tree;
  std::vector<vtkIdType> TriangleToCell;
  double BuildSeconds = 0;
  std::string ErrorMessage;
};

#endif
