// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxOctreePanel_h
#define pxOctreePanel_h

#include <QDockWidget>

#include <vtkSmartPointer.h>

class QCheckBox;
class QLabel;
class QSpinBox;
class vtkActor;

namespace parallax
{
namespace gui
{
class MainWindow;

/**
 * The Octree dock (Tools > Octree of selected object): the region octree of the selected
 * closed surface at a chosen depth, drawn as translucent leaf boxes in the seed's colours
 * (black inside, orange partial, white outside on request) over the object, with the
 * statistics (leaves per state, the volume bounds).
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

  QSpinBox* depthBox() const { return this->Depth; }
  QLabel* statisticsLabel() const { return this->Statistics; }
  /** The boxes' actor while an octree is shown, else null. */
  vtkActor* octreeActor() const;

private:
  MainWindow& Window;
  QSpinBox* Depth = nullptr;
  QCheckBox* ShowWhite = nullptr;
  QLabel* Statistics = nullptr;
  vtkSmartPointer<vtkActor> Actor;
};
} // namespace gui
} // namespace parallax

#endif
