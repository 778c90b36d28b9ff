// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxShadingPanel_h
#define pxShadingPanel_h

#include <QDockWidget>

#include <memory>
#include <string>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace parallax
{
class ClipPlaneDragger;
struct ClipPlane;
struct SceneChange;
struct ShadingSettings;

namespace gui
{
class MainWindow;

/**
 * The Shading dock (View > Panels > Shading): the scene's highlight term (Phong's R.V or
 * Blinn's N.H) and clipping planes, either the whole scene's or one object's ("Planes of";
 * the scene's and an object's together at most 6): enable, normal, d, flip, remove, add, and
 * "Drag" a plane in the 3D view with VTK's implicit plane widget (ClipPlaneDragger; one undo
 * step per drag). Every edit is an undoable change of the scene's shading section
 * (ShadingSettings, saved with the scene); the view shows the section through
 * applySceneShading after every change.
 */
class ShadingPanel : public QDockWidget
{
  Q_OBJECT
public:
  explicit ShadingPanel(MainWindow& window);
  ~ShadingPanel() override;

  QComboBox* highlightCombo() const { return this->Highlight; }
  QTableWidget* planeTable() const { return this->Planes; }
  QPushButton* addButton() const { return this->Add; }
  QComboBox* targetCombo() const { return this->Target; }

  /** Edit the planes of node name ("": the whole scene's); false for an unknown name. */
  bool setTarget(const std::string& name);
  /** "" (the whole scene) or the node name whose planes the table shows. */
  std::string target() const;
  /** Show the widget for plane row in the view (-1: none); false without such a row. */
  bool setDragged(int row);
  int dragged() const { return this->DraggedRow; }
  /** The widget of the dragged plane (always there; hidden while nothing is dragged). */
  ClipPlaneDragger& dragger() const { return *this->Dragger; }

  /** Add a plane n . x + d >= 0 (an undoable edit); false if 6 are there already. */
  bool addPlane(double nx, double ny, double nz, double d);
  void removePlane(int row);
  void flipPlane(int row);
  void setPlaneEnabled(int row, bool on);
  /** Set one value of a plane: column 1-3 the normal, 4 d. */
  void setPlaneValue(int row, int column, double value);

  /** Show the document's section in the main view (after every scene change). */
  void applyToView();

private:
  void refresh();
  void refreshTargets();
  bool store(ShadingSettings settings, const std::string& what);
  ShadingSettings current() const;
  /** The table's planes in s (the scene's or the target object's). */
  std::vector<ClipPlane>& planesOf(ShadingSettings& s) const;
  /** How many more planes the target can take (6 with the scene's or any object's). */
  int room(const ShadingSettings& s) const;
  void draggedTo(const ClipPlane& plane, bool finished);

  MainWindow& Window;
  QComboBox* Highlight = nullptr;
  QTableWidget* Planes = nullptr;
  QPushButton* Add = nullptr;
  QComboBox* Target = nullptr;
  QLabel* Status = nullptr;
  std::unique_ptr<ClipPlaneDragger> Dragger;
  int DraggedRow = -1;
  bool Dragging = false;
  int ListenerHandle = 0;
  int Gesture = 0;
  int LastKey = -1; // row * 8 + column of the last value edit (one undo step per gesture)
  bool Refreshing = false;
  bool Applied = false;        // the view shows a non-empty section
  bool LightsReplaced = false; // the section's lights replaced the view's light kit
};
} // namespace gui
} // namespace parallax

#endif
