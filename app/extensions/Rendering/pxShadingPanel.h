// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxShadingPanel_h
#define pxShadingPanel_h

#include <QDockWidget>

#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace parallax
{
struct SceneChange;
struct ShadingSettings;

namespace gui
{
class MainWindow;

/**
 * The Shading dock (View > Panels > Shading): the scene's highlight term (Phong's R.V or
 * Blinn's N.H) and its clipping planes (up to 6: enable, normal, d, flip, add, remove). Every
 * edit is an undoable change of the scene's shading section (ShadingSettings, saved with the
 * scene); the view shows the section through applySceneShading after every change.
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
  bool store(const ShadingSettings& settings, const std::string& what);
  ShadingSettings current() const;

  MainWindow& Window;
  QComboBox* Highlight = nullptr;
  QTableWidget* Planes = nullptr;
  QPushButton* Add = nullptr;
  QLabel* Status = nullptr;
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
