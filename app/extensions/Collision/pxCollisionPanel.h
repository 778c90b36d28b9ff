// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCollisionPanel_h
#define pxCollisionPanel_h

#include <QDockWidget>
#include <QPoint>
#include <QPointer>
#include <QWidget>

#include "pxAabb.h"
#include "pxPose.h"
#include "pxRigidMotion.h"
#include "pxScene.h"

#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <set>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QEvent;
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
  /**
   * The open scene's own bodies (CollisionScene: its "extensions/collision" section, e.g.
   * data/demo/collision.parallax.json) moving in the demo actor while the scene's actors are
   * hidden; "Run demo" does this when the scene has that section. False (reported) when the
   * section is unusable.
   */
  bool startSceneDemo();
  void stopDemo();
  /** One demo frame now (the timer calls it); false when no demo runs. */
  bool stepDemo();
  vtkActor* demoActor() const;
  QSpinBox* demoObjectsBox() const { return this->DemoObjects; }

  /**
   * Drag mode (the "Drag objects" box): a left-button drag on a scene object in the 3D view
   * moves it in the plane through the picked point parallel to the screen (instead of turning
   * the camera). While detection is on, each mouse move goes only as far as the first
   * contact: conservative advancement (timeOfImpact) of the object's surface along the move
   * against every other visible surface, so it stops at the exact contact (within 1e-6 of
   * the object's size), not at the last placement that happened to be free. A right-button
   * drag (or Shift + left) turns the object about its centre around the view direction
   * (0.01 rad per pixel of horizontal motion), stopped at the first contact the same way
   * (conservative advancement with rotation). Both move the node by its transform: the
   * collision meshes stay in the objects' own coordinates and only their poses change.
   */
  QCheckBox* dragBox() const { return this->Drag; }
  /** Demo: keep the budget under overload by slowing the simulation (KeepBudget). */
  QCheckBox* keepBudgetBox() const { return this->KeepBudget; }
  /**
   * Move the node by the world displacement d, stopped at the first contact while detection
   * is on; returns the fraction of d that was applied (1 without contact).
   */
  double dragBy(NodeId id, const std::array<double, 3>& d);
  /**
   * Turn the node about its surface's centre by angle radians around the world axis (unit),
   * stopped at the first contact while detection is on; returns the fraction applied.
   */
  double rotateBy(NodeId id, const std::array<double, 3>& axis, double angle);
  /** How many collision meshes were built from the scene's surfaces so far (not per move). */
  std::size_t meshesBuilt() const { return this->MeshesBuilt; }

  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  struct Cached;
  void nodeChanged(NodeId id);
  void showDemo(std::unique_ptr<CollisionSimulation> simulation, bool resetCamera);
  /**
   * The visible scene surfaces: each mesh in its actor's own coordinates (cached per actor and
   * data) with its pose (the actor's rigid matrix); a matrix with scale or shear is baked into
   * the mesh instead (identity pose, cached per matrix).
   */
  void surfaces(std::vector<vtkActor*>& actors,
    std::vector<std::shared_ptr<CollisionMesh>>& meshes,
    std::vector<Pose>& poses);
  /** The first contact fraction of a's motion against every other surface (1: none). */
  double firstContact(vtkActor* moving, const RigidMotion& motion, const Aabb& swept);
  bool worldPointAt(const QPoint& widgetPosition,
    const std::array<double, 3>& depthOf,
    std::array<double, 3>& world) const;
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
  std::size_t MeshesBuilt = 0;
  QCheckBox* Drag;
  QCheckBox* KeepBudget;
  QPointer<QWidget> ViewWidget;  // the 3D view's widget, whose mouse events drag objects
  std::vector<vtkActor*> Hidden; // scene actors hidden by a scene demo
  struct DragState
  {
    NodeId Node = NoNode;
    std::array<double, 3> Start{};   // the picked world point
    std::array<double, 3> Applied{}; // world displacement applied so far
    bool Rotate = false;             // turning (right button or Shift) instead of moving
    Qt::MouseButton Button = Qt::NoButton;
    QPoint Last; // the last mouse position while turning
  } Dragging;
};
} // namespace gui
} // namespace parallax

#endif
