// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxRoomView.h"

#include "pxQVTKRenderView.h"

#include <QWidget>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace gui
{
namespace
{
constexpr double MainScreenColor[3] = { 0.95, 0.68, 0.28 };
constexpr double OtherScreenColor[3] = { 0.45, 0.65, 0.95 };
constexpr double LeftColor[3] = { 1.0, 0.25, 0.2 };
constexpr double RightColor[3] = { 0.2, 0.9, 0.95 };

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> sphereActor(double radius, const double color[3])
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  return actor;
}

vtkPolyData* polyOf(vtkActor* actor)
{
  return vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
}

/** Replace a line actor's geometry with segments (a0, b0), (a1, b1), ... */
void setSegments(vtkActor* actor, const std::vector<Vec3>& ends)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (std::size_t i = 0; i + 1 < ends.size(); i += 2)
  {
    const vtkIdType a = points->InsertNextPoint(ends[i].data());
    const vtkIdType b = points->InsertNextPoint(ends[i + 1].data());
    const vtkIdType ids[2] = { a, b };
    lines->InsertNextCell(2, ids);
  }
  vtkPolyData* poly = polyOf(actor);
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->Modified();
}

vtkSmartPointer<vtkActor> lineActor(const double color[3], float width)
{
  vtkNew<vtkPolyData> poly;
  auto actor = actorFor(poly);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

void onRoomKey(vtkObject*, unsigned long, void* clientData, void*)
{
  // VTK's one-key commands (wireframe, stereo, exit, ...) make no sense here: swallow them.
  static_cast<vtkCallbackCommand*>(clientData)->SetAbortFlag(1);
}
} // namespace

RoomView::RoomView(QWidget* parent)
  : View(std::make_unique<QVTKRenderView>(parent))
  , Style(vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New())
  , KeyFilter(vtkCallbackCommand::New())
{
  this->View->widget()->setObjectName("RoomView");
  this->View->widget()->setMinimumSize(120, 90);
  vtkRenderer* renderer = this->View->renderer();
  renderer->SetBackground(0.16, 0.17, 0.19);
  renderer->SetBackground2(0.30, 0.32, 0.36);
  renderer->GradientBackgroundOn();
  if (vtkRenderWindowInteractor* interactor = this->View->interactor())
  {
    interactor->SetInteractorStyle(this->Style);
    this->KeyFilter->SetCallback(&onRoomKey);
    this->KeyFilter->SetClientData(this->KeyFilter);
    this->KeyTag = interactor->AddObserver(vtkCommand::CharEvent, this->KeyFilter, 10.0f);
  }

  const double skin[3] = { 0.93, 0.80, 0.66 };
  this->Head = sphereActor(0.09, skin);
  this->Head->GetProperty()->SetOpacity(0.55);
  this->LeftEye = sphereActor(0.014, LeftColor);
  this->RightEye = sphereActor(0.014, RightColor);
  const double white[3] = { 0.95, 0.95, 0.95 };
  this->Nose = lineActor(white, 3.0f);
  this->LeftFrustum = lineActor(LeftColor, 1.5f);
  this->RightFrustum = lineActor(RightColor, 1.5f);
  const double grey[3] = { 0.8, 0.8, 0.75 };
  this->SceneBox = lineActor(grey, 1.0f);

  // Room axes at the origin, 0.25 m, coloured per line.
  vtkNew<vtkPolyData> axes;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  for (int k = 0; k < 3; ++k)
  {
    double end[3] = { 0, 0, 0 };
    end[k] = 0.25;
    const vtkIdType ids[2] = { points->InsertNextPoint(0, 0, 0), points->InsertNextPoint(end) };
    lines->InsertNextCell(2, ids);
    unsigned char c[3] = { 60, 60, 60 };
    c[k] = 240;
    colors->InsertNextTypedTuple(c);
  }
  axes->SetPoints(points);
  axes->SetLines(lines);
  axes->GetCellData()->SetScalars(colors);
  this->Axes = actorFor(axes);
  this->Axes->GetProperty()->SetLineWidth(2.0f);
  this->Axes->GetProperty()->LightingOff();

  for (vtkActor* a : { this->Head.Get(),
         this->LeftEye.Get(),
         this->RightEye.Get(),
         this->Nose.Get(),
         this->LeftFrustum.Get(),
         this->RightFrustum.Get(),
         this->SceneBox.Get(),
         this->Axes.Get() })
  {
    renderer->AddActor(a);
  }
}

RoomView::~RoomView()
{
  if (vtkRenderWindowInteractor* interactor = this->View->interactor())
  {
    interactor->RemoveObserver(this->KeyTag);
  }
  this->KeyFilter->Delete();
}

QWidget* RoomView::widget()
{
  return this->View->widget();
}

RenderView& RoomView::view()
{
  return *this->View;
}

vtkActor* RoomView::screenActor(int index) const
{
  return index >= 0 && index < this->screenCount()
           ? this->Screens[static_cast<std::size_t>(index)].Quad.Get()
           : nullptr;
}

std::string RoomView::screenLabel(int index) const
{
  return index >= 0 && index < this->screenCount()
           ? std::string(this->Screens[static_cast<std::size_t>(index)].Label->GetInput())
           : std::string();
}

vtkPolyData* RoomView::frustumLines(int eye) const
{
  return polyOf(eye == 0 ? this->LeftFrustum : this->RightFrustum);
}

