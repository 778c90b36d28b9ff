// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxVolumePanel.h"

#include "pxError.h"
#include "pxExplorationDecorator.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxSceneRenderer.h"
#include "pxSceneTreeView.h"
#include "pxSectionEditCommand.h"
#include "pxTransferFunctionEditor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCellPicker.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageSlice.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp3D.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
#include <vtkVolume.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <optional>

namespace parallax
{
namespace gui
{
namespace
{
constexpr int SliderSteps = 1000;

std::vector<long long> histogramOf(vtkDataArray* scalars, const std::array<double, 2>& range)
{
  std::vector<long long> bins(96, 0);
  const double span = range[1] - range[0];
  if (!scalars || !(span > 0))
  {
    return bins;
  }
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    const double v = scalars->GetComponent(i, 0);
    if (std::isfinite(v))
    {
      const int b = std::clamp(static_cast<int>((v - range[0]) / span * 96.0), 0, 95);
      ++bins[b];
    }
  }
  return bins;
}

QDoubleSpinBox* makeSpin(QWidget* parent, double value)
{
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(-1e9, 1e9);
  box->setDecimals(3);
  box->setValue(value);
  box->setKeyboardTracking(false);
  return box;
}
} // namespace

VolumePanel::VolumePanel(MainWindow& window)
  : QDockWidget(QObject::tr("Volume"), &window)
  , Main(window)
{
  this->setObjectName("ExplorationVolumePanel");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  this->Status = new QLabel(body);
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status);

  auto* volumeGroup = new QGroupBox(QObject::tr("Volume rendering"), body);
  auto* volumeLayout = new QVBoxLayout(volumeGroup);
  auto* presetRow = new QHBoxLayout;
  this->VolumeOn = new QCheckBox(QObject::tr("Show"), volumeGroup);
  this->VolumeOn->setObjectName("volumeOn");
  this->Preset = new QComboBox(volumeGroup);
  this->Preset->setObjectName("volumePreset");
  for (const std::string& name : TransferFunctionPreset::names())
  {
    this->Preset->addItem(QString::fromStdString(name));
  }
  auto* presetButton = new QPushButton(QObject::tr("Preset"), volumeGroup);
  presetButton->setToolTip(QObject::tr("Replace the transfer function by the preset's"));
  presetRow->addWidget(this->VolumeOn);
  presetRow->addWidget(this->Preset, 1);
  presetRow->addWidget(presetButton);
  volumeLayout->addLayout(presetRow);
  this->Editor = new TransferFunctionEditor(volumeGroup);
  this->Editor->setToolTip(QObject::tr("Drag points; click to add (in the strip: a colour "
                                       "point); right-click to remove"));
  volumeLayout->addWidget(this->Editor);
  layout->addWidget(volumeGroup);

  auto* sliceGroup = new QGroupBox(QObject::tr("Slices"), body);
  auto* sliceForm = new QFormLayout(sliceGroup);
  for (int a = 0; a < 3; ++a)
  {
    const QString axis = QString(QChar('x' + a));
    auto* row = new QHBoxLayout;
    this->SliceOn[a] = new QCheckBox(axis, sliceGroup);
    this->SliceOn[a]->setObjectName("slice" + axis.toUpper());
    this->SliceAt[a] = new QSlider(Qt::Horizontal, sliceGroup);
    this->SliceAt[a]->setObjectName("slice" + axis.toUpper() + "Position");
    this->SliceAt[a]->setRange(0, SliderSteps);
    this->SliceAt[a]->setValue(SliderSteps / 2);
    this->SliceLabel[a] = new QLabel(sliceGroup);
    this->SliceLabel[a]->setMinimumWidth(60);
    row->addWidget(this->SliceOn[a]);
    row->addWidget(this->SliceAt[a], 1);
    row->addWidget(this->SliceLabel[a]);
    sliceForm->addRow(row);
  }
  this->ObliqueOn = new QCheckBox(QObject::tr("Oblique"), sliceGroup);
  this->ObliqueOn->setObjectName("sliceOblique");
  sliceForm->addRow(this->ObliqueOn);
  auto* originRow = new QHBoxLayout;
  auto* normalRow = new QHBoxLayout;
  for (int k = 0; k < 3; ++k)
  {
    this->Origin[k] = makeSpin(sliceGroup, 0.0);
    this->Normal[k] = makeSpin(sliceGroup, k == 2 ? 1.0 : 0.0);
    originRow->addWidget(this->Origin[k]);
    normalRow->addWidget(this->Normal[k]);
  }
  sliceForm->addRow(QObject::tr("Origin"), originRow);
  sliceForm->addRow(QObject::tr("Normal"), normalRow);
  this->WindowLevelOn = new QCheckBox(QObject::tr("Window / level"), sliceGroup);
  this->WindowLevelOn->setObjectName("windowLevel");
  auto* wlRow = new QHBoxLayout;
  this->Window = makeSpin(sliceGroup, 1.0);
  this->Window->setMinimum(1e-6);
  this->Level = makeSpin(sliceGroup, 0.0);
  wlRow->addWidget(this->WindowLevelOn);
  wlRow->addWidget(this->Window);
  wlRow->addWidget(this->Level);
  sliceForm->addRow(wlRow);
  this->Mouse =
    new QCheckBox(QObject::tr("Mouse: drag slices (left), window/level (right)"), sliceGroup);
  this->Mouse->setObjectName("sliceMouse");
  sliceForm->addRow(this->Mouse);
  layout->addWidget(sliceGroup);
  layout->addStretch();
  this->setWidget(body);

