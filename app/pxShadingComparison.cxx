// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxShadingComparison.h"

#include "pxGeometryCache.h"
#include "pxGpuShading.h"
#include "pxSceneRenderer.h"
#include "pxSceneShading.h"
#include "pxShadingSettings.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QPixmap>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <exception>
#include <map>
#include <string>
#include <vector>

namespace parallax
{
namespace gui
{
namespace
{
constexpr std::array<ShadingModel, 4> Models = { ShadingModel::Flat,
  ShadingModel::Gouraud,
  ShadingModel::Phong,
  ShadingModel::Hybrid };

int indexOf(ShadingModel model)
{
  for (int i = 0; i < 4; ++i)
  {
    if (Models[static_cast<std::size_t>(i)] == model)
    {
      return i;
    }
  }
  return 2;
}

const char* labelOf(ShadingModel model)
{
  switch (model)
  {
    case ShadingModel::Flat:
      return "Flat";
    case ShadingModel::Gouraud:
      return "Gouraud (per vertex)";
    case ShadingModel::Phong:
      return "Phong (per pixel)";
    case ShadingModel::Hybrid:
      return "Hybrid (every 2nd pixel)";
  }
  return "";
}

/** One shiny object: the seed's demos. */
Scene demoScene(const char* source, std::map<std::string, std::vector<double>> params)
{
  Scene s;
  Node n;
  n.Name = source;
  n.Object.Type = ObjectSpec::Kind::Source;
  n.Object.Source = source;
  n.Object.Params = std::move(params);
  n.Look.Color = { 0.85, 0.55, 0.25 };
  n.Look.Specular = 0.8;
  n.Look.SpecularPower = 40.0;
  s.add(n);
  return s;
}
} // namespace

ShadingComparison::ShadingComparison(const Scene& scene,
  GeometryCache& cache,
  Reporter* reporter,
  QWidget* parent)
  : QDialog(parent)
  , Source(scene)
  , Cache(cache)
  , Target(reporter)
{
  this->setObjectName("shadingComparison");
  this->setWindowTitle(tr("Shading Comparison"));
  this->resize(1000, 820);
  this->Widget = new QVTKOpenGLNativeWidget(this);
  this->Widget->setObjectName("shadingComparisonView");
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  this->Widget->setRenderWindow(window);
  this->Window = window;
  vtkCamera* shared = nullptr;
  for (int i = 0; i < 4; ++i)
  {
    vtkNew<vtkRenderer> r;
    const double x = (i % 2) * 0.5, y = i < 2 ? 0.5 : 0.0;
    r->SetViewport(x, y, x + 0.5, y + 0.5);
    if (!shared)
    {
      shared = r->GetActiveCamera();
    }
    else
    {
      r->SetActiveCamera(shared); // one camera: the viewports move together
    }
    vtkNew<vtkTextActor> label;
    label->SetInput(labelOf(Models[static_cast<std::size_t>(i)]));
    label->GetTextProperty()->SetFontSize(16);
    label->SetDisplayPosition(8, 8);
    r->AddViewProp(label);
    this->Window->AddRenderer(r);
    this->Renderers[static_cast<std::size_t>(i)] = r;
    this->Scenes[static_cast<std::size_t>(i)] =
      std::make_unique<SceneRenderer>(r, this->Cache, this->Target);
  }

  this->SubjectBox = new QComboBox(this);
  this->SubjectBox->setObjectName("comparisonSubject");
  this->SubjectBox->addItems({ tr("Current scene"),
    tr("Coarse sphere (highlight inside a polygon)"),
    tr("Low-poly cylinder (Mach bands)") });
  this->Resolution = new QSpinBox(this);
  this->Resolution->setObjectName("comparisonResolution");
  this->Resolution->setRange(3, 256);
  this->Resolution->setValue(8);
  this->Resolution->setToolTip(tr("Facets around the demo objects"));
  auto number = [this](const char* name, double value, double max)
  {
    auto* box = new QDoubleSpinBox(this);
    box->setObjectName(name);
    box->setRange(0.0, max);
    box->setDecimals(2);
    box->setSingleStep(max / 20.0);
    box->setValue(value);
    return box;
  };
  this->Ambient = number("comparisonAmbient", 0.0, 1.0);
  this->Diffuse = number("comparisonDiffuse", 1.0, 1.0);
  this->Specular = number("comparisonSpecular", 0.8, 1.0);
  this->Power = number("comparisonPower", 40.0, 200.0);
  this->Statistics = new QLabel(this);
  this->Statistics->setObjectName("comparisonStatistics");

  auto* controls = new QFormLayout;
  controls->addRow(tr("Subject"), this->SubjectBox);
  controls->addRow(tr("Resolution"), this->Resolution);
  controls->addRow(tr("Ambient ka"), this->Ambient);
  controls->addRow(tr("Diffuse kd"), this->Diffuse);
  controls->addRow(tr("Specular ks"), this->Specular);
  controls->addRow(tr("Exponent n"), this->Power);
  controls->addRow(this->Statistics);
  auto* heat = new QHBoxLayout;
  const char* heatNames[] = { "Gouraud - Phong", "Hybrid - Phong", "Flat - Phong" };
  for (int i = 0; i < 3; ++i)
  {
    auto* box = new QVBoxLayout;
    auto* title = new QLabel(tr(heatNames[i]), this);
    this->HeatMaps[static_cast<std::size_t>(i)] = new QLabel(this);
    this->HeatMaps[static_cast<std::size_t>(i)]->setObjectName(
      QStringLiteral("comparisonHeat%1").arg(i));
    this->HeatMaps[static_cast<std::size_t>(i)]->setMinimumSize(160, 120);
    box->addWidget(title);
    box->addWidget(this->HeatMaps[static_cast<std::size_t>(i)]);
    heat->addLayout(box);
  }
  auto* side = new QVBoxLayout;
  side->addLayout(controls);
  side->addStretch(1);
  auto* top = new QHBoxLayout;
  top->addWidget(this->Widget, 1);
  top->addLayout(side);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top, 1);
  layout->addLayout(heat);

