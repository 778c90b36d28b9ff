// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCollisionPanel_h
#define pxCollisionPanel_h

#include <QDockWidget>

#include "pxScene.h"

#include <vtkSmartPointer.h>

#include <map>
#include <memory>
#include <set>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTimer;
class vtkActor;
class vtkPolyData;

namespace parallax
{
class CollisionMesh;
class CollisionSimulation;

namespace gui
{
class MainWindow;

/**
 * The Collision dock: collision detection on or off for the open scene. While on, every
 * rendered frame the surfaces of the visible scene objects (in world coordinates) go through
 * the selected broad phase and the exact narrow phase (interruptible under a budget, when one
 * is set); colliding objects get a red overlay of their intersecting triangles. The label shows
 * the broad phase, the pairs tested, the colliding pairs and the time per frame.
 */
class CollisionPanel : public QDockWidget
{
public:
  explicit CollisionPanel(MainWindow& window);
  ~CollisionPanel() override;

  /**
   * Run detection on the scene now; returns the number of colliding pairs. Remembers each
   * object that collides with nothing as its last collision-free placement: while detection
   * is on, an edit that moves an object into contact (a drag, the properties panel) is taken
   * back to that placement, so a dragged object stops at contact instead of passing through.
   */
  int detect();
  void clear();

  QCheckBox* enabledBox() const { return this->Enabled; }
  QComboBox* broadPhaseBox() const { return this->Method; }
  QDoubleSpinBox* budgetBox() const { return this->Budget; }
  QLabel* statisticsLabel() const { return this->Statistics; }
  /** The highlight actors of the last detection (one per colliding object). */
  const std::vector<vtkSmartPointer<vtkActor>>& highlights() const { return this->Highlights; }

  /**
   * The time-critical demo: objects moving bodies (CollisionSimulation's generated scene) with
   * the selected broad phase and budget, one simulation frame per 16 ms timer tick, colliding
   * bodies in red. Drawn as one actor beside the scene (the scene itself is not changed).
   */
  void startDemo(int objects);
  void stopDemo();
  /** One demo frame now (the timer calls it); false when no demo runs. */
  bool stepDemo();
  vtkActor* demoActor() const;
  QSpinBox* demoObjectsBox() const { return this->DemoObjects; }

private:
  struct Cached;
  void nodeChanged(NodeId id);
  MainWindow& Window;
  std::map<NodeId, TransformSpec> LastFree;
  std::set<vtkActor*> CollidingActors;
  bool Reverting = false;
  QCheckBox* Enabled;
  QComboBox* Method;
  QDoubleSpinBox* Budget;
  QLabel* Statistics;
  QSpinBox* DemoObjects;
  QPushButton* DemoButton;
  QLabel* DemoStatistics;
  QTimer* DemoTimer;
  std::unique_ptr<CollisionSimulation> Demo;
  vtkSmartPointer<vtkActor> DemoActor;
  std::vector<vtkSmartPointer<vtkActor>> Highlights;
  std::map<vtkActor*, std::shared_ptr<Cached>> Cache;
  bool Busy = false;
};
} // namespace gui
} // namespace parallax

#endif
