// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxOctreePanel_h
#define pxOctreePanel_h

#include <QDockWidget>

#include "vtkPxBSPDepthSortFilter.h"
#include "vtkPxPointCloudLODFilter.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class vtkObject;

namespace parallax
{
namespace gui
{
class MainWindow;

/**
 * The Spatial dock (Tools > Octree of selected object):
 *
 * - Octree: the region octree of the selected object at a chosen depth, drawn as translucent
 *   leaf boxes in the seed's colours (black inside, orange partial, white outside on request)
 *   over the object, with the statistics. A closed surface, an image or volume (voxels >= the
 *   threshold are inside; the threshold starts at the middle of the data range) or a point
 *   cloud (partial = occupied cells).
 * - Level of detail: the selected point cloud drawn through its point octree
 *   (vtkPxPointCloudLODFilter), re-selected live whenever the camera moves.
 * - BSP: the split planes of the selected surface's BSP tree down to a level, each clipped to
 *   its cell, and the surface drawn translucent in the tree's back-to-front order for the
 *   current eye (re-sorted whenever the camera moves), without depth peeling.
 */
class OctreePanel : public QDockWidget
{
public:
  explicit OctreePanel(MainWindow& window);
  ~OctreePanel() override;

  /** Build and show the octree of the selected object; false (reason in the label) if not. */
  bool showOctree(int depth);
  /** Remove the octree boxes from the view. */
  void clear();

  /** Point-cloud level of detail for the selected cloud on/off; false (reason) if refused. */
  bool setLevelOfDetail(bool on);
  /** Show the BSP split planes of the selected surface down to levels (root = 1). */
  bool showSplitPlanes(int levels);
  void clearSplitPlanes();
  /** Draw the selected surface translucent in BSP order (on) or as before (off). */
  bool setBspTranslucency(bool on);

  QSpinBox* depthBox() const { return this->Depth; }
  QDoubleSpinBox* thresholdBox() const { return this->Threshold; }
  QLabel* statisticsLabel() const { return this->Statistics; }
  QLabel* lodLabel() const { return this->LodStatus; }
  QLabel* bspLabel() const { return this->BspStatus; }
  /** The boxes' actor while an octree is shown, else null. */
  vtkActor* octreeActor() const;
  vtkActor* lodActor() const { return this->LodActor; }
  vtkPxPointCloudLODFilter* lodFilter() const { return this->Lod; }
  vtkActor* planesActor() const { return this->PlanesActor; }
  vtkActor* bspActor() const { return this->BspActor; }
  vtkPxBSPDepthSortFilter* bspFilter() const { return this->Sorter; }

private:
  /** Camera moved: the LOD camera and the BSP eye follow (in the objects' own frames). */
  static void onCameraModified(vtkObject* caller, unsigned long, void* client, void*);
  void followCamera();
  void observeCamera(bool on);

  MainWindow& Window;
  QSpinBox* Depth = nullptr;
  QDoubleSpinBox* Threshold = nullptr;
  bool ThresholdEdited = false;
  QCheckBox* ShowWhite = nullptr;
  QLabel* Statistics = nullptr;
  vtkSmartPointer<vtkActor> Actor;

  QCheckBox* LodEnabled = nullptr;
  QDoubleSpinBox* LodPixels = nullptr;
  QSpinBox* LodBudget = nullptr;
  QLabel* LodStatus = nullptr;
  vtkSmartPointer<vtkActor> LodActor;
  vtkSmartPointer<vtkActor> LodHidden; // the cloud's own actor while LOD is on
  vtkSmartPointer<vtkPxPointCloudLODFilter> Lod;
  vtkSmartPointer<vtkCamera> LodCamera;

  QSpinBox* BspLevels = nullptr;
  QCheckBox* BspTranslucent = nullptr;
  QLabel* BspStatus = nullptr;
  vtkSmartPointer<vtkActor> PlanesActor;
  vtkSmartPointer<vtkActor> BspActor;
  vtkSmartPointer<vtkActor> BspHidden;
  vtkSmartPointer<vtkPxBSPDepthSortFilter> Sorter;

  vtkSmartPointer<vtkCallbackCommand> CameraObserver;
  vtkSmartPointer<vtkRenderer> ObservedRenderer;
  unsigned long ObserverTag = 0;
};
} // namespace gui
} // namespace parallax

#endif