  connect(this->SubjectBox,
    QOverload<int>::of(&QComboBox::currentIndexChanged),
    this,
    [this](int index) { this->setSubject(static_cast<Subject>(index)); });
  connect(this->Resolution,
    QOverload<int>::of(&QSpinBox::valueChanged),
    this,
    [this](int) { this->rebuild(); });
  for (QDoubleSpinBox* box : { this->Ambient, this->Diffuse, this->Specular, this->Power })
  {
    connect(box,
      QOverload<double>::of(&QDoubleSpinBox::valueChanged),
      this,
      [this](double)
      {
        this->applyMaterial();
        this->refresh();
      });
  }
  // Camera moves (interaction in any viewport) update the heat maps and the culled share.
  vtkNew<vtkCallbackCommand> onEnd;
  onEnd->SetClientData(this);
  onEnd->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<ShadingComparison*>(self)->updateStatistics(); });
  this->Window->GetInteractor()->AddObserver(vtkCommand::EndInteractionEvent, onEnd);
  this->rebuild();
}

ShadingComparison::~ShadingComparison() = default;

void ShadingComparison::setSubject(Subject subject)
{
  this->What = subject;
  {
    const QSignalBlocker block(this->SubjectBox);
    this->SubjectBox->setCurrentIndex(static_cast<int>(subject));
  }
  this->rebuild();
}

void ShadingComparison::setResolution(int resolution)
{
  this->Resolution->setValue(resolution); // rebuilds
}

void ShadingComparison::rebuild()
{
  const double r = this->Resolution->value();
  switch (this->What)
  {
    case Subject::CurrentScene:
      this->Shown = this->Source;
      break;
    case Subject::CoarseSphere:
      this->Shown = demoScene("sphere",
        { { "theta_resolution", { r } }, { "phi_resolution", { std::max(3.0, r / 2) } } });
      break;
    case Subject::LowPolyCylinder:
      this->Shown = demoScene("cylinder", { { "resolution", { r } } });
      break;
  }
  for (std::size_t i = 0; i < 4; ++i)
  {
    this->Scenes[i]->build(this->Shown);
  }
  this->Scenes[0]->applySettings(this->Shown); // the shared camera
  this->Renderers[0]->ResetCameraClippingRange();
  this->applyMaterial();
  this->refresh();
}

void ShadingComparison::applyMaterial()
{
  // The current scene keeps its shading section (lights, ka/kd/ks/n, R.V or N.H, clipping
  // planes), in all four viewports alike; a broken section leaves VTK's look.
  ShadingSettings section;
  if (this->What == Subject::CurrentScene)
  {
    try
    {
      section = ShadingSettings::fromScene(this->Shown, "scene");
    }
    catch (const std::exception&)
    {
      section = {};
    }
  }
  for (std::size_t i = 0; i < 4; ++i)
  {
    if (!section.empty())
    {
      applySceneShading(this->Renderers[i], *this->Scenes[i], this->Shown, section, Models[i]);
      continue;
    }
    vtkActorCollection* actors = this->Renderers[i]->GetActors();
    actors->InitTraversal();
    while (vtkActor* a = actors->GetNextActor())
    {
      applyShadingModel(a, Models[i]);
      if (this->What != Subject::CurrentScene)
      {
        vtkProperty* p = a->GetProperty();
        p->SetAmbient(this->Ambient->value());
        p->SetDiffuse(this->Diffuse->value());
        p->SetSpecular(this->Specular->value());
        p->SetSpecularPower(this->Power->value());
      }
    }
  }
}

