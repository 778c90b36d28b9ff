// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPropertiesPanel_h
#define pxPropertiesPanel_h

#include "pxScene.h"

#include <QElapsedTimer>
#include <QWidget>

#include <array>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;

namespace parallax
{
class SceneDocument;
struct SceneChange;

namespace gui
{
class FilterForm;
/**
 * The "Properties" dock: name, visibility, translate/rotate/scale and material of the
 * selected node. Every change goes through the SceneDocument (rename and visibility with its
 * own calls, transform and material as PropertyEditCommand), so it is undoable; one gesture
 * (a slider drag, a held spin-box arrow) is one undo step. The panel follows the document,
 * so undo and redo show up in it at once.
 */
class PropertiesPanel : public QWidget
{
  Q_OBJECT

public:
  explicit PropertiesPanel(SceneDocument& document, QWidget* parent = nullptr);
  ~PropertiesPanel() override;

  /** Show and edit this node (NoNode: nothing, the panel is disabled). */
  void setNode(NodeId id);
  NodeId node() const { return this->Current; }

  /** Apply a colour as if it had been picked in the colour dialog. */
  void setColor(const QColor& color);

  // The editors, for tests and accessibility tools.
  QLineEdit* nameEdit() const { return this->Name; }
  QCheckBox* visibleCheck() const { return this->Visible; }
  QDoubleSpinBox* translateBox(int axis) const { return this->Translate[axis]; }
  QDoubleSpinBox* rotateBox(int axis) const { return this->Rotate[axis]; }
  QDoubleSpinBox* scaleBox(int axis) const { return this->Scale[axis]; }
  QPushButton* colorButton() const { return this->Color; }
  QSlider* opacitySlider() const { return this->Opacity; }
  QComboBox* representationCombo() const { return this->Style; }
  /**
   * Phong's reflection coefficients (lecture III.1): 0 ambient ka, 1 diffuse kd (the scene's
   * shading section), 2 specular ks, 3 exponent n (the material).
   */
  QDoubleSpinBox* reflectionBox(int which) const { return this->Reflection[which]; }
  /** The generated editor of a filter node's properties (hidden for other nodes). */
  FilterForm* filterForm() const { return this->Filter; }

signals:
  /** An edit was refused; the text says why. */
  void editFailed(const QString& message);

private:
  void onSceneChanged(const SceneChange& change);
  void refresh();
  int gestureFor(const QObject* control);
  void editTransform(const QObject* control, int row, int axis, double value);
  void editMaterial(const QObject* control, const Material& look, const QString& what);
  void pickColor();
  void onNameEdited();
  void onVisibleToggled(bool on);
  void onOpacityChanged(int percent);
  void onStyleChosen(int index);
  void onFilterEdited();
  void editReflection(int which, double value);
  void refreshReflection(const Node& node);

  SceneDocument& Document;
  int ListenerHandle = 0;
  NodeId Current = NoNode;

  QLabel* Summary = nullptr;
  QGroupBox* NodeGroup = nullptr;
  QGroupBox* TransformGroup = nullptr;
  QGroupBox* MaterialGroup = nullptr;
  QLineEdit* Name = nullptr;
  QCheckBox* Visible = nullptr;
  QLabel* Shows = nullptr;
  std::array<QDoubleSpinBox*, 3> Translate{};
  std::array<QDoubleSpinBox*, 3> Rotate{};
  std::array<QDoubleSpinBox*, 3> Scale{};
  QLabel* MatrixNote = nullptr;
  QPushButton* Color = nullptr;
  QSlider* Opacity = nullptr;
  QLabel* OpacityValue = nullptr;
  QComboBox* Style = nullptr;
  std::array<QDoubleSpinBox*, 4> Reflection{};
  QGroupBox* FilterGroup = nullptr;
  QLabel* FilterHelp = nullptr;
  FilterForm* Filter = nullptr;

  // Gesture tracking for undo merging.
  int Gesture = 0;
  const QObject* LastControl = nullptr;
  NodeId LastNode = NoNode;
  QElapsedTimer LastEdit;
};
} // namespace gui
} // namespace parallax

#endif
