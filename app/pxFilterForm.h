// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxFilterForm_h
#define pxFilterForm_h

#include "pxFilterRegistry.h"

#include <QWidget>

#include <functional>
#include <string>
#include <vector>

class QFormLayout;

namespace parallax
{
namespace gui
{
/**
 * The editor of a filter's properties, generated from its declaration (FilterEntry): a spin
 * box per number or integer, a check box per boolean, three spin boxes per vector, a combo box
 * per choice, a line edit per text. The same form serves the Apply Filter dialog and the
 * Properties panel of filter nodes; the declaration's ranges bound the spin boxes.
 */
class FilterForm : public QWidget
{
  Q_OBJECT

public:
  explicit FilterForm(QWidget* parent = nullptr);

  /** Show the properties of filter (no rows if it has none or is unknown). */
  void setFilter(const std::string& filter);
  const std::string& filter() const { return this->Filter; }
  /** Show values (missing ones take their defaults) without emitting edited(). */
  void setValues(const FilterParameters& values);
  /** The values shown, complete. */
  FilterParameters values() const;
  /** The editor widget of a property (tests), or nullptr. */
  QWidget* editor(const std::string& property) const;

signals:
  /** The user changed a value. */
  void edited();

private:
  void onEditorChanged();
  struct Row
  {
    FilterProperty Property;
    std::vector<QWidget*> Editors;
  };
  std::string Filter;
  std::vector<Row> Rows;
  QFormLayout* Form = nullptr;
  bool Updating = false;
};
} // namespace gui
} // namespace parallax

#endif
