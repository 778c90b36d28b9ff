// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxColorPanel_h
#define pxColorPanel_h

#include <QDockWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class vtkProp;

namespace parallax
{
namespace gui
{
class MainWindow;
class TransferFunctionEditor;

/**
 * The Colour dock (Tools > Colour by array): colour the selected object by one of its point or
 * cell arrays (component or magnitude) with a colour map, the data's or a custom range, a log
 * scale and a scalar bar. The colouring is the node's "exploration" section
 * (ExplorationSection): an undoable edit, saved in the scene file and drawn by the scene
 * renderer, so `parallax render scene.parallax.json` shows it too.
 *
 * "Custom colour map" replaces the preset by an edited one (the section's transfer_function):
 * a TransferFunctionEditor over the histogram of the colour array, started from the preset
 * sampled at a few points (opacity 1). Checking the box, every edit (a drag: one) and unchecking
 * it (which removes the transfer_function) are each one undoable section edit.
 */
class ColorPanel : public QDockWidget
{
public:
  explicit ColorPanel(MainWindow& window);
  ~ColorPanel() override;

  /** Fill the array list from the selected object and the controls from its section. */
  void refresh();
  /** Colour the selected object as the controls say (one undo step); false (reason in the
   * status) if not. */
  bool apply();
  /** Back to the object's material colour (one undo step; volume and slices stay). */
  void clear();

  QComboBox* arrayBox() const { return this->Array; }
  QComboBox* mapBox() const { return this->Map; }
  QCheckBox* customRangeBox() const { return this->Custom; }
  /** "Range over all time steps" (of a time-varying file, such as a .pvd collection). */
  QCheckBox* overTimeBox() const { return this->OverTime; }
  QDoubleSpinBox* minimumBox() const { return this->Minimum; }
  QDoubleSpinBox* maximumBox() const { return this->Maximum; }
  QCheckBox* logBox() const { return this->Log; }
  QCheckBox* scalarBarBox() const { return this->Bar; }
  /** "Custom colour map" (disabled while the object is volume-rendered: the Volume dock's). */
  QCheckBox* customMapBox() const { return this->CustomMap; }
  /** The custom colour map's editor (shown while customMapBox() is checked). */
  TransferFunctionEditor* mapEditor() const { return this->Editor; }
  QLabel* statusLabel() const { return this->Status; }
  /** The selected object's scalar bar while one is shown, else null. */
  vtkProp* scalarBar() const;

private:
  /** apply() with an undo text and gesture (edits of one gesture merge). */
  bool commit(const std::string& text, int gesture);
  /** The editor's range and histogram from the colour array; with reset, its function too. */
  bool loadEditor(bool reset);

  MainWindow& Window;
  QComboBox* Array = nullptr;
  QComboBox* Map = nullptr;
  QCheckBox* Custom = nullptr;
  QCheckBox* OverTime = nullptr;
  int TimeSteps = 0;
  QDoubleSpinBox* Minimum = nullptr;
  QDoubleSpinBox* Maximum = nullptr;
  QCheckBox* Log = nullptr;
  QCheckBox* Bar = nullptr;
  QLabel* Status = nullptr;
  QCheckBox* CustomMap = nullptr;
  TransferFunctionEditor* Editor = nullptr;
  int Gesture = 0;
  bool Updating = false;
};
} // namespace gui
} // namespace parallax

#endif
