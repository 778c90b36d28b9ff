// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxColorPanel_h
#define pxColorPanel_h

#include <QDockWidget>

#include <vtkSmartPointer.h>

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

/**
 * The Colour dock (Tools > Colour by array): colour the selected object by one of its point or
 * cell arrays (component or magnitude) with a colour map, the data's or a custom range, a log
 * scale and a scalar bar, through the same ExplorationView as `parallax render --color-by`.
 * The colouring is a view setting: it is not saved in the scene and not undoable, and a
 * material edit of the object returns it to its material colour.
 */
class ColorPanel : public QDockWidget
{
public:
  explicit ColorPanel(MainWindow& window);
  ~ColorPanel() override;

  /** Fill the array list from the selected object. */
  void refresh();
  /** Colour the selected object as the controls say; false (reason in the status) if not. */
  bool apply();
  /** Back to the object's material colour; the scalar bar goes. */
  void clear();

  QComboBox* arrayBox() const { return this->Array; }
  QComboBox* mapBox() const { return this->Map; }
  QCheckBox* customRangeBox() const { return this->Custom; }
  QDoubleSpinBox* minimumBox() const { return this->Minimum; }
  QDoubleSpinBox* maximumBox() const { return this->Maximum; }
  QCheckBox* logBox() const { return this->Log; }
  QCheckBox* scalarBarBox() const { return this->Bar; }
  QLabel* statusLabel() const { return this->Status; }
  /** The scalar bar while one is shown, else null. */
  vtkProp* scalarBar() const;

private:
  MainWindow& Window;
  QComboBox* Array = nullptr;
  QComboBox* Map = nullptr;
  QCheckBox* Custom = nullptr;
  QDoubleSpinBox* Minimum = nullptr;
  QDoubleSpinBox* Maximum = nullptr;
  QCheckBox* Log = nullptr;
  QCheckBox* Bar = nullptr;
  QLabel* Status = nullptr;
  vtkSmartPointer<vtkProp> ScalarBar;
};
} // namespace gui
} // namespace parallax

#endif
