// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef vtkPxPointCloudLODFilter_h
#define vtkPxPointCloudLODFilter_h

#include "ParallaxSpatialModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

class vtkCamera;

namespace parallax
{
class PointOctree;
}

/**
 * Level-of-detail display of a large point cloud: the points of any vtkPointSet are indexed
 * once in a parallax::PointOctree; each update picks, per octree node, the depth at which
 * the node's projected size from the camera falls below PixelThreshold pixels (one point per
 * such node, all points of leaves still larger) and culls nodes outside the view frustum.
 * The output is a vtkPolyData with the chosen points, one vertex cell each, and the input's
 * point data. A camera change re-selects without rebuilding the octree.
 */
class PARALLAXSPATIAL_EXPORT vtkPxPointCloudLODFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkPxPointCloudLODFilter* New();
  vtkTypeMacro(vtkPxPointCloudLODFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The camera (required). */
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  /**
   * Off (default): the camera is used as it is. On: its position and focal point are taken
   * relative to the input's bounding box, in units of its diagonal from its centre (position
   * (0, 0, 2) and focal point (0, 0, 0): looking down at the cloud from two diagonals above).
   */
  vtkSetMacro(CameraRelativeToBounds, bool);
  vtkGetMacro(CameraRelativeToBounds, bool);
  vtkBooleanMacro(CameraRelativeToBounds, bool);
  /** Viewport size in pixels (height sets the scale; width/height the frustum aspect). */
  vtkSetVector2Macro(ViewportSize, int);
  vtkGetVector2Macro(ViewportSize, int);
  /** Nodes smaller than this on screen become one point (default 2 pixels). */
  vtkSetClampMacro(PixelThreshold, double, 0.0, 1e6);
  vtkGetMacro(PixelThreshold, double);
  /** Skip nodes outside the camera's frustum (default on). */
  vtkSetMacro(FrustumCulling, bool);
  vtkGetMacro(FrustumCulling, bool);
  vtkBooleanMacro(FrustumCulling, bool);
  /**
   * At most this many output points (0, the default: no limit): nodes are then refined
   * largest on screen first until the budget is reached (PointOctree::View::PointBudget), so
   * the frame cost stays bounded however close the camera gets.
   */
  vtkSetClampMacro(PointBudget, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(PointBudget, vtkIdType);
  /** Points per octree leaf (default 32). */
  vtkSetClampMacro(LeafSize, int, 1, 1 << 20);
  vtkGetMacro(LeafSize, int);

  /** The octree of the last input (null before the first update). */
  const parallax::PointOctree* GetOctree() const { return this->Octree.get(); }

  vtkMTimeType GetMTime() override;

protected:
  vtkPxPointCloudLODFilter();
  ~vtkPxPointCloudLODFilter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inInfo,
    vtkInformationVector* outInfo) override;

  vtkCamera* Camera = nullptr;
  int ViewportSize[2] = { 1280, 720 };
  double PixelThreshold = 2.0;
  bool FrustumCulling = true;
  int LeafSize = 32;
  vtkIdType PointBudget = 0;
  bool CameraRelativeToBounds = false;

private:
  vtkPxPointCloudLODFilter(const vtkPxPointCloudLODFilter&) = delete;
  void operator=(const vtkPxPointCloudLODFilter&) = delete;

  std::unique_ptr<parallax::PointOctree> Octree;
  vtkMTimeType BuiltFrom = 0;
  int BuiltLeafSize = 0;
};

#endif