void ShadingComparison::refresh()
{
  this->Window->Render();
  this->updateStatistics();
}

vtkRenderer* ShadingComparison::renderer(ShadingModel model) const
{
  return this->Renderers[static_cast<std::size_t>(indexOf(model))];
}

vtkCamera* ShadingComparison::camera() const
{
  return this->Renderers[0]->GetActiveCamera();
}

vtkSmartPointer<vtkImageData> ShadingComparison::viewport(ShadingModel model) const
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this->Window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  const int* size = this->Window->GetSize();
  const double* vp = this->renderer(model)->GetViewport();
  grab->SetViewport(vp[0], vp[1], vp[2], vp[3]);
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  (void)size;
  return image;
}

double ShadingComparison::differenceToPhong(ShadingModel model) const
{
  vtkSmartPointer<vtkImageData> a = this->viewport(model);
  vtkSmartPointer<vtkImageData> b = this->viewport(ShadingModel::Phong);
  const vtkIdType n = std::min(a->GetNumberOfPoints(), b->GetNumberOfPoints()) * 3;
  const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
  double sum = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    sum += std::abs(static_cast<int>(pa[i]) - static_cast<int>(pb[i]));
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

void ShadingComparison::updateStatistics()
{
  // Back-facing triangles for the current eye: normal (from the winding) against the line of
  // sight to the first corner, in world coordinates (the seed's II.3 test).
  double eye[3];
  this->camera()->GetPosition(eye);
  long long back = 0, all = 0;
  vtkActorCollection* actors = this->Renderers[0]->GetActors();
  actors->InitTraversal();
  while (vtkActor* a = actors->GetNextActor())
  {
    auto* poly = vtkPolyData::SafeDownCast(a->GetMapper() ? a->GetMapper()->GetInput() : nullptr);
    if (!poly || !a->GetVisibility())
    {
      continue;
    }
    vtkNew<vtkMatrix4x4> m;
    a->GetMatrix(m);
    vtkCellArray* polys = poly->GetPolys();
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    {
      if (npts < 3)
      {
        continue;
      }
      double p[3][4];
      for (int k = 0; k < 3; ++k)
      {
        double x[4] = { 0, 0, 0, 1 };
        poly->GetPoint(ids[k], x);
        m->MultiplyPoint(x, p[k]);
      }
      const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
      const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
      const double nrm[3] = {
        u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]
      };
      const double s[3] = { eye[0] - p[0][0], eye[1] - p[0][1], eye[2] - p[0][2] };
      back += nrm[0] * s[0] + nrm[1] * s[1] + nrm[2] * s[2] < 0.0 ? 1 : 0;
      ++all;
    }
  }
  this->Triangles = all;
  this->Culled = all > 0 ? static_cast<double>(back) / static_cast<double>(all) : 0.0;
  this->Statistics->setText(tr("%1 polygons, %2 % back-facing (culled) for this eye")
                              .arg(all)
                              .arg(100.0 * this->Culled, 0, 'f', 1));
  // Heat maps: |model - Phong| per pixel, amplified 4x, black = equal.
  const ShadingModel heat[3] = { ShadingModel::Gouraud, ShadingModel::Hybrid, ShadingModel::Flat };
  vtkSmartPointer<vtkImageData> phong = this->viewport(ShadingModel::Phong);
  for (int i = 0; i < 3; ++i)
  {
    vtkSmartPointer<vtkImageData> other = this->viewport(heat[i]);
    int dims[3];
    other->GetDimensions(dims);
    QImage image(dims[0], dims[1], QImage::Format_RGB888);
    const auto* a = static_cast<const unsigned char*>(other->GetScalarPointer());
    const auto* b = static_cast<const unsigned char*>(phong->GetScalarPointer());
    const vtkIdType count = std::min(other->GetNumberOfPoints(), phong->GetNumberOfPoints());
    for (vtkIdType k = 0; k < count; ++k)
    {
      int d = 0;
      for (int c = 0; c < 3; ++c)
      {
        d = std::max(d, std::abs(static_cast<int>(a[3 * k + c]) - static_cast<int>(b[3 * k + c])));
      }
      const int v = std::min(255, 4 * d);
      const int x = static_cast<int>(k % dims[0]);
      const int y = dims[1] - 1 - static_cast<int>(k / dims[0]);
      image.setPixel(x, y, qRgb(v, v / 3, 0));
    }
    this->HeatMaps[static_cast<std::size_t>(i)]->setPixmap(
      QPixmap::fromImage(image.scaled(240, 180, Qt::KeepAspectRatio)));
  }
}
} // namespace gui
} // namespace parallax