  auto step = [this](const std::string& text)
  { this->commit(text, SectionEditCommand::nextGesture()); };
  QObject::connect(
    this->VolumeOn, &QCheckBox::toggled, this, [step](bool) { step("Volume rendering"); });
  QObject::connect(presetButton,
    &QPushButton::clicked,
    this,
    [this] { this->applyPreset(this->Preset->currentText()); });
  this->Editor->onChanged = [this](bool dragging)
  {
    if (this->Updating)
    {
      return;
    }
    if (this->Gesture == 0)
    {
      this->Gesture = SectionEditCommand::nextGesture();
    }
    this->commit("Edit transfer function", this->Gesture);
    if (!dragging)
    {
      this->Gesture = 0;
      this->Main.document().breakMerge();
    }
  };
  for (int a = 0; a < 3; ++a)
  {
    QSlider* slider = this->SliceAt[a];
    QObject::connect(this->SliceOn[a], &QCheckBox::toggled, this, [step](bool) { step("Slice"); });
    QObject::connect(slider,
      &QSlider::sliderPressed,
      this,
      [this] { this->Gesture = SectionEditCommand::nextGesture(); });
    QObject::connect(slider,
      &QSlider::valueChanged,
      this,
      [this, a, slider](int)
      {
        this->SliceLabel[a]->setText(QString::number(this->slicePosition(a), 'g', 5));
        if (!this->SliceOn[a]->isChecked())
        {
          return;
        }
        this->commit("Move slice",
          slider->isSliderDown() && this->Gesture ? this->Gesture
                                                  : SectionEditCommand::nextGesture());
      });
    QObject::connect(slider,
      &QSlider::sliderReleased,
      this,
      [this]
      {
        this->Gesture = 0;
        this->Main.document().breakMerge();
      });
  }
  QObject::connect(
    this->ObliqueOn, &QCheckBox::toggled, this, [step](bool) { step("Oblique slice"); });
  for (QDoubleSpinBox* box : { this->Origin[0],
         this->Origin[1],
         this->Origin[2],
         this->Normal[0],
         this->Normal[1],
         this->Normal[2] })
  {
    QObject::connect(box,
      QOverload<double>::of(&QDoubleSpinBox::valueChanged),
      this,
      [this, step](double)
      {
        if (this->ObliqueOn->isChecked())
        {
          step("Oblique slice");
        }
      });
  }
  QObject::connect(
    this->WindowLevelOn, &QCheckBox::toggled, this, [step](bool) { step("Window/level"); });
  for (QDoubleSpinBox* box : { this->Window, this->Level })
  {
    QObject::connect(box,
      QOverload<double>::of(&QDoubleSpinBox::valueChanged),
      this,
      [this, step](double)
      {
        if (this->WindowLevelOn->isChecked())
        {
          step("Window/level");
        }
      });
  }
  QObject::connect(
    this->Mouse, &QCheckBox::toggled, this, [this](bool on) { this->installMouse(on); });
  // The main window may put a new view (and interactor) in the centre (quad-buffer stereo
  // swaps QVTKOpenGLNativeWidget for QVTKOpenGLStereoWidget): follow it.
  QObject::connect(&this->Main,
    &MainWindow::viewChanged,
    this,
    [this]
    {
      if (this->Mouse->isChecked() && this->Observed.Get() != this->Main.view().interactor())
      {
        this->installMouse(true);
      }
    });
  if (SceneTreeView* tree = window.sceneTree())
  {
    QObject::connect(tree, &SceneTreeView::currentNodeChanged, this, [this] { this->refresh(); });
  }
  window.document().addListener(
    [this](const SceneChange& change)
    {
      if (!this->Updating && this->isVisible() &&
          (change.What != SceneChange::Kind::Node || change.Id == this->Node))
      {
        this->refresh();
      }
    });
  this->refresh();
}

