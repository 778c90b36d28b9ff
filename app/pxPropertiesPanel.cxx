// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPropertiesPanel.h"

#include "pxExtensionEditCommand.h"
#include "pxFilterForm.h"
#include "pxFilterRegistry.h"
#include "pxPropertyEditCommand.h"
#include "pxSceneDocument.h"
#include "pxShadingSettings.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStringList>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace gui
{
namespace
{
/** Edits of one control less than this far apart are one gesture (one undo step). */
constexpr qint64 GestureGapMs = 1000;

enum TransformRow
{
  TranslateRow = 0,
  RotateRow = 1,
  ScaleRow = 2
};

QDoubleSpinBox* makeSpinBox(double min, double max, double step, int decimals, QWidget* parent)
{
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(min, max);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  box->setKeyboardTracking(false); // typed values apply on Enter or focus change
  box->setAccelerated(true);
  box->setMinimumWidth(66); // the range alone would ask for much more
  return box;
}

QColor toQColor(const std::array<double, 3>& c)
{
  auto clamp = [](double v) { return std::isfinite(v) ? std::min(1.0, std::max(0.0, v)) : 0.0; };
  return QColor::fromRgbF(clamp(c[0]), clamp(c[1]), clamp(c[2]));
}

QIcon swatch(const QColor& color)
{
  QPixmap pixmap(18, 18);
  pixmap.fill(color);
  QPainter painter(&pixmap);
  painter.setPen(Qt::black);
  painter.drawRect(0, 0, 17, 17);
  return QIcon(pixmap);
}
} // namespace

PropertiesPanel::PropertiesPanel(SceneDocument& document, QWidget* parent)
  : QWidget(parent)
  , Document(document)
{
  this->setObjectName("PropertiesPanel");
  auto* layout = new QVBoxLayout(this);

  this->Summary = new QLabel(this);
  this->Summary->setWordWrap(true);
  layout->addWidget(this->Summary);

  // Node
  this->NodeGroup = new QGroupBox(tr("Node"), this);
  auto* nodeForm = new QFormLayout(this->NodeGroup);
  this->Name = new QLineEdit(this->NodeGroup);
  this->Name->setObjectName("NameEdit");
  this->Visible = new QCheckBox(tr("Visible"), this->NodeGroup);
  this->Visible->setObjectName("VisibleCheck");
  this->Shows = new QLabel(this->NodeGroup);
  this->Shows->setTextInteractionFlags(Qt::TextSelectableByMouse);
  this->Shows->setWordWrap(true);
  nodeForm->addRow(tr("Name"), this->Name);
  nodeForm->addRow(QString(), this->Visible);
  nodeForm->addRow(tr("Shows"), this->Shows);
  layout->addWidget(this->NodeGroup);

  // Transform
  this->TransformGroup = new QGroupBox(tr("Transform (relative to the parent)"), this);
  auto* grid = new QGridLayout(this->TransformGroup);
  const char* axes[3] = { "X", "Y", "Z" };
  for (int a = 0; a < 3; ++a)
  {
    auto* header = new QLabel(QString::fromLatin1(axes[a]), this->TransformGroup);
    header->setAlignment(Qt::AlignCenter);
    grid->addWidget(header, 0, a + 1);
  }
  const QString rowNames[3] = { tr("Translate"), tr("Rotate (°)"), tr("Scale") };
  for (int row = 0; row < 3; ++row)
  {
    grid->addWidget(new QLabel(rowNames[row], this->TransformGroup), row + 1, 0);
    for (int a = 0; a < 3; ++a)
    {
      QDoubleSpinBox* box = nullptr;
      switch (row)
      {
        case TranslateRow:
          box = makeSpinBox(-1e6, 1e6, 0.1, 4, this->TransformGroup);
          this->Translate[a] = box;
          break;
        case RotateRow:
          box = makeSpinBox(-360.0, 360.0, 5.0, 2, this->TransformGroup);
          box->setWrapping(true);
          this->Rotate[a] = box;
          break;
        default:
          box = makeSpinBox(1e-6, 1e6, 0.1, 4, this->TransformGroup);
          this->Scale[a] = box;
          break;
      }
      box->setObjectName(QString("%1%2").arg(row == TranslateRow ? "Translate"
                                             : row == RotateRow  ? "Rotate"
                                                                 : "Scale",
        QString::fromLatin1(axes[a])));
      grid->addWidget(box, row + 1, a + 1);
      connect(box,
        QOverload<double>::of(&QDoubleSpinBox::valueChanged),
        this,
        [this, box, row, a](double value) { this->editTransform(box, row, a, value); });
    }
  }
  this->MatrixNote =
    new QLabel(tr("This node's transform is an explicit matrix in the scene file; edit it there."),
      this->TransformGroup);
  this->MatrixNote->setWordWrap(true);
  grid->addWidget(this->MatrixNote, 4, 0, 1, 4);
  layout->addWidget(this->TransformGroup);

  // Material
  this->MaterialGroup = new QGroupBox(tr("Material"), this);
  auto* materialForm = new QFormLayout(this->MaterialGroup);
  this->Color = new QPushButton(this->MaterialGroup);
  this->Color->setObjectName("ColorButton");
  this->Color->setToolTip(tr("Choose the node's colour"));
  auto* opacityRow = new QHBoxLayout;
  this->Opacity = new QSlider(Qt::Horizontal, this->MaterialGroup);
  this->Opacity->setObjectName("OpacitySlider");
  this->Opacity->setRange(0, 100);
  this->Opacity->setPageStep(10);
  this->OpacityValue = new QLabel(this->MaterialGroup);
  this->OpacityValue->setMinimumWidth(40);
  opacityRow->addWidget(this->Opacity, 1);
  opacityRow->addWidget(this->OpacityValue);
  this->Style = new QComboBox(this->MaterialGroup);
  this->Style->setObjectName("RepresentationCombo");
  this->Style->addItem(tr("Points"), static_cast<int>(Representation::Points));
  this->Style->addItem(tr("Wireframe"), static_cast<int>(Representation::Wireframe));
  this->Style->addItem(tr("Surface"), static_cast<int>(Representation::Surface));
  this->Style->addItem(
    tr("Surface with edges"), static_cast<int>(Representation::SurfaceWithEdges));
  materialForm->addRow(tr("Colour"), this->Color);
  materialForm->addRow(tr("Opacity"), opacityRow);
  materialForm->addRow(tr("Representation"), this->Style);
  // Phong's reflection model: ka and kd in the scene's shading section, ks and n in the
  // material (both saved with the scene, both undoable).
  const char* const reflectionNames[4] = {
    "AmbientBox", "DiffuseBox", "SpecularBox", "SpecularPowerBox"
  };
  const QString reflectionLabels[4] = {
    tr("Ambient ka"), tr("Diffuse kd"), tr("Specular ks"), tr("Exponent n")
  };
  for (int i = 0; i < 4; ++i)
  {
    auto* box = new QDoubleSpinBox(this->MaterialGroup);
    box->setObjectName(reflectionNames[i]);
    box->setRange(0.0, i == 3 ? 128.0 : 1.0);
    box->setDecimals(i == 3 ? 1 : 3);
    box->setSingleStep(i == 3 ? 1.0 : 0.05);
    box->setKeyboardTracking(false);
    materialForm->addRow(reflectionLabels[i], box);
    connect(box,
      QOverload<double>::of(&QDoubleSpinBox::valueChanged),
      this,
      [this, i](double value) { this->editReflection(i, value); });
    this->Reflection[static_cast<std::size_t>(i)] = box;
  }
  layout->addWidget(this->MaterialGroup);

  // Filter: an editor generated from the filter's declared properties.
  this->FilterGroup = new QGroupBox(tr("Filter"), this);
  this->FilterGroup->setObjectName("FilterGroup");
  auto* filterLayout = new QVBoxLayout(this->FilterGroup);
  this->FilterHelp = new QLabel(this->FilterGroup);
  this->FilterHelp->setWordWrap(true);
  this->Filter = new FilterForm(this->FilterGroup);
  this->Filter->setObjectName("FilterForm");
  filterLayout->addWidget(this->FilterHelp);
  filterLayout->addWidget(this->Filter);
  layout->addWidget(this->FilterGroup);
  connect(this->Filter, &FilterForm::edited, this, &PropertiesPanel::onFilterEdited);
  layout->addStretch(1);

  connect(this->Name, &QLineEdit::editingFinished, this, &PropertiesPanel::onNameEdited);
  connect(this->Visible, &QCheckBox::toggled, this, &PropertiesPanel::onVisibleToggled);
  connect(this->Color, &QPushButton::clicked, this, &PropertiesPanel::pickColor);
  connect(this->Opacity, &QSlider::valueChanged, this, &PropertiesPanel::onOpacityChanged);
  connect(this->Opacity, &QSlider::sliderPressed, this, [this]() { this->LastControl = nullptr; });
  connect(
    this->Style, QOverload<int>::of(&QComboBox::activated), this, &PropertiesPanel::onStyleChosen);

  this->ListenerHandle =
    this->Document.addListener([this](const SceneChange& change) { this->onSceneChanged(change); });
  this->refresh();
}

PropertiesPanel::~PropertiesPanel()
{
  this->Document.removeListener(this->ListenerHandle);
}

void PropertiesPanel::setNode(NodeId id)
{
  this->Current = this->Document.scene().find(id) ? id : NoNode;
  this->LastControl = nullptr;
  this->refresh();
}

void PropertiesPanel::onSceneChanged(const SceneChange& change)
{
  switch (change.What)
  {
    case SceneChange::Kind::Reset:
    case SceneChange::Kind::Structure:
      if (!this->Document.scene().find(this->Current))
      {
        this->Current = NoNode;
      }
      this->refresh();
      break;
    case SceneChange::Kind::Node:
      if (change.Id == this->Current)
      {
        this->refresh();
      }
      break;
    case SceneChange::Kind::Settings:
      // ka and kd live in the scene's shading section (a settings change, e.g. their undo).
      if (const Node* node = this->Document.scene().find(this->Current))
      {
        this->refreshReflection(*node);
      }
      break;
  }
}

void PropertiesPanel::onFilterEdited()
{
  const Node* node = this->Document.scene().find(this->Current);
  if (!node || node->Object.Type != ObjectSpec::Kind::Filter)
  {
    return;
  }
  ObjectSpec object = node->Object;
  object.FilterParams = this->Filter->values();
  const std::string problem =
    FilterRegistry::instance().validate(object.Filter, object.FilterParams);
  if (!problem.empty())
  {
    emit this->editFailed(QString::fromStdString(problem));
    this->refresh();
    return;
  }
  if (!(object == node->Object))
  {
    this->Document.breakMerge();
    this->Document.setObject(this->Current, object);
  }
}

void PropertiesPanel::refresh()
{
  const Node* node = this->Document.scene().find(this->Current);
  const bool have = node != nullptr;
  const bool filter = have && node->Object.Type == ObjectSpec::Kind::Filter;
  this->FilterGroup->setVisible(filter);
  if (filter)
  {
    const FilterEntry* entry = FilterRegistry::instance().find(node->Object.Filter);
    this->FilterGroup->setTitle(
      tr("Filter: %1").arg(QString::fromStdString(entry ? entry->Label : node->Object.Filter)));
    this->FilterHelp->setText(entry ? QString::fromStdString(entry->Help)
                                    : tr("This filter is not available (a missing plugin?)."));
    if (this->Filter->filter() != node->Object.Filter)
    {
      this->Filter->setFilter(node->Object.Filter);
    }
    this->Filter->setValues(node->Object.FilterParams);
  }
  this->NodeGroup->setEnabled(have);
  this->TransformGroup->setEnabled(have);
  this->MaterialGroup->setEnabled(have && node->Object.Type != ObjectSpec::Kind::None);
  if (!have)
  {
    this->Summary->setText(tr("Select a node in the Scene tree or click an object in the view."));
    const QSignalBlocker b1(this->Name);
    this->Name->clear();
    this->Shows->clear();
    this->MatrixNote->hide();
    return;
  }
  QStringList path;
  for (const Node* n = node; n; n = this->Document.scene().find(n->Parent))
  {
    path.prepend(QString::fromStdString(n->Name).toHtmlEscaped());
  }
  this->Summary->setText("<b>" + path.join(" / ") + "</b>");

  {
    const QSignalBlocker block(this->Name);
    if (!this->Name->hasFocus() || this->Name->text().toStdString() != node->Name)
    {
      this->Name->setText(QString::fromStdString(node->Name));
    }
  }
  {
    const QSignalBlocker block(this->Visible);
    this->Visible->setChecked(node->Visible);
  }
  switch (node->Object.Type)
  {
    case ObjectSpec::Kind::None:
      this->Shows->setText(tr("nothing (a group)"));
      break;
    case ObjectSpec::Kind::File:
      this->Shows->setText(
        QString::fromStdString(this->Document.scene().resolvePath(node->Object.File)));
      break;
    case ObjectSpec::Kind::Source:
      this->Shows->setText(tr("procedural %1").arg(QString::fromStdString(node->Object.Source)));
      break;
    case ObjectSpec::Kind::Filter:
      this->Shows->setText(tr("filter %1").arg(QString::fromStdString(node->Object.describe())));
      break;
  }

  const TransformSpec& x = node->Xform;
  const bool matrix = x.Matrix.has_value();
  this->MatrixNote->setVisible(matrix);
  for (int a = 0; a < 3; ++a)
  {
    const std::array<std::pair<QDoubleSpinBox*, double>, 3> boxes = { {
      { this->Translate[a], x.Translate[a] },
      { this->Rotate[a], x.Rotate[a] },
      { this->Scale[a], x.Scale[a] },
    } };
    for (const auto& [box, value] : boxes)
    {
      const QSignalBlocker block(box);
      box->setValue(value);
      box->setEnabled(!matrix);
    }
  }

  const Material& m = node->Look;
  const QColor color = toQColor(m.Color);
  this->Color->setIcon(swatch(color));
  this->Color->setText(color.name());
  {
    const QSignalBlocker block(this->Opacity);
    if (!this->Opacity->isSliderDown())
    {
      this->Opacity->setValue(static_cast<int>(std::lround(m.Opacity * 100.0)));
    }
  }
  this->OpacityValue->setText(QString("%1 %").arg(std::lround(m.Opacity * 100.0)));
  {
    const QSignalBlocker block(this->Style);
    this->Style->setCurrentIndex(this->Style->findData(static_cast<int>(m.Style)));
  }
  this->refreshReflection(*node);
}

void PropertiesPanel::refreshReflection(const Node& node)
{
  ShadingMaterial look;
  try
  {
    const ShadingSettings s = ShadingSettings::fromScene(this->Document.scene());
    if (const ShadingSettings::Object* o = s.object(node.Name))
    {
      look = o->Look;
    }
  }
  catch (const std::exception&)
  {
    // A broken section: show the defaults; an edit reports the error.
  }
  const PhongReflection::Coefficients k = look.coefficients(node.Look);
  const double values[4] = { k.Ka, k.Kd, k.Ks, k.N };
  for (int i = 0; i < 4; ++i)
  {
    QDoubleSpinBox* box = this->Reflection[static_cast<std::size_t>(i)];
    const QSignalBlocker block(box);
    box->setValue(values[i]);
  }
}

void PropertiesPanel::editReflection(int which, double value)
{
  const Node* node = this->Document.scene().find(this->Current);
  if (!node)
  {
    return;
  }
  QDoubleSpinBox* box = this->Reflection[static_cast<std::size_t>(which)];
  try
  {
    ShadingSettings s = ShadingSettings::fromScene(this->Document.scene());
    ShadingMaterial& look = s.Objects[node->Name].Look;
    // ks and n: the material's own fields, unless the section overrides them.
    if ((which == 2 && !look.Specular) || (which == 3 && !look.SpecularPower))
    {
      Material m = node->Look;
      (which == 2 ? m.Specular : m.SpecularPower) = value;
      this->editMaterial(box, m, which == 2 ? tr("specular") : tr("specular exponent"));
      return;
    }
    std::optional<double>& field = which == 0   ? look.Ambient
                                   : which == 1 ? look.Diffuse
                                   : which == 2 ? look.Specular
                                                : look.SpecularPower;
    if (field && *field == value)
    {
      return;
    }
    field = value;
    const char* const names[4] = { "ambient", "diffuse", "specular", "specular exponent" };
    this->Document.execute(std::make_unique<ExtensionEditCommand>(
      ExtensionEditCommand::Sections{
        { "extensions", s.extensionsSection(this->Document.scene()) } },
      std::string("Change ") + names[which] + " of " + node->Name,
      this->gestureFor(box)));
  }
  catch (const std::exception& e)
  {
    emit this->editFailed(QString::fromStdString(e.what()));
    this->refresh();
  }
}

int PropertiesPanel::gestureFor(const QObject* control)
{
  const bool sameControl = control == this->LastControl && this->LastNode == this->Current;
  const bool dragging = this->Opacity && control == this->Opacity && this->Opacity->isSliderDown();
  const bool recent = this->LastEdit.isValid() && this->LastEdit.elapsed() < GestureGapMs;
  if (!(sameControl && (dragging || recent)))
  {
    ++this->Gesture;
  }
  this->LastControl = control;
  this->LastNode = this->Current;
  this->LastEdit.restart();
  return this->Gesture;
}

void PropertiesPanel::editTransform(const QObject* control, int row, int axis, double value)
{
  const Node* node = this->Document.scene().find(this->Current);
  if (!node || node->Xform.Matrix)
  {
    return;
  }
  TransformSpec x = node->Xform;
  Vec3& target = row == TranslateRow ? x.Translate : row == RotateRow ? x.Rotate : x.Scale;
  target[axis] = value;
  if (x == node->Xform)
  {
    return;
  }
  const char* what = row == TranslateRow ? "Move " : row == RotateRow ? "Rotate " : "Scale ";
  try
  {
    this->Document.execute(PropertyEditCommand::transform(
      this->Current, x, what + node->Name, this->gestureFor(control)));
  }
  catch (const std::exception& e)
  {
    emit this->editFailed(QString::fromStdString(e.what()));
    this->refresh();
  }
}

void PropertiesPanel::editMaterial(const QObject* control,
  const Material& look,
  const QString& what)
{
  const Node* node = this->Document.scene().find(this->Current);
  if (!node || look == node->Look)
  {
    return;
  }
  try
  {
    this->Document.execute(PropertyEditCommand::material(
      this->Current, look, what.toStdString() + " of " + node->Name, this->gestureFor(control)));
  }
  catch (const std::exception& e)
  {
    emit this->editFailed(QString::fromStdString(e.what()));
    this->refresh();
  }
}

void PropertiesPanel::setColor(const QColor& color)
{
  const Node* node = this->Document.scene().find(this->Current);
  if (!node || !color.isValid())
  {
    return;
  }
  Material look = node->Look;
  look.Color = { color.redF(), color.greenF(), color.blueF() };
  this->LastControl = nullptr; // a colour pick is always its own step
  this->editMaterial(this->Color, look, tr("Change colour"));
}

void PropertiesPanel::pickColor()
{
  const Node* node = this->Document.scene().find(this->Current);
  if (!node)
  {
    return;
  }
  const QColor chosen = QColorDialog::getColor(toQColor(node->Look.Color), this, tr("Node colour"));
  if (chosen.isValid())
  {
    this->setColor(chosen);
  }
}

void PropertiesPanel::onNameEdited()
{
  const Node* node = this->Document.scene().find(this->Current);
  if (!node)
  {
    return;
  }
  const std::string name = this->Name->text().trimmed().toStdString();
  if (name.empty())
  {
    this->refresh(); // a node keeps a name
    return;
  }
  if (name != node->Name)
  {
    try
    {
      this->Document.rename(this->Current, name);
    }
    catch (const std::exception& e)
    {
      emit this->editFailed(QString::fromStdString(e.what()));
      this->refresh();
    }
  }
}

void PropertiesPanel::onVisibleToggled(bool on)
{
  const Node* node = this->Document.scene().find(this->Current);
  if (!node || node->Visible == on)
  {
    return;
  }
  try
  {
    this->Document.setVisible(this->Current, on);
  }
  catch (const std::exception& e)
  {
    emit this->editFailed(QString::fromStdString(e.what()));
    this->refresh();
  }
}

void PropertiesPanel::onOpacityChanged(int percent)
{
  this->OpacityValue->setText(QString("%1 %").arg(percent));
  const Node* node = this->Document.scene().find(this->Current);
  if (!node)
  {
    return;
  }
  Material look = node->Look;
  look.Opacity = percent / 100.0;
  this->editMaterial(this->Opacity, look, tr("Change opacity"));
}

void PropertiesPanel::onStyleChosen(int index)
{
  const Node* node = this->Document.scene().find(this->Current);
  if (!node || index < 0)
  {
    return;
  }
  Material look = node->Look;
  look.Style = static_cast<Representation>(this->Style->itemData(index).toInt());
  this->LastControl = nullptr;
  this->editMaterial(this->Style, look, tr("Change representation"));
}
} // namespace gui
} // namespace parallax
