// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxOctreeLeavesFilter_h
#define vtkPxOctreeLeavesFilter_h

#include "ParallaxSpatialModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

/**
 * The leaf boxes of vtkPxOctreeFilter's region octree as the single output, for pipelines
 * that take one output (the filter registry's "octree", the GUI's Filters menu): a closed
 * surface, an image or volume with a threshold, or a point cloud (partial = occupied). One
 * voxel (pixel for a quadtree) per leaf with the cell fields "state" (0 white, 1 black,
 * 2 partial) and "level"; white leaves are dropped unless KeepWhiteLeaves is on. The output's
 * field data holds the statistics: "white_leaves", "black_leaves", "partial_leaves",
 * "black_volume", "partial_volume", "depth_reached" (one value each).
 */
class PARALLAXSPATIAL_EXPORT vtkPxOctreeLeavesFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkPxOctreeLeavesFilter* New();
  vtkTypeMacro(vtkPxOctreeLeavesFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Maximum subdivision level (root = 0); default 5. */
  vtkSetClampMacro(MaxDepth, int, 0, 30);
  vtkGetMacro(MaxDepth, int);
  /** Images: voxels >= Threshold are inside (default 0.5). */
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  /** Keep the white (outside, empty) leaves too (default off). */
  vtkSetMacro(KeepWhiteLeaves, bool);
  vtkGetMacro(KeepWhiteLeaves, bool);
  vtkBooleanMacro(KeepWhiteLeaves, bool);

protected:
  vtkPxOctreeLeavesFilter() = default;
  ~vtkPxOctreeLeavesFilter() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inInfo,
    vtkInformationVector* outInfo) override;

  int MaxDepth = 5;
  double Threshold = 0.5;
  bool KeepWhiteLeaves = false;

private:
  vtkPxOctreeLeavesFilter(const vtkPxOctreeLeavesFilter&) = delete;
  void operator=(const vtkPxOctreeLeavesFilter&) = delete;
};

#endif