VolumePanel::~VolumePanel()
{
  this->installMouse(false);
}

double VolumePanel::slicePosition(int axis) const
{
  if (!this->Image)
  {
    return 0.0;
  }
  double b[6];
  this->Image->GetBounds(b);
  return b[2 * axis] +
         (b[2 * axis + 1] - b[2 * axis]) * this->SliceAt[axis]->value() / double(SliderSteps);
}

void VolumePanel::refresh()
{
  this->Node = this->Main.selectedNode();
  this->Image = nullptr;
  const Scene& scene = this->Main.document().scene();
  const parallax::Node* node = scene.find(this->Node);
  if (node && node->Object.Type != ObjectSpec::Kind::None)
  {
    try
    {
      this->Image = vtkImageData::SafeDownCast(explorationData(node->Object, scene));
    }
    catch (const Error& e)
    {
      this->Status->setText(QString::fromStdString(e.what()));
    }
  }
  vtkDataArray* scalars = this->Image ? this->Image->GetPointData()->GetScalars() : nullptr;
  this->widget()->setEnabled(true);
  for (QWidget* w : this->widget()->findChildren<QGroupBox*>())
  {
    w->setEnabled(scalars != nullptr);
  }
  if (!scalars)
  {
    this->Image = nullptr;
    this->Status->setText(QObject::tr("Select an object that is image data (a volume)."));
    return;
  }
  double r[2];
  scalars->GetRange(r, 0);
  this->Range = { r[0], r[1] };
  ExplorationSection section;
  try
  {
    section = ExplorationSection::of(*node);
  }
  catch (const Error& e)
  {
    this->Status->setText(QString::fromStdString(e.what()));
  }
  int dims[3];
  this->Image->GetDimensions(dims);
  this->Status->setText(QObject::tr("%1: %2 x %3 x %4, values %5 .. %6")
                          .arg(QString::fromStdString(node->Name))
                          .arg(dims[0])
                          .arg(dims[1])
                          .arg(dims[2])
                          .arg(r[0])
                          .arg(r[1]));

  this->Updating = true;
  this->VolumeOn->setChecked(section.Volume);
  const TransferFunctionPreset& preset =
    section.VolumePreset.empty() || section.VolumePreset == "auto"
      ? TransferFunctionPreset::guess(this->Range)
      : TransferFunctionPreset::preset(section.VolumePreset);
  this->Preset->setCurrentText(QString::fromStdString(preset.Name));
  this->Editor->setFunction(
    section.Transfer ? *section.Transfer : preset, this->Range, histogramOf(scalars, this->Range));
  double b[6];
  this->Image->GetBounds(b);
  std::array<bool, 3> seen{ false, false, false };
  bool oblique = false;
  for (const SliceSpec& s : section.Slices)
  {
    if (s.Oblique && !oblique)
    {
      oblique = true;
      for (int k = 0; k < 3; ++k)
      {
        this->Origin[k]->setValue(s.Origin[k]);
        this->Normal[k]->setValue(s.Normal[k]);
      }
    }
    else if (!s.Oblique && !seen[s.Axis])
    {
      seen[s.Axis] = true;
      const double span = b[2 * s.Axis + 1] - b[2 * s.Axis];
      this->SliceAt[s.Axis]->setValue(
        span > 0 ? static_cast<int>(std::lround((s.Position - b[2 * s.Axis]) / span * SliderSteps))
                 : 0);
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    this->SliceOn[a]->setChecked(seen[a]);
    this->SliceLabel[a]->setText(QString::number(this->slicePosition(a), 'g', 5));
  }
  if (!oblique)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Origin[k]->setValue(0.5 * (b[2 * k] + b[2 * k + 1]));
    }
  }
  this->ObliqueOn->setChecked(oblique);
  this->WindowLevelOn->setChecked(section.WindowLevel.has_value());
  const std::array<double, 2> wl =
    section.WindowLevel ? *section.WindowLevel
                        : std::array<double, 2>{ std::max(1e-6, r[1] - r[0]), 0.5 * (r[0] + r[1]) };
  this->Window->setValue(wl[0]);
  this->Level->setValue(wl[1]);
  this->Updating = false;
}

