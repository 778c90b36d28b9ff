// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxBSPDepthSortFilter_h
#define vtkPxBSPDepthSortFilter_h

#include "ParallaxSpatialModule.h"

#include <vtkPolyDataAlgorithm.h>

class vtkCamera;
class vtkPxBSPTree;

/**
 * Outputs the triangles of the input in exact back-to-front (painter's) order for an eye
 * point, from a BSP tree (vtkPxBSPTree), so translucent surfaces blend correctly without
 * depth peeling (seed II.8), also where polygons interpenetrate, which centroid sorting
 * (vtkDepthSortPolyData) gets wrong. Polygons are split where the tree needs it; each output
 * triangle carries the input's cell data of its source cell, "SourceCellId" and a cell
 * normal (the source polygon's orientation). The tree is rebuilt only when the input or the
 * build parameters change; a new eye or camera only re-traverses it.
 */
class PARALLAXSPATIAL_EXPORT vtkPxBSPDepthSortFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkPxBSPDepthSortFilter* New();
  vtkTypeMacro(vtkPxBSPDepthSortFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The eye point (used when no camera is set). */
  vtkSetVector3Macro(EyePosition, double);
  vtkGetVector3Macro(EyePosition, double);
  /**
   * Off (default): EyePosition is a point. On: it is relative to the input's bounding box, in
   * units of its diagonal from its centre ((0, 0, 2): two diagonals above the centre), so a
   * scene file can give a sensible eye for any data.
   */
  vtkSetMacro(EyeRelativeToBounds, bool);
  vtkGetMacro(EyeRelativeToBounds, bool);
  vtkBooleanMacro(EyeRelativeToBounds, bool);
  /** When set, the eye is the camera's position (in the input's coordinates). */
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);

  /** The tree (its parameters can be changed before an update). */
  vtkPxBSPTree* GetTree() { return this->Tree; }

  vtkMTimeType GetMTime() override;

protected:
  vtkPxBSPDepthSortFilter();
  ~vtkPxBSPDepthSortFilter() override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inInfo,
    vtkInformationVector* outInfo) override;

  double EyePosition[3] = { 0, 0, 1 };
  bool EyeRelativeToBounds = false;
  vtkCamera* Camera = nullptr;
  vtkPxBSPTree* Tree;
  vtkMTimeType BuiltFromInput = 0;
  vtkMTimeType BuiltFromTree = 0;

private:
  vtkPxBSPDepthSortFilter(const vtkPxBSPDepthSortFilter&) = delete;
  void operator=(const vtkPxBSPDepthSortFilter&) = delete;
};

#endif