void RoomView::rebuildScreens(const ViewerSettings& settings)
{
  vtkRenderer* renderer = this->View->renderer();
  for (const ScreenProps& s : this->Screens)
  {
    renderer->RemoveActor(s.Quad);
    renderer->RemoveViewProp(s.Label);
  }
  this->Screens.clear();
  for (const Screen& screen : settings.Display.Screens)
  {
    vtkNew<vtkPolyData> quad;
    vtkNew<vtkPoints> points;
    const Vec3 corners[4] = {
      screen.LowerLeft, screen.LowerRight, screen.upperRight(), screen.UpperLeft
    };
    for (const Vec3& c : corners)
    {
      points->InsertNextPoint(c.data());
    }
    vtkNew<vtkCellArray> polys;
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    polys->InsertNextCell(4, ids);
    quad->SetPoints(points);
    quad->SetPolys(polys);
    ScreenProps props;
    props.Quad = actorFor(quad);
    props.Quad->GetProperty()->SetOpacity(0.35);
    props.Quad->GetProperty()->EdgeVisibilityOn();
    props.Quad->GetProperty()->SetLineWidth(1.5f);
    props.Quad->GetProperty()->BackfaceCullingOff();
    props.Label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    props.Label->SetInput(screen.Name.c_str());
    const Vec3 c = screen.centre(), n = screen.normal();
    props.Label->SetPosition(c[0] + 0.02 * n[0], c[1] + 0.02 * n[1], c[2] + 0.02 * n[2]);
    props.Label->GetTextProperty()->SetFontSize(14);
    props.Label->GetTextProperty()->SetJustificationToCentered();
    props.Label->GetTextProperty()->SetVerticalJustificationToCentered();
    props.Label->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
    props.Label->GetTextProperty()->BoldOn();
    props.Label->GetTextProperty()->ShadowOn();
    renderer->AddActor(props.Quad);
    renderer->AddViewProp(props.Label);
    this->Screens.push_back(props);
  }
}

void RoomView::update(const ViewerSettings& settings,
  const Transform& navigation,
  const double sceneBounds[6])
{
  const bool newDisplay = !this->HaveShown || !this->Shown.sameConfiguration(settings) ||
                          this->Shown.Display.Screens.size() != settings.Display.Screens.size();
  if (newDisplay)
  {
    this->rebuildScreens(settings);
  }
  const int n = this->screenCount();
  const int main = settings.ScreenIndex >= 0 && settings.ScreenIndex < n ? settings.ScreenIndex : 0;
  for (int i = 0; i < n; ++i)
  {
    const double* c = i == main ? MainScreenColor : OtherScreenColor;
    vtkProperty* p = this->Screens[static_cast<std::size_t>(i)].Quad->GetProperty();
    p->SetColor(c[0], c[1], c[2]);
    p->SetEdgeColor(c[0], c[1], c[2]);
  }

  const HeadPose& head = settings.Head;
  this->Head->SetPosition(head.Position[0], head.Position[1], head.Position[2]);
  const Vec3 left = head.eye(Eye::Left, settings.Ipd);
  const Vec3 right = head.eye(Eye::Right, settings.Ipd);
  this->LeftEye->SetPosition(left[0], left[1], left[2]);
  this->RightEye->SetPosition(right[0], right[1], right[2]);
  const Vec3 forward = head.orientation().applyDirection({ 0.0, 0.0, -0.22 });
  setSegments(this->Nose,
    { head.Position,
      { head.Position[0] + forward[0],
        head.Position[1] + forward[1],
        head.Position[2] + forward[2] } });

  if (n > 0)
  {
    const Screen& screen = settings.Display.Screens[static_cast<std::size_t>(main)];
    const Vec3 corners[4] = {
      screen.LowerLeft, screen.LowerRight, screen.upperRight(), screen.UpperLeft
    };
    std::vector<Vec3> l, r;
    for (const Vec3& c : corners)
    {
      l.insert(l.end(), { left, c });
      r.insert(r.end(), { right, c });
    }
    setSegments(this->LeftFrustum, l);
    setSegments(this->RightFrustum, r);
  }
  else
  {
    setSegments(this->LeftFrustum, {});
    setSegments(this->RightFrustum, {});
  }

  // The scene's bounding box, as the navigation puts it into the room.
  const double* b = sceneBounds;
  std::vector<Vec3> box;
  if (b && b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5])
  {
    Vec3 p[8];
    for (int k = 0; k < 8; ++k)
    {
      p[k] = navigation.applyPoint({ b[(k & 1) ? 1 : 0], b[(k & 2) ? 3 : 2], b[(k & 4) ? 5 : 4] });
    }
    for (int k = 0; k < 8; ++k)
    {
      for (int bit : { 1, 2, 4 })
      {
        if (!(k & bit))
        {
          box.insert(box.end(), { p[k], p[k | bit] });
        }
      }
    }
  }
  setSegments(this->SceneBox, box);

  this->Shown = settings;
  this->HaveShown = true;
  if (newDisplay)
  {
    this->resetCamera();
  }
}

void RoomView::resetCamera()
{
  vtkRenderer* renderer = this->View->renderer();
  double bounds[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
  auto grow = [&bounds](const Vec3& p)
  {
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = std::min(bounds[2 * k], p[k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], p[k]);
    }
  };
  for (const Screen& s : this->Shown.Display.Screens)
  {
    grow(s.LowerLeft);
    grow(s.LowerRight);
    grow(s.UpperLeft);
    grow(s.upperRight());
  }
  grow(this->Shown.Head.Position);
  if (!(bounds[0] <= bounds[1]))
  {
    return;
  }
  const double centre[3] = {
    (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2
  };
  // From behind the default viewer (who looks along -z), to the right and above.
  const double direction[3] = { 0.55, 0.45, 1.0 };
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + direction[0], centre[1] + direction[1], centre[2] + direction[2]);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30.0);
  renderer->ResetCamera(bounds);
  renderer->ResetCameraClippingRange();
}

void RoomView::render()
{
  this->View->render();
}
} // namespace gui
} // namespace parallax