ExplorationSection VolumePanel::currentSection() const
{
  ExplorationSection section;
  if (const parallax::Node* node = this->Main.document().scene().find(this->Node))
  {
    try
    {
      section = ExplorationSection::of(*node);
    }
    catch (const Error&)
    {
      section = ExplorationSection(); // a malformed section is replaced
    }
  }
  // A transfer function stored while the volume was off is the Colour dock's custom surface
  // colour map: it stays when the volume stays off.
  const std::optional<TransferFunctionPreset> storedTransfer =
    section.Volume ? std::nullopt : section.Transfer;
  section.Volume = this->VolumeOn->isChecked();
  section.VolumePreset = this->Preset->currentText().toStdString();
  section.Transfer = this->Editor->function();
  section.Transfer->Name = "custom";
  section.Slices.clear();
  for (int a = 0; a < 3; ++a)
  {
    if (this->SliceOn[a]->isChecked())
    {
      SliceSpec s;
      s.Axis = a;
      s.Position = this->slicePosition(a);
      section.Slices.push_back(s);
    }
  }
  if (this->ObliqueOn->isChecked())
  {
    SliceSpec s;
    s.Oblique = true;
    for (int k = 0; k < 3; ++k)
    {
      s.Origin[k] = this->Origin[k]->value();
      s.Normal[k] = this->Normal[k]->value();
    }
    if (s.Normal[0] != 0.0 || s.Normal[1] != 0.0 || s.Normal[2] != 0.0)
    {
      section.Slices.push_back(s);
    }
  }
  section.WindowLevel.reset();
  if (this->WindowLevelOn->isChecked())
  {
    section.WindowLevel = std::array<double, 2>{ this->Window->value(), this->Level->value() };
  }
  if (!section.Volume)
  {
    section.Transfer = storedTransfer;
    section.VolumePreset.clear();
  }
  return section;
}

void VolumePanel::commit(const std::string& text, int gesture)
{
  if (this->Updating || !this->Image || !this->Main.document().scene().find(this->Node))
  {
    return;
  }
  const ExplorationSection section = this->currentSection();
  // A slice outside the volume is refused here, before it becomes the node's error.
  for (const SliceSpec& s : section.Slices)
  {
    try
    {
      s.cut(this->Image);
    }
    catch (const Error& e)
    {
      this->Status->setText(QString::fromStdString(e.what()));
      return;
    }
  }
  this->Updating = true;
  this->Main.document().execute(std::make_unique<SectionEditCommand>(this->Node,
    ExplorationSection::Key,
    section.empty() ? std::nullopt : std::optional<std::string>(section.toJson()),
    text,
    gesture));
  this->Updating = false;
  this->Main.requestRender();
}

void VolumePanel::applyPreset(const QString& name)
{
  if (!this->Image)
  {
    return;
  }
  const TransferFunctionPreset& preset = TransferFunctionPreset::preset(name.toStdString());
  this->Updating = true;
  this->Preset->setCurrentText(name);
  this->VolumeOn->setChecked(true);
  this->Editor->setFunction(
    preset, this->Range, histogramOf(this->Image->GetPointData()->GetScalars(), this->Range));
  this->Updating = false;
  this->commit("Volume preset " + name.toStdString(), SectionEditCommand::nextGesture());
}

int VolumePanel::sliceOfProp(vtkObject* prop) const
{
  int index = 0;
  for (vtkProp* p : this->Main.sceneRenderer().decorations(this->Node))
  {
    if (vtkVolume::SafeDownCast(p) ||
        !(vtkActor::SafeDownCast(p) || vtkImageSlice::SafeDownCast(p)))
    {
      continue;
    }
    if (p == prop)
    {
      return index;
    }
    ++index;
  }
  return -1;
}

bool VolumePanel::beginSliceDrag(int x, int y)
{
  this->DragSlice = -1;
  if (!this->Image)
  {
    return false;
  }
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.002);
  picker->PickFromListOn();
  for (vtkProp* p : this->Main.sceneRenderer().decorations(this->Node))
  {
    if (vtkActor::SafeDownCast(p) || vtkImageSlice::SafeDownCast(p))
    {
      picker->AddPickList(p);
    }
  }
  if (!picker->Pick(x, y, 0.0, this->Main.view().renderer()))
  {
    return false;
  }
  const int index = this->sliceOfProp(picker->GetViewProp());
  const ExplorationSection section = this->currentSection();
  if (index < 0 || index >= static_cast<int>(section.Slices.size()))
  {
    return false;
  }
  this->DragSlice = index;
  this->DragStart = section.Slices[index];
  picker->GetPickPosition(this->DragPoint.data());
  this->DragFrom = { x, y };
  this->Gesture = SectionEditCommand::nextGesture();
  return true;
}

