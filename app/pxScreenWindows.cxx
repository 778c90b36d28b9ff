// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxScreenWindows.h"

#include "pxMainWindow.h"
#include "pxQVTKRenderView.h"
#include "pxSceneRenderer.h"
#include "pxViewerCentredMode.h"
#include "vtkPxStereoPass.h"

#include <QCloseEvent>
#include <QEvent>
#include <QTimer>
#include <QVBoxLayout>
#include <QWidget>

#include <algorithm>

#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace parallax
{
namespace gui
{
struct ScreenWindows::ScreenWindow
{
  std::unique_ptr<QWidget> Top;
  std::unique_ptr<QVTKRenderView> View;
  std::unique_ptr<SceneRenderer> Scene;
  vtkSmartPointer<vtkPxStereoPass> Pass = vtkSmartPointer<vtkPxStereoPass>::New();
  vtkSmartPointer<vtkMatrix4x4> Navigation = vtkSmartPointer<vtkMatrix4x4>::New();

  ~ScreenWindow()
  {
    // The pass and the scene's actors go before the window that holds their GL resources.
    if (this->View)
    {
      this->View->renderer()->SetPass(nullptr);
      this->Pass->ReleaseGraphicsResources(this->View->renderWindow());
    }
    this->Scene.reset();
    this->View.reset();
    this->Top.reset();
  }
};

ScreenWindows::ScreenWindows(MainWindow& window)
  : Main(window)
{
}

ScreenWindows::~ScreenWindows()
{
  this->setOpen(false);
}

QWidget* ScreenWindows::window(int i) const
{
  return this->Windows.at(static_cast<std::size_t>(i))->Top.get();
}

RenderView& ScreenWindows::view(int i) const
{
  return *this->Windows.at(static_cast<std::size_t>(i))->View;
}

vtkPxStereoPass* ScreenWindows::pass(int i) const
{
  return this->Windows.at(static_cast<std::size_t>(i))->Pass;
}

void ScreenWindows::setOpen(bool on)
{
  if (on == this->Open)
  {
    return;
  }
  this->Open = on;
  if (on)
  {
    if (!this->Main.isViewerCentred())
    {
      this->Main.setViewerCentred(true);
    }
    this->ListenerHandle = this->Main.document().addListener(
      [this](const SceneChange& change) { this->onSceneChanged(change); });
    this->rebuild();
    this->refresh();
  }
  else
  {
    this->Main.document().removeListener(this->ListenerHandle);
    this->ListenerHandle = -1;
    this->Windows.clear();
    this->Pending.clear();
  }
  emit this->openChanged(on);
}

void ScreenWindows::rebuild()
{
  this->Windows.clear();
  this->Pending.clear();
  const ViewerSettings& settings = this->Main.viewerCentred().settings();
  const Scene& scene = this->Main.document().scene();
  for (const Screen& screen : settings.Display.Screens)
  {
    auto w = std::make_unique<ScreenWindow>();
    w->Top = std::make_unique<QWidget>(nullptr, Qt::Window);
    w->Top->setObjectName(QString::fromStdString("ScreenWindow-" + screen.Name));
    w->Top->setWindowTitle(
      tr("Parallax: %1 screen of %2")
        .arg(QString::fromStdString(screen.Name), QString::fromStdString(settings.Display.Name)));
    auto* layout = new QVBoxLayout(w->Top.get());
    layout->setContentsMargins(0, 0, 0, 0);
    w->View = std::make_unique<QVTKRenderView>(w->Top.get());
    layout->addWidget(w->View->widget());
    // The screen's aspect ratio at a size that fits next to the main window.
    const double aspect = screen.height() > 0 ? screen.width() / screen.height() : 16.0 / 9.0;
    const int width = 480;
    w->Top->resize(width, std::max(120, static_cast<int>(width / aspect)));
    w->Scene = std::make_unique<SceneRenderer>(
      w->View->renderer(), this->Main.cache(), &this->Main.reporter());
    w->Scene->build(scene);
    w->Scene->applySettings(scene);
    w->Pass->SetNavigation(w->Navigation);
    w->View->renderer()->SetPass(w->Pass);
    w->Top->installEventFilter(this);
    w->Top->show();
    this->Windows.push_back(std::move(w));
  }
}

void ScreenWindows::onSceneChanged(const SceneChange& change)
{
  this->Pending.push_back(change);
  this->mainFrameDone();
}

void ScreenWindows::mainFrameDone()
{
  if (!this->Open || this->Scheduled)
  {
    return;
  }
  if (!this->Main.isViewerCentred())
  {
    this->setOpen(false); // the windows show the viewer-centred set-up only
    return;
  }
  this->Scheduled = true;
  QTimer::singleShot(0, this, [this]() { this->refresh(); });
}

void ScreenWindows::refresh()
{
  this->Scheduled = false;
  if (!this->Open)
  {
    return;
  }
  const ViewerSettings& settings = this->Main.viewerCentred().settings();
  if (settings.Display.Screens.size() != this->Windows.size())
  {
    this->rebuild(); // another configuration
  }
  const Scene& scene = this->Main.document().scene();
  for (const SceneChange& change : this->Pending)
  {
    for (auto& w : this->Windows)
    {
      switch (change.What)
      {
        case SceneChange::Kind::Reset:
          w->Scene->build(scene);
          w->Scene->applySettings(scene);
          break;
        case SceneChange::Kind::Structure:
          w->Scene->sync(scene);
          break;
        case SceneChange::Kind::Node:
          w->Scene->updateNode(scene, change.Id);
          break;
        case SceneChange::Kind::Settings:
          w->Scene->applySettings(scene);
          break;
      }
    }
  }
  this->Pending.clear();
  const Transform navigation = this->Main.viewerCentred().navigation();
  for (std::size_t i = 0; i < this->Windows.size(); ++i)
  {
    ScreenWindow& w = *this->Windows[i];
    w.Pass->SetScreen(settings.Display.Screens[i]);
    w.Pass->SetHeadPose(settings.Head);
    w.Pass->SetIpd(settings.Ipd);
    w.Pass->SetClippingDistances(settings.Near, settings.Far);
    w.Pass->SetStereoMode(settings.Mode);
    navigation.toVtk(w.Navigation);
    w.Navigation->Modified();
    w.View->render();
  }
}

bool ScreenWindows::eventFilter(QObject* watched, QEvent* event)
{
  if (event->type() == QEvent::Close && this->Open)
  {
    for (auto& w : this->Windows)
    {
      if (w->Top.get() == watched)
      {
        // Closing one window closes the set (they belong together); after this event.
        QTimer::singleShot(0, this, [this]() { this->setOpen(false); });
        break;
      }
    }
  }
  return QObject::eventFilter(watched, event);
}
} // namespace gui
} // namespace parallax
