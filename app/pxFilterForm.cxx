// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxFilterForm.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax
{
namespace gui
{
namespace
{
double boundOf(double v, double fallback)
{
  return std::isfinite(v) && std::abs(v) < 1e15 ? v : fallback;
}

QDoubleSpinBox* numberBox(const FilterProperty& p, QWidget* parent)
{
  auto* box = new QDoubleSpinBox(parent);
  box->setDecimals(6);
  box->setRange(boundOf(p.Minimum, -1e15), boundOf(p.Maximum, 1e15));
  // A step of a tenth of a bounded range, else 0.1.
  const double span = box->maximum() - box->minimum();
  box->setSingleStep(span < 1e6 && span > 0 ? span / 20.0 : 0.1);
  box->setKeyboardTracking(false);
  return box;
}
} // namespace

FilterForm::FilterForm(QWidget* parent)
  : QWidget(parent)
  , Form(new QFormLayout(this))
{
  this->Form->setContentsMargins(0, 0, 0, 0);
}

void FilterForm::onEditorChanged()
{
  if (!this->Updating)
  {
    emit this->edited();
  }
}

void FilterForm::setFilter(const std::string& filter)
{
  this->Filter = filter;
  while (this->Form->rowCount() > 0)
  {
    this->Form->removeRow(0);
  }
  this->Rows.clear();
  const FilterEntry* entry = FilterRegistry::instance().find(filter);
  if (!entry)
  {
    return;
  }
  if (entry->Properties.empty())
  {
    this->Form->addRow(new QLabel(tr("This filter has no properties."), this));
  }
  for (const FilterProperty& p : entry->Properties)
  {
    Row row;
    row.Property = p;
    QWidget* field = nullptr;
    const QString name = QString::fromStdString(p.Name);
    switch (p.Kind)
    {
      case FilterProperty::Type::Number:
      {
        auto* box = numberBox(p, this);
        connect(box,
          QOverload<double>::of(&QDoubleSpinBox::valueChanged),
          this,
          &FilterForm::onEditorChanged);
        row.Editors.push_back(box);
        field = box;
        break;
      }
      case FilterProperty::Type::Integer:
      {
        auto* box = new QSpinBox(this);
        box->setRange(
          static_cast<int>(boundOf(p.Minimum, -1e9)), static_cast<int>(boundOf(p.Maximum, 1e9)));
        box->setKeyboardTracking(false);
        connect(
          box, QOverload<int>::of(&QSpinBox::valueChanged), this, &FilterForm::onEditorChanged);
        row.Editors.push_back(box);
        field = box;
        break;
      }
      case FilterProperty::Type::Boolean:
      {
        auto* check = new QCheckBox(this);
        connect(check, &QCheckBox::toggled, this, &FilterForm::onEditorChanged);
        row.Editors.push_back(check);
        field = check;
        break;
      }
      case FilterProperty::Type::Vector3:
      {
        auto* holder = new QWidget(this);
        auto* h = new QHBoxLayout(holder);
        h->setContentsMargins(0, 0, 0, 0);
        for (int i = 0; i < 3; ++i)
        {
          auto* box = numberBox(p, holder);
          box->setObjectName(QStringLiteral("filter_%1_%2").arg(name).arg(i));
          connect(box,
            QOverload<double>::of(&QDoubleSpinBox::valueChanged),
            this,
            &FilterForm::onEditorChanged);
          h->addWidget(box);
          row.Editors.push_back(box);
        }
        field = holder;
        break;
      }
      case FilterProperty::Type::Choice:
      {
        auto* combo = new QComboBox(this);
        for (const auto& c : p.Choices)
        {
          combo->addItem(QString::fromStdString(c));
        }
        connect(combo,
          QOverload<int>::of(&QComboBox::currentIndexChanged),
          this,
          &FilterForm::onEditorChanged);
        row.Editors.push_back(combo);
        field = combo;
        break;
      }
      case FilterProperty::Type::Text:
      {
        auto* edit = new QLineEdit(this);
        connect(edit, &QLineEdit::editingFinished, this, &FilterForm::onEditorChanged);
        row.Editors.push_back(edit);
        field = edit;
        break;
      }
    }
    if (row.Editors.size() == 1)
    {
      row.Editors.front()->setObjectName(QStringLiteral("filter_%1").arg(name));
    }
    field->setToolTip(QString::fromStdString(p.Help));
    this->Form->addRow(QString::fromStdString(p.Label.empty() ? p.Name : p.Label), field);
    this->Rows.push_back(std::move(row));
  }
  this->setValues({});
}

void FilterForm::setValues(const FilterParameters& given)
{
  const FilterParameters values = FilterRegistry::instance().complete(this->Filter, given);
  this->Updating = true;
  for (Row& row : this->Rows)
  {
    const FilterProperty& p = row.Property;
    switch (p.Kind)
    {
      case FilterProperty::Type::Number:
        static_cast<QDoubleSpinBox*>(row.Editors[0])->setValue(values.number(p.Name));
        break;
      case FilterProperty::Type::Integer:
        static_cast<QSpinBox*>(row.Editors[0])
          ->setValue(static_cast<int>(std::lround(values.number(p.Name))));
        break;
      case FilterProperty::Type::Boolean:
        static_cast<QCheckBox*>(row.Editors[0])->setChecked(values.number(p.Name) != 0.0);
        break;
      case FilterProperty::Type::Vector3:
      {
        const std::vector<double> v = values.numbers(p.Name);
        for (std::size_t i = 0; i < 3 && i < v.size(); ++i)
        {
          static_cast<QDoubleSpinBox*>(row.Editors[i])->setValue(v[i]);
        }
        break;
      }
      case FilterProperty::Type::Choice:
      {
        auto* combo = static_cast<QComboBox*>(row.Editors[0]);
        combo->setCurrentIndex(
          std::max(0, combo->findText(QString::fromStdString(values.string(p.Name)))));
        break;
      }
      case FilterProperty::Type::Text:
        static_cast<QLineEdit*>(row.Editors[0])
          ->setText(QString::fromStdString(values.string(p.Name)));
        break;
    }
  }
  this->Updating = false;
}

FilterParameters FilterForm::values() const
{
  FilterParameters out;
  for (const Row& row : this->Rows)
  {
    const FilterProperty& p = row.Property;
    switch (p.Kind)
    {
      case FilterProperty::Type::Number:
        out.Numbers[p.Name] = { static_cast<QDoubleSpinBox*>(row.Editors[0])->value() };
        break;
      case FilterProperty::Type::Integer:
        out.Numbers[p.Name] = { static_cast<double>(
          static_cast<QSpinBox*>(row.Editors[0])->value()) };
        break;
      case FilterProperty::Type::Boolean:
        out.Numbers[p.Name] = { static_cast<QCheckBox*>(row.Editors[0])->isChecked() ? 1.0 : 0.0 };
        break;
      case FilterProperty::Type::Vector3:
      {
        std::vector<double> v;
        for (QWidget* w : row.Editors)
        {
          v.push_back(static_cast<QDoubleSpinBox*>(w)->value());
        }
        out.Numbers[p.Name] = v;
        break;
      }
      case FilterProperty::Type::Choice:
        out.Strings[p.Name] = static_cast<QComboBox*>(row.Editors[0])->currentText().toStdString();
        break;
      case FilterProperty::Type::Text:
        out.Strings[p.Name] = static_cast<QLineEdit*>(row.Editors[0])->text().toStdString();
        break;
    }
  }
  return out;
}

QWidget* FilterForm::editor(const std::string& property) const
{
  for (const Row& row : this->Rows)
  {
    if (row.Property.Name == property)
    {
      return row.Editors.front();
    }
  }
  return nullptr;
}
} // namespace gui
} // namespace parallax