void VolumePanel::dragSliceTo(int x, int y)
{
  if (this->DragSlice < 0 || !this->Image)
  {
    return;
  }
  vtkProp3D* sliceActor = nullptr;
  for (vtkProp* p : this->Main.sceneRenderer().decorations(this->Node))
  {
    if (this->sliceOfProp(p) == this->DragSlice)
    {
      sliceActor = vtkProp3D::SafeDownCast(p);
    }
  }
  if (!sliceActor)
  {
    return;
  }
  // The plane's normal on the screen: the display offset of a step along it from the point
  // where the slice was grabbed (the normal in world coordinates: the object's matrix on it).
  double origin[3], normal[3];
  this->DragStart.plane(origin, normal);
  const double step = 0.1 * this->Image->GetLength();
  vtkRenderer* renderer = this->Main.view().renderer();
  double worldNormal[4] = { normal[0], normal[1], normal[2], 0.0 };
  if (vtkMatrix4x4* matrix = sliceActor->GetUserMatrix())
  {
    const double local[4] = { normal[0], normal[1], normal[2], 0.0 };
    matrix->MultiplyPoint(local, worldNormal);
  }
  auto display = [renderer](const double p[3], double out[2])
  {
    renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    out[0] = d[0];
    out[1] = d[1];
  };
  const double* grab = this->DragPoint.data();
  const double ahead[3] = { grab[0] + step * worldNormal[0],
    grab[1] + step * worldNormal[1],
    grab[2] + step * worldNormal[2] };
  double d0[2], d1[2];
  display(grab, d0);
  display(ahead, d1);
  const double dx = d1[0] - d0[0], dy = d1[1] - d0[1];
  const double len2 = dx * dx + dy * dy;
  if (len2 < 1e-6)
  {
    return; // the normal points at the viewer: no direction to drag along
  }
  const double offset = ((x - this->DragFrom[0]) * dx + (y - this->DragFrom[1]) * dy) / len2 * step;
  SliceSpec moved = this->DragStart;
  double b[6];
  this->Image->GetBounds(b);
  if (moved.Oblique)
  {
    for (int k = 0; k < 3; ++k)
    {
      moved.Origin[k] += offset * normal[k];
    }
  }
  else
  {
    moved.Position =
      std::clamp(this->DragStart.Position + offset, b[2 * moved.Axis], b[2 * moved.Axis + 1]);
  }
  try
  {
    if (auto* imageSlice = vtkImageSlice::SafeDownCast(sliceActor))
    {
      moved.check(this->Image); // an axis slice (vtkImageResliceMapper): move its plane
      moved.moveImageSlice(imageSlice);
    }
    else if (auto* actor = vtkActor::SafeDownCast(sliceActor))
    {
      vtkSmartPointer<vtkPolyData> cut = moved.cut(this->Image);
      if (auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper()))
      {
        mapper->SetInputData(cut);
      }
    }
  }
  catch (const Error&)
  {
    return; // dragged off the volume: keep the last position
  }
  // The controls follow (without edits) so the release commits the dragged plane.
  this->Updating = true;
  if (moved.Oblique)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Origin[k]->setValue(moved.Origin[k]);
    }
  }
  else
  {
    const int a = moved.Axis;
    const double span = b[2 * a + 1] - b[2 * a];
    this->SliceAt[a]->setValue(
      span > 0 ? static_cast<int>(std::lround((moved.Position - b[2 * a]) / span * SliderSteps))
               : 0);
  }
  this->Updating = false;
  this->Main.view().render();
}

void VolumePanel::endSliceDrag()
{
  if (this->DragSlice < 0)
  {
    return;
  }
  this->DragSlice = -1;
  this->commit("Drag slice", this->Gesture);
  this->Gesture = 0;
  this->Main.document().breakMerge();
}

void VolumePanel::beginWindowLevelDrag(int x, int y)
{
  this->WindowLevelDrag = true;
  this->DragFrom = { x, y };
  this->WindowLevelStart = { this->Window->value(), this->Level->value() };
  this->Gesture = SectionEditCommand::nextGesture();
}

