// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxVolumePanel_h
#define pxVolumePanel_h

#include "pxExplorationSection.h"
#include "pxScene.h"

#include <QDockWidget>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <array>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class vtkCallbackCommand;
class vtkObject;

namespace parallax
{
namespace gui
{
class MainWindow;
class TransferFunctionEditor;

/**
 * The Volume dock (Tools > Volume and slices) for image data: volume rendering with the
 * presets ct-bone, ct-soft-tissue and mr and an editable transfer function (colour and
 * opacity points over the histogram), three orthogonal slice planes and an oblique one, and
 * window/level for the slices. Everything is the node's "exploration" section: each change is
 * an undo step (a slider or mouse drag is one), saved in the scene file, and
 * `parallax render scene.parallax.json` draws the same.
 *
 * With "Mouse: slices" on, a left drag on a slice in the view moves it along its normal
 * (redrawn live, one undo step on release) and a right drag changes window (horizontal) and
 * level (vertical); the camera keeps the other buttons.
 */
class VolumePanel : public QDockWidget
{
public:
  explicit VolumePanel(MainWindow& window);
  ~VolumePanel() override;

  /** Read the selected node's image data and section into the controls. */
  void refresh();
  /** The selected node's image (null if it is not image data). */
  vtkImageData* image() const { return this->Image; }

  QCheckBox* volumeBox() const { return this->VolumeOn; }
  QComboBox* presetBox() const { return this->Preset; }
  TransferFunctionEditor* editor() const { return this->Editor; }
  QCheckBox* sliceBox(int axis) const { return this->SliceOn[axis]; }
  QSlider* sliceSlider(int axis) const { return this->SliceAt[axis]; }
  QCheckBox* obliqueBox() const { return this->ObliqueOn; }
  QDoubleSpinBox* obliqueOrigin(int k) const { return this->Origin[k]; }
  QDoubleSpinBox* obliqueNormal(int k) const { return this->Normal[k]; }
  QCheckBox* windowLevelBox() const { return this->WindowLevelOn; }
  QDoubleSpinBox* windowBox() const { return this->Window; }
  QDoubleSpinBox* levelBox() const { return this->Level; }
  QCheckBox* mouseBox() const { return this->Mouse; }
  /** The interactor the mouse modes listen to (null when off). */
  vtkObject* observedInteractor() const { return this->Observed; }
  QLabel* statusLabel() const { return this->Status; }

  /** World position of a slider step (axis-aligned slices). */
  double slicePosition(int axis) const;
  /** Start a preset: the editor gets its points (absolute) and the volume is on. */
  void applyPreset(const QString& name);

  /**
   * Drag the slice under display position from (as the mouse does with "Mouse: slices" on):
   * false if no slice is there. Between begin and end the slice is redrawn live; end commits
   * one undo step.
   */
  bool beginSliceDrag(int x, int y);
  void dragSliceTo(int x, int y);
  void endSliceDrag();
  /** Window/level drag by a display offset (as the right mouse button does). */
  void beginWindowLevelDrag(int x, int y);
  void dragWindowLevelTo(int x, int y);
  void endWindowLevelDrag();

private:
  ExplorationSection currentSection() const;
  /** The section from the controls (keeping the colour settings) as one (merging) step. */
  void commit(const std::string& text, int gesture);
  void installMouse(bool on);
  static void onMouse(vtkObject* caller, unsigned long event, void* self, void* data);
  /** Index of the slice among the section's slices for a decoration prop, or -1. */
  int sliceOfProp(vtkObject* prop) const;

  MainWindow& Main;
  NodeId Node = NoNode;
  vtkSmartPointer<vtkImageData> Image;
  std::array<double, 2> Range{ 0.0, 1.0 };
  bool Updating = false;
  int Gesture = 0;

  QLabel* Status = nullptr;
  QCheckBox* VolumeOn = nullptr;
  QComboBox* Preset = nullptr;
  TransferFunctionEditor* Editor = nullptr;
  std::array<QCheckBox*, 3> SliceOn{};
  std::array<QSlider*, 3> SliceAt{};
  std::array<QLabel*, 3> SliceLabel{};
  QCheckBox* ObliqueOn = nullptr;
  std::array<QDoubleSpinBox*, 3> Origin{};
  std::array<QDoubleSpinBox*, 3> Normal{};
  QCheckBox* WindowLevelOn = nullptr;
  QDoubleSpinBox* Window = nullptr;
  QDoubleSpinBox* Level = nullptr;
  QCheckBox* Mouse = nullptr;

  vtkSmartPointer<vtkCallbackCommand> MouseCommand;
  vtkWeakPointer<vtkObject> Observed; // the interactor, which may go first at exit
  // A slice drag: which slice, where it started, its plane at the start.
  int DragSlice = -1;
  std::array<int, 2> DragFrom{ 0, 0 };
  SliceSpec DragStart;
  std::array<double, 3> DragPoint{ 0, 0, 0 }; // where the slice was grabbed (world)
  bool WindowLevelDrag = false;
  std::array<double, 2> WindowLevelStart{ 1.0, 0.0 };
};
} // namespace gui
} // namespace parallax

#endif