void VolumePanel::dragWindowLevelTo(int x, int y)
{
  if (!this->WindowLevelDrag)
  {
    return;
  }
  const double span = std::max(1e-6, this->Range[1] - this->Range[0]);
  const double window =
    std::max(span * 1e-4, this->WindowLevelStart[0] + (x - this->DragFrom[0]) * span / 400.0);
  const double level = this->WindowLevelStart[1] + (y - this->DragFrom[1]) * span / 400.0;
  this->Updating = true;
  this->Window->setValue(window);
  this->Level->setValue(level);
  this->Updating = false;
  // Live: the slices' lookup tables get the new range; the release commits it.
  for (vtkProp* p : this->Main.sceneRenderer().decorations(this->Node))
  {
    auto* actor = vtkActor::SafeDownCast(p);
    if (actor && !vtkVolume::SafeDownCast(p) && actor->GetMapper() &&
        actor->GetMapper()->GetLookupTable())
    {
      actor->GetMapper()->GetLookupTable()->SetRange(level - 0.5 * window, level + 0.5 * window);
    }
    else if (auto* imageSlice = vtkImageSlice::SafeDownCast(p);
             imageSlice && imageSlice->GetProperty()->GetLookupTable())
    {
      imageSlice->GetProperty()->GetLookupTable()->SetRange(
        level - 0.5 * window, level + 0.5 * window);
    }
  }
  this->Main.view().render();
}

void VolumePanel::endWindowLevelDrag()
{
  if (!this->WindowLevelDrag)
  {
    return;
  }
  this->WindowLevelDrag = false;
  this->Updating = true;
  this->WindowLevelOn->setChecked(true);
  this->Updating = false;
  this->commit("Window/level", this->Gesture);
  this->Gesture = 0;
  this->Main.document().breakMerge();
}

void VolumePanel::installMouse(bool on)
{
  if (this->Observed && this->MouseCommand)
  {
    this->Observed->RemoveObserver(this->MouseCommand);
    this->Observed = nullptr;
  }
  if (!on)
  {
    return;
  }
  vtkRenderWindowInteractor* interactor = this->Main.view().interactor();
  if (!interactor)
  {
    return;
  }
  if (!this->MouseCommand)
  {
    this->MouseCommand = vtkSmartPointer<vtkCallbackCommand>::New();
    this->MouseCommand->SetClientData(this);
    this->MouseCommand->SetCallback(&VolumePanel::onMouse);
  }
  // Before the interactor style (priority 0), which then does not see what is handled here.
  for (unsigned long event : { vtkCommand::LeftButtonPressEvent,
         vtkCommand::LeftButtonReleaseEvent,
         vtkCommand::RightButtonPressEvent,
         vtkCommand::RightButtonReleaseEvent,
         vtkCommand::MouseMoveEvent })
  {
    interactor->AddObserver(event, this->MouseCommand, 1.0f);
  }
  this->Observed = interactor;
}

void VolumePanel::onMouse(vtkObject* caller, unsigned long event, void* self, void*)
{
  auto* panel = static_cast<VolumePanel*>(self);
  auto* interactor = vtkRenderWindowInteractor::SafeDownCast(caller);
  if (!interactor)
  {
    return;
  }
  const int* p = interactor->GetEventPosition();
  bool handled = false;
  switch (event)
  {
    case vtkCommand::LeftButtonPressEvent:
      handled = panel->beginSliceDrag(p[0], p[1]);
      break;
    case vtkCommand::MouseMoveEvent:
      if (panel->DragSlice >= 0)
      {
        panel->dragSliceTo(p[0], p[1]);
        handled = true;
      }
      else if (panel->WindowLevelDrag)
      {
        panel->dragWindowLevelTo(p[0], p[1]);
        handled = true;
      }
      break;
    case vtkCommand::LeftButtonReleaseEvent:
      handled = panel->DragSlice >= 0;
      panel->endSliceDrag();
      break;
    case vtkCommand::RightButtonPressEvent:
      if (panel->Image)
      {
        panel->beginWindowLevelDrag(p[0], p[1]);
        handled = true;
      }
      break;
    case vtkCommand::RightButtonReleaseEvent:
      handled = panel->WindowLevelDrag;
      panel->endWindowLevelDrag();
      break;
    default:
      break;
  }
  if (handled)
  {
    panel->MouseCommand->SetAbortFlag(1);
  }
}
} // namespace gui
} // namespace parallax
