// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMainWindow.h"

#include "pxAboutDialog.h"
#include "pxAtomicFile.h"
#include "pxDisplayPanel.h"
#include "pxError.h"
#include "pxExtensionEditCommand.h" // plugins/#9
#include "pxFilterForm.h"
#include "pxFilterRegistry.h"
#include "pxLogPanel.h"
#include "pxPluginManagerDialog.h"
#include "pxProceduralSources.h"
#include "pxPropertiesPanel.h"
#include "pxQVTKRenderView.h"
#include "pxQVTKStereoRenderView.h"
#include "pxReaderRegistry.h"
#include "pxRecentFiles.h"
#include "pxRenderPassRegistry.h" // plugins/#9: View > Render pass
#include "pxResources.h"
#include "pxRoomView.h"
#include "pxSceneChoices.h" // plugins/#9: the scene's render pass
#include "pxSceneFile.h"
#include "pxSceneLoader.h"
#include "pxSceneTreeModel.h"
#include "pxSceneTreeView.h"
#include "pxScreenWindows.h"
#include "pxSelectionHighlight.h"
#include "pxShadingComparison.h"
#include "pxShortcutsDialog.h"
#include "pxUserPrompts.h"
#include "pxViewerCentredMode.h"
#include "vtkPxOutputWindow.h"
#include "vtkPxStereoPass.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QProgressBar>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>
#include <QUrl>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkMapper.h>
#include <vtkMath.h>
#include <vtkPolyData.h>
#include <vtkRenderPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace parallax
{
namespace gui
{
namespace
{
const char* const SceneFilter = "Parallax scene (*.parallax.json)";

/** Colours for new nodes, so that several added files can be told apart. */
const std::array<double, 3> Palette[] = {
  { 0.90, 0.62, 0.35 }, // amber
  { 0.45, 0.70, 0.90 }, // sky
  { 0.60, 0.82, 0.50 }, // sage
  { 0.85, 0.50, 0.60 }, // rose
  { 0.75, 0.65, 0.90 }, // lavender
  { 0.95, 0.85, 0.45 }, // sand
};

QString withSceneSuffix(const QString& path)
{
  const QString suffix = QString::fromLatin1(SceneFile::Extension);
  if (path.endsWith(suffix, Qt::CaseInsensitive))
  {
    return path;
  }
  if (path.endsWith(".parallax", Qt::CaseInsensitive))
  {
    return path + ".json";
  }
  return path + suffix;
}

bool sameCamera(const CameraSpec& a, const CameraSpec& b)
{
  auto close = [](const Vec3& u, const Vec3& v)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (std::abs(u[i] - v[i]) > 1e-9 * (1.0 + std::abs(u[i]) + std::abs(v[i])))
      {
        return false;
      }
    }
    return true;
  };
  return close(a.Position, b.Position) && close(a.FocalPoint, b.FocalPoint) &&
         close(a.ViewUp, b.ViewUp) && std::abs(a.ViewAngle - b.ViewAngle) < 1e-9;
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
  : MainWindow(Options(), parent)
{
}

MainWindow::MainWindow(const Options& options, QWidget* parent)
  : QMainWindow(parent)
  , Settings(options)
{
  this->setObjectName("MainWindow");
  this->setAcceptDrops(true);
  this->setDockNestingEnabled(true);

  // VTK's warnings and errors go to the log panel from here on.
  vtkPxOutputWindow::Install(&this->Reporter);

  // The 3D view sits in a host widget of its own, so that it can be swapped for the
  // quad-buffer one without the main window's layout changing.
  this->ViewHost = new QWidget(this);
  this->ViewHost->setObjectName("ViewHost");
  auto* hostLayout = new QVBoxLayout(this->ViewHost);
  hostLayout->setContentsMargins(0, 0, 0, 0);
  this->View = std::make_unique<QVTKRenderView>(this->ViewHost);
  hostLayout->addWidget(this->View->widget());
  this->setCentralWidget(this->ViewHost);
  this->FrameObserver = vtkCallbackCommand::New();
  this->FrameObserver->SetClientData(this);
  this->FrameObserver->SetCallback(&MainWindow::onRenderEnd);
  this->Viewer = std::make_unique<ViewerCentredMode>();
  this->attachView();
  this->Screens = std::make_unique<ScreenWindows>(*this);
  connect(this, &MainWindow::frameRendered, this->Screens.get(), &ScreenWindows::mainFrameDone);

  this->Loader = new SceneLoader(this->Cache, this->Reporter, this);
  connect(this->Loader, &SceneLoader::started, this, &MainWindow::onLoadStarted);
  connect(this->Loader, &SceneLoader::finished, this, &MainWindow::onLoadFinished);
  connect(this->Loader, &SceneLoader::idle, this, &MainWindow::onLoadsIdle);
  connect(&this->Reporter, &GuiReporter::progressReported, this, &MainWindow::onProgress);

  this->createDocks();
  this->createActions();
  this->createMenus();
  this->createStatusBar();
  this->loadPlugins();
  for (auto& extension : createGuiExtensions())
  {
    extension->install(*this);
    this->Extensions.push_back(std::move(extension));
  }
  this->ToolsMenu->menuAction()->setVisible(!this->ToolsMenu->isEmpty());

  this->ListenerHandle =
    this->Document.addListener([this](const SceneChange& change) { this->onSceneChanged(change); });

  this->resize(1280, 800);
  this->readSettings();
  this->Document.reset(Scene());
  this->Reporter.info(std::string("Parallax ") + parallax::version() + " ready");
}

MainWindow::~MainWindow()
{
  // Extensions may hold the document, the view and panels: they go first.
  this->Extensions.clear();
  this->Screens.reset(); // its windows listen to the document and use the cache
  // The Display panel outlives this destructor's body (Qt deletes it later): nothing it says
  // may reach this window any more.
  disconnect(this->Display, nullptr, this, nullptr);
  this->Display->stopTrajectory();
  // Stop the worker before the cache it fills goes away.
  delete this->Loader;
  this->Loader = nullptr;
  this->Document.removeListener(this->ListenerHandle);
  // These listen to the document, which is destroyed before Qt deletes child widgets.
  delete this->Properties;
  this->Properties = nullptr;
  delete this->Tree;
  this->Tree = nullptr;
  delete this->TreeModel;
  this->TreeModel = nullptr;
  this->detachView();
  this->Viewer.reset();
  this->FrameObserver->Delete();
  auto* output = vtkPxOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance());
  if (output && output->GetReporter() == &this->Reporter)
  {
    vtkPxOutputWindow::Install(nullptr);   // also drops the vtkLogger callback to our reporter
    vtkOutputWindow::SetInstance(nullptr); // back to VTK's default output window (stderr)
  }
}

// ---------------------------------------------------------------------------------------------
// Construction

void MainWindow::createDocks()
{
  this->TreeModel = new SceneTreeModel(this->Document, this);
  this->Tree = new SceneTreeView(this->TreeModel);
  connect(this->Tree, &SceneTreeView::currentNodeChanged, this, &MainWindow::onSelectionChanged);
  connect(this->TreeModel, &SceneTreeModel::filesDropped, this, &MainWindow::openFiles);
  connect(this->TreeModel,
    &SceneTreeModel::editFailed,
    this,
    [this](const QString& why) { this->reportError(tr("Edit refused"), why); });
  this->SceneDock = new QDockWidget(tr("Scene"), this);
  this->SceneDock->setObjectName("SceneDock");
  this->SceneDock->setWidget(this->Tree);
  this->addDockWidget(Qt::LeftDockWidgetArea, this->SceneDock);

  this->Properties = new PropertiesPanel(this->Document);
  connect(this->Properties,
    &PropertiesPanel::editFailed,
    this,
    [this](const QString& why) { this->reportError(tr("Edit refused"), why); });
  this->PropertiesDock = new QDockWidget(tr("Properties"), this);
  this->PropertiesDock->setObjectName("PropertiesDock");
  // Scrollable, so the panel never forces a minimum window height.
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName("PropertiesScroll");
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(this->Properties);
  this->PropertiesDock->setWidget(scroll);
  this->addDockWidget(Qt::LeftDockWidgetArea, this->PropertiesDock);
  this->splitDockWidget(this->SceneDock, this->PropertiesDock, Qt::Vertical);

  this->Log = new LogPanel;
  connect(&this->Reporter, &GuiReporter::messageReported, this->Log, &LogPanel::append);
  this->LogDock = new QDockWidget(tr("Log"), this);
  this->LogDock->setObjectName("LogDock");
  this->LogDock->setWidget(this->Log);
  this->addDockWidget(Qt::BottomDockWidgetArea, this->LogDock);

  this->Display = new DisplayPanel(this->Document, &this->Reporter);
  connect(this->Display,
    &DisplayPanel::errorOccurred,
    this,
    [this](const QString& title, const QString& text) { this->reportError(title, text); });
  connect(
    this->Display, &DisplayPanel::settingsChanged, this, &MainWindow::onViewerSettingsChanged);
  connect(
    this->Display, &DisplayPanel::viewerCentredChanged, this, &MainWindow::onViewerCentredChanged);
  // Plugins/#9 hook: the last connected head tracker is remembered in the settings.
  connect(this->Display,
    &DisplayPanel::trackerConnected,
    this,
    [this](const QString& spec)
    {
      if (this->Settings.UseSettings)
      {
        QSettings("Parallax", "Parallax").setValue("tracker/spec", spec);
      }
    });
  this->DisplayDock = new QDockWidget(tr("Display"), this);
  this->DisplayDock->setObjectName("DisplayDock");
  auto* displayScroll = new QScrollArea(this);
  displayScroll->setObjectName("DisplayScroll");
  displayScroll->setWidgetResizable(true);
  displayScroll->setFrameShape(QFrame::NoFrame);
  displayScroll->setWidget(this->Display);
  this->DisplayDock->setWidget(displayScroll);
  this->addDockWidget(Qt::RightDockWidgetArea, this->DisplayDock);

  this->RoomDock = new QDockWidget(tr("Room"), this);
  this->RoomDock->setObjectName("RoomDock");
  this->Room = std::make_unique<RoomView>(this->RoomDock);
  this->RoomDock->setWidget(this->Room->widget());
  this->addDockWidget(Qt::RightDockWidgetArea, this->RoomDock);
  this->splitDockWidget(this->DisplayDock, this->RoomDock, Qt::Vertical);

  this->resizeDocks({ this->SceneDock, this->PropertiesDock }, { 360, 360 }, Qt::Horizontal);
  this->resizeDocks({ this->DisplayDock }, { 280 }, Qt::Horizontal);
  this->resizeDocks({ this->DisplayDock, this->RoomDock }, { 420, 220 }, Qt::Vertical);
  this->resizeDocks({ this->SceneDock, this->PropertiesDock }, { 300, 300 }, Qt::Vertical);
  this->resizeDocks({ this->LogDock }, { 140 }, Qt::Vertical);
}

void MainWindow::createActions()
{
  auto make = [this](const char* name, const QString& text, const QKeySequence& key = {})
  {
    auto* a = new QAction(text, this);
    a->setObjectName(QString::fromLatin1(name));
    if (!key.isEmpty())
    {
      a->setShortcut(key);
    }
    this->addAction(a); // shortcuts work even while a dock has focus
    return a;
  };

  this->NewAction = make("actionNew", tr("&New Scene"), QKeySequence::New);
  connect(this->NewAction, &QAction::triggered, this, [this]() { this->newScene(); });
  this->OpenAction = make("actionOpen", tr("&Open..."), QKeySequence::Open);
  connect(this->OpenAction, &QAction::triggered, this, &MainWindow::showOpenDialog);
  this->SaveAction = make("actionSave", tr("&Save"), QKeySequence(QStringLiteral("Ctrl+S")));
  connect(this->SaveAction, &QAction::triggered, this, [this]() { this->save(); });
  this->SaveAsAction =
    make("actionSaveAs", tr("Save &As..."), QKeySequence(QStringLiteral("Ctrl+Shift+S")));
  connect(this->SaveAsAction, &QAction::triggered, this, [this]() { this->saveAs(); });
  this->ExportAction = make(
    "actionExportScreenshot", tr("&Export Screenshot..."), QKeySequence(QStringLiteral("Ctrl+E")));
  connect(this->ExportAction, &QAction::triggered, this, &MainWindow::showExportDialog);
  this->QuitAction = make("actionQuit", tr("&Quit"), QKeySequence(QStringLiteral("Ctrl+Q")));
  this->QuitAction->setMenuRole(QAction::QuitRole);
  connect(this->QuitAction, &QAction::triggered, this, &QWidget::close);

  this->UndoAction = make("actionUndo", tr("&Undo"), QKeySequence(QStringLiteral("Ctrl+Z")));
  connect(this->UndoAction,
    &QAction::triggered,
    this,
    [this]()
    {
      this->Document.undo();
      this->updateActions();
      this->updateTitle();
    });
  this->RedoAction = make("actionRedo", tr("&Redo"), QKeySequence(QStringLiteral("Ctrl+Shift+Z")));
  this->RedoAction->setShortcuts(
    { QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y")) });
  connect(this->RedoAction,
    &QAction::triggered,
    this,
    [this]()
    {
      this->Document.redo();
      // SceneDocument::redo notifies before it advances its index, so the listener saw the
      // state before the redo: update again now.
      this->updateActions();
      this->updateTitle();
    });
  this->DeleteAction = make("actionDelete", tr("&Delete Node"), QKeySequence::Delete);
  connect(this->DeleteAction, &QAction::triggered, this, &MainWindow::deleteSelected);
  this->RenameAction = make("actionRename", tr("Re&name Node"), QKeySequence(Qt::Key_F2));
  connect(this->RenameAction, &QAction::triggered, this, [this]() { this->Tree->renameCurrent(); });
  this->AddGroupAction =
    make("actionAddGroup", tr("Add &Group"), QKeySequence(QStringLiteral("Ctrl+G")));
  connect(this->AddGroupAction, &QAction::triggered, this, [this]() { this->addGroup(); });

  this->ResetViewAction = make("actionResetView", tr("&Reset View"), QKeySequence(Qt::Key_R));
  connect(this->ResetViewAction, &QAction::triggered, this, [this]() { this->resetView(); });

  this->NavigationGroup = new QActionGroup(this);
  this->TrackballAction = make("actionTrackball", tr("&Trackball Navigation"));
  this->TrackballAction->setCheckable(true);
  this->TrackballAction->setChecked(true);
  this->TrackballAction->setActionGroup(this->NavigationGroup);
  this->TrackballAction->setStatusTip(tr("Drag to rotate about the focal point"));
  connect(this->TrackballAction,
    &QAction::triggered,
    this,
    [this]()
    {
      this->setNavigationMode(ViewNavigation::Mode::Trackball);
      this->statusBar()->showMessage(
        tr("Trackball: drag to rotate, middle-drag to pan, wheel to zoom"), 5000);
    });
  this->FlyAction = make("actionFly", tr("&Fly Navigation"));
  this->FlyAction->setCheckable(true);
  this->FlyAction->setActionGroup(this->NavigationGroup);
  this->FlyAction->setStatusTip(tr("Hold the left button to fly, steer with the mouse"));
  connect(this->FlyAction,
    &QAction::triggered,
    this,
    [this]()
    {
      this->setNavigationMode(ViewNavigation::Mode::Fly);
      this->statusBar()->showMessage(tr("Fly: hold the left button to fly forward, the right one "
                                        "to fly back; steer with the mouse or the arrow keys"),
        5000);
    });

  this->ViewerCentredAction = make("actionViewerCentred",
    tr("&Viewer-centred Display"),
    QKeySequence(QStringLiteral("Ctrl+Shift+V")));
  this->ViewerCentredAction->setCheckable(true);
  this->ViewerCentredAction->setStatusTip(
    tr("Render for a tracked head in front of the Display panel's screen"));
  connect(this->ViewerCentredAction,
    &QAction::toggled,
    this,
    [this](bool on) { this->setViewerCentred(on); });

  // The tree's context menu.
  this->Tree->setContextMenuPolicy(Qt::ActionsContextMenu);
  this->Tree->addAction(this->RenameAction);
  this->Tree->addAction(this->DeleteAction);
  this->Tree->addAction(this->AddGroupAction);
}

void MainWindow::loadPlugins()
{
  this->Plugins =
    std::make_unique<PluginManager>(ReaderRegistry::instance(), FilterRegistry::instance());
  if (!this->Settings.LoadPlugins)
  {
    return;
  }
  QStringList folders = this->Settings.PluginPaths;
  if (this->Settings.UseSettings)
  {
    QSettings settings("Parallax", "Parallax");
    folders += settings.value("plugins/paths").toStringList();
    for (const QString& name : settings.value("plugins/disabled").toStringList())
    {
      this->DisabledPlugins.insert(name.toStdString());
    }
  }
  for (const QString& folder : folders)
  {
    this->Plugins->addSearchPath(folder.toStdString());
  }
  this->Plugins->scan();
  this->Plugins->loadAll(this->DisabledPlugins);
  for (const PluginRecord& r : this->Plugins->plugins())
  {
    if (r.Status == PluginRecord::State::Failed)
    {
      this->Reporter.warning("plugin " + r.Path + ": " + r.Error);
    }
    else if (r.Status == PluginRecord::State::Loaded)
    {
      this->Reporter.info("plugin " + r.Name + " " + r.Version + " loaded from " + r.Path);
    }
    for (const std::string& w : r.Warnings) // plugins/#9: e.g. a Python script that failed
    {
      this->Reporter.warning("plugin " + r.Name + ": " + w);
    }
  }
  this->addPluginPanels();
}

void MainWindow::addPluginPanels()
{
  for (const PanelEntry& panel : this->Plugins->panels())
  {
    if (this->PluginDocks.count(panel.Name))
    {
      continue;
    }
    PanelContext context;
    context.Parent = this;
    context.Document = &this->Document;
    context.RequestRender = [this]() { this->requestRender(); };
    QWidget* widget = nullptr;
    try
    {
      widget = panel.Create ? panel.Create(context) : nullptr;
    }
    catch (const std::exception& e)
    {
      this->Reporter.error("plugin panel " + panel.Name + ": " + e.what());
      continue;
    }
    if (!widget)
    {
      this->Reporter.error("plugin panel " + panel.Name + ": the plugin created no widget");
      continue;
    }
    auto* dock = new QDockWidget(QString::fromStdString(panel.Title), this);
    dock->setObjectName(QString::fromStdString("PluginDock_" + panel.Name));
    dock->setWidget(widget);
    this->addPanel(dock, Qt::RightDockWidgetArea);
    dock->hide(); // View > Panels shows it (and the window state remembers it)
    this->PluginDocks[panel.Name] = dock;
  }
}

QDockWidget* MainWindow::pluginPanel(const std::string& name) const
{
  auto it = this->PluginDocks.find(name);
  return it == this->PluginDocks.end() ? nullptr : it->second;
}

ShadingComparison* MainWindow::showShadingComparison()
{
  auto* dialog = new ShadingComparison(this->Document.scene(), this->Cache, &this->Reporter, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->show();
  dialog->refresh();
  return dialog;
}

void MainWindow::showPluginManager()
{
  PluginManagerDialog dialog(*this->Plugins, this->DisabledPlugins, this);
  connect(&dialog,
    &PluginManagerDialog::loadAtStartChanged,
    this,
    [this](const QString& name, bool on)
    {
      if (on)
      {
        this->DisabledPlugins.erase(name.toStdString());
      }
      else
      {
        this->DisabledPlugins.insert(name.toStdString());
      }
      if (this->Settings.UseSettings)
      {
        QStringList disabled;
        for (const auto& n : this->DisabledPlugins)
        {
          disabled << QString::fromStdString(n);
        }
        QSettings("Parallax", "Parallax").setValue("plugins/disabled", disabled);
      }
      this->statusBar()->showMessage(
        tr("%1 will %2 at the next start").arg(name, on ? tr("load") : tr("not load")), 5000);
    });
  connect(&dialog, &PluginManagerDialog::folderAdded, this, &MainWindow::addPluginFolder);
  if (qEnvironmentVariableIsSet("PARALLAX_GUI_NONINTERACTIVE"))
  {
    dialog.show();
    QCoreApplication::processEvents();
    return;
  }
  dialog.exec();
}

void MainWindow::addPluginFolder(const QString& folder)
{
  this->Plugins->addSearchPath(folder.toStdString());
  if (this->Settings.UseSettings)
  {
    QSettings settings("Parallax", "Parallax");
    QStringList paths = settings.value("plugins/paths").toStringList();
    if (!paths.contains(folder))
    {
      paths << folder;
      settings.setValue("plugins/paths", paths);
    }
  }
  this->Plugins->scan();
  this->Plugins->loadAll(this->DisabledPlugins);
  for (const PluginRecord& r : this->Plugins->plugins())
  {
    if (r.Status == PluginRecord::State::Failed && r.Path.rfind(folder.toStdString(), 0) == 0)
    {
      this->Reporter.warning("plugin " + r.Path + ": " + r.Error);
    }
  }
  this->addPluginPanels();
}

void MainWindow::populateFiltersMenu()
{
  this->FiltersMenu->clear();
  const Node* selected = this->Document.scene().find(this->selectedNode());
  const bool usable = selected && selected->Object.Type != ObjectSpec::Kind::None;
  for (const FilterEntry& entry : FilterRegistry::instance().entries())
  {
    QAction* a = this->FiltersMenu->addAction(QString::fromStdString(entry.Label));
    a->setObjectName(QString::fromStdString("actionFilter_" + entry.Name));
    a->setStatusTip(QString::fromStdString(entry.Help));
    a->setToolTip(QString::fromStdString(entry.Help));
    a->setEnabled(usable);
    const std::string name = entry.Name;
    connect(a, &QAction::triggered, this, [this, name]() { this->showFilterDialog(name); });
  }
}

void MainWindow::showFilterDialog(const std::string& filter)
{
  const NodeId input = this->selectedNode();
  const FilterEntry* entry = FilterRegistry::instance().find(filter);
  if (!entry || !this->Document.scene().find(input))
  {
    return;
  }
  QDialog dialog(this);
  dialog.setObjectName("filterDialog");
  dialog.setWindowTitle(tr("Apply %1").arg(QString::fromStdString(entry->Label)));
  auto* layout = new QVBoxLayout(&dialog);
  auto* help = new QLabel(QString::fromStdString(entry->Help), &dialog);
  help->setWordWrap(true);
  auto* form = new FilterForm(&dialog);
  form->setFilter(filter);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  layout->addWidget(help);
  layout->addWidget(form);
  layout->addWidget(buttons);
  if (qEnvironmentVariableIsSet("PARALLAX_GUI_NONINTERACTIVE"))
  {
    this->applyFilter(filter, form->values(), input); // the defaults, as OK would
    return;
  }
  if (dialog.exec() == QDialog::Accepted)
  {
    this->applyFilter(filter, form->values(), input);
  }
}

NodeId MainWindow::applyFilter(const std::string& filter,
  const FilterParameters& parameters,
  NodeId input)
{
  const Node* source = this->Document.scene().find(input);
  if (!source || source->Object.Type == ObjectSpec::Kind::None)
  {
    this->reportError(tr("Apply filter"), tr("Select an object to filter first."));
    return NoNode;
  }
  const std::string problem = FilterRegistry::instance().validate(filter, parameters);
  if (!problem.empty())
  {
    this->reportError(tr("Apply filter"), QString::fromStdString(problem));
    return NoNode;
  }
  const FilterEntry* entry = FilterRegistry::instance().find(filter);
  Node node;
  node.Name = this->uniqueName(entry->Label + " of " + source->Name);
  node.Object.Type = ObjectSpec::Kind::Filter;
  node.Object.Filter = filter;
  node.Object.FilterParams = parameters;
  node.Object.Inputs.push_back(source->Object);
  node.Xform = source->Xform;
  node.Look = source->Look;
  const NodeId parent = source->Parent;
  const auto& siblings = this->Document.scene().children(parent);
  const auto at = std::find(siblings.begin(), siblings.end(), input);
  const int index = at == siblings.end() ? -1 : static_cast<int>(at - siblings.begin()) + 1;
  const std::size_t errorsBefore = this->Renderer->errors().size();
  const NodeId id = this->Document.addNode(node, parent, index);
  this->Document.setVisible(input, false);
  this->selectNode(id);
  this->reportRendererErrors(errorsBefore, tr("Apply filter"));
  // The polygon count before and after (the seed's trade-off between polygons and speed).
  const auto polygons = [this](NodeId n) -> long long
  {
    vtkActor* actor = this->Renderer->actor(n);
    auto* poly = actor && actor->GetMapper()
                   ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())
                   : nullptr;
    return poly ? static_cast<long long>(poly->GetNumberOfPolys() + poly->GetNumberOfStrips()) : -1;
  };
  const long long before = polygons(input);
  const long long after = polygons(id);
  if (before > 0 && after >= 0)
  {
    const QString text =
      tr("%1: %2 -> %3 polygons (%4 %)")
        .arg(QString::fromStdString(node.Name))
        .arg(before)
        .arg(after)
        .arg(100.0 * static_cast<double>(after) / static_cast<double>(before), 0, 'f', 1);
    this->Reporter.info(text.toStdString());
    this->statusBar()->showMessage(text, 10000);
  }
  return id;
}

void MainWindow::addPanel(QDockWidget* dock, Qt::DockWidgetArea area)
{
  this->addDockWidget(area, dock);
  QAction* toggle = dock->toggleViewAction();
  toggle->setObjectName("actionToggle" + dock->objectName());
  this->PanelsMenu->addAction(toggle);
}

void MainWindow::createMenus()
{
  QMenu* file = this->menuBar()->addMenu(tr("&File"));
  file->addAction(this->NewAction);
  file->addAction(this->OpenAction);
  this->RecentMenu = file->addMenu(tr("Open &Recent"));
  this->RecentMenu->setObjectName("menuRecent");
  connect(this->RecentMenu, &QMenu::aboutToShow, this, &MainWindow::populateRecentMenu);
  this->populateRecentMenu();
  file->addSeparator();
  file->addAction(this->SaveAction);
  file->addAction(this->SaveAsAction);
  file->addAction(this->ExportAction);
  file->addSeparator();
  file->addAction(this->QuitAction);

  QMenu* edit = this->menuBar()->addMenu(tr("&Edit"));
  edit->addAction(this->UndoAction);
  edit->addAction(this->RedoAction);
  edit->addSeparator();
  QMenu* add = edit->addMenu(tr("&Add"));
  add->setObjectName("menuAdd");
  this->AddMenu = add;
  for (const ProceduralSources::SourceInfo& source : ProceduralSources::all())
  {
    QString label = QString::fromStdString(source.Name);
    if (!label.isEmpty())
    {
      label[0] = label[0].toUpper();
    }
    QAction* a = add->addAction(label);
    a->setObjectName("actionAdd_" + QString::fromStdString(source.Name));
    a->setStatusTip(QString::fromStdString(source.Help));
    a->setToolTip(QString::fromStdString(source.Help));
    const QString name = QString::fromStdString(source.Name);
    connect(a, &QAction::triggered, this, [this, name]() { this->addSource(name); });
  }
  edit->addAction(this->AddGroupAction);
  edit->addSeparator();
  edit->addAction(this->RenameAction);
  edit->addAction(this->DeleteAction);

  QMenu* view = this->menuBar()->addMenu(tr("&View"));
  view->addAction(this->ResetViewAction);
  QMenu* presets = view->addMenu(tr("&Camera"));
  presets->setObjectName("menuCamera");
  const struct
  {
    const char* Name;
    QString Text;
    QKeySequence Key;
    CameraPreset Preset;
  } cameras[] = {
    { "actionViewFront", tr("&Front"), QKeySequence(Qt::Key_1), CameraPreset::Front },
    { "actionViewBack", tr("&Back"), QKeySequence(QStringLiteral("Ctrl+1")), CameraPreset::Back },
    { "actionViewRight", tr("&Right"), QKeySequence(Qt::Key_3), CameraPreset::Right },
    { "actionViewLeft", tr("&Left"), QKeySequence(QStringLiteral("Ctrl+3")), CameraPreset::Left },
    { "actionViewTop", tr("&Top"), QKeySequence(Qt::Key_7), CameraPreset::Top },
    { "actionViewBottom",
      tr("B&ottom"),
      QKeySequence(QStringLiteral("Ctrl+7")),
      CameraPreset::Bottom },
    { "actionViewIsometric", tr("&Isometric"), QKeySequence(Qt::Key_0), CameraPreset::Isometric },
  };
  for (const auto& c : cameras)
  {
    auto* a = new QAction(c.Text, this);
    a->setObjectName(QString::fromLatin1(c.Name));
    a->setShortcut(c.Key);
    this->addAction(a);
    const CameraPreset preset = c.Preset;
    connect(a, &QAction::triggered, this, [this, preset]() { this->resetView(preset); });
    presets->addAction(a);
  }
  view->addSeparator();
  view->addAction(this->TrackballAction);
  view->addAction(this->FlyAction);
  view->addSeparator();
  QAction* compare = view->addAction(tr("Shading &Comparison..."));
  compare->setObjectName("actionShadingComparison");
  compare->setStatusTip(tr("Flat, Gouraud, Phong and hybrid side by side, with heat maps"));
  connect(compare, &QAction::triggered, this, [this]() { this->showShadingComparison(); });
  view->addSeparator();
  view->addAction(this->ViewerCentredAction);
  {
    // One top-level window per screen of the display (CAVE walls, workbench surfaces).
    QAction* perScreen = view->addAction(tr("&Window per Screen"));
    perScreen->setObjectName("actionScreenWindows");
    perScreen->setCheckable(true);
    perScreen->setStatusTip(
      tr("Open a window for every screen of the display, each drawn for the tracked head"));
    connect(perScreen, &QAction::toggled, this, [this](bool on) { this->Screens->setOpen(on); });
    connect(this->Screens.get(),
      &ScreenWindows::openChanged,
      perScreen,
      [perScreen](bool open)
      {
        const QSignalBlocker block(perScreen);
        perScreen->setChecked(open);
      });
  }
  // Plugins/#9 hook: View > Render pass, the passes of RenderPassRegistry (built-in and
  // plugins'); "None" draws the scene as usual.
  QMenu* passes = view->addMenu(tr("Render &Pass"));
  passes->setObjectName("menuRenderPass");
  auto* passGroup = new QActionGroup(passes);
  connect(passes,
    &QMenu::aboutToShow,
    this,
    [this, passes, passGroup]()
    {
      const QString current = this->RenderPassName;
      passes->clear();
      const auto& entries = RenderPassRegistry::instance().entries();
      QStringList names{ QString() };
      for (const auto& e : entries)
      {
        names << QString::fromStdString(e.Name);
      }
      for (const QString& name : names)
      {
        const RenderPassEntry* e = RenderPassRegistry::instance().find(name.toStdString());
        QAction* a = passes->addAction(e ? QString::fromStdString(e->Label) : tr("&None"));
        a->setObjectName("actionRenderPass_" + (name.isEmpty() ? QStringLiteral("none") : name));
        a->setCheckable(true);
        a->setChecked(name == current);
        a->setActionGroup(passGroup);
        if (e)
        {
          a->setStatusTip(QString::fromStdString(e->Help + " [" + e->Provider + "]"));
        }
        connect(a, &QAction::triggered, this, [this, name]() { this->setRenderPass(name); });
      }
    });
  view->addSeparator();
  QMenu* panels = view->addMenu(tr("&Panels"));
  this->PanelsMenu = panels;
  for (QDockWidget* dock :
    { this->SceneDock, this->PropertiesDock, this->LogDock, this->DisplayDock, this->RoomDock })
  {
    QAction* toggle = dock->toggleViewAction();
    toggle->setObjectName("actionToggle" + dock->objectName());
    panels->addAction(toggle);
  }
  this->SceneDock->toggleViewAction()->setShortcut(QKeySequence(QStringLiteral("Alt+1")));
  this->PropertiesDock->toggleViewAction()->setShortcut(QKeySequence(QStringLiteral("Alt+2")));
  this->LogDock->toggleViewAction()->setShortcut(QKeySequence(QStringLiteral("Alt+3")));
  this->DisplayDock->toggleViewAction()->setShortcut(QKeySequence(QStringLiteral("Alt+4")));
  this->RoomDock->toggleViewAction()->setShortcut(QKeySequence(QStringLiteral("Alt+5")));

  this->FiltersMenu = this->menuBar()->addMenu(tr("Fi&lters"));
  this->FiltersMenu->setObjectName("menuFilters");
  connect(this->FiltersMenu, &QMenu::aboutToShow, this, &MainWindow::populateFiltersMenu);
  this->populateFiltersMenu();

  this->ToolsMenu = this->menuBar()->addMenu(tr("&Tools"));
  this->ToolsMenu->setObjectName("menuTools");
  QAction* pluginsAction = this->ToolsMenu->addAction(tr("&Plugins..."));
  pluginsAction->setObjectName("actionPlugins");
  pluginsAction->setStatusTip(tr("Loaded and available plugins, their errors, load at start"));
  connect(pluginsAction, &QAction::triggered, this, &MainWindow::showPluginManager);
  this->ToolsMenu->addSeparator();

  QMenu* help = this->menuBar()->addMenu(tr("&Help"));
  QAction* shortcuts = help->addAction(tr("&Keyboard Shortcuts"));
  shortcuts->setObjectName("actionShortcuts");
  shortcuts->setShortcut(QKeySequence(Qt::Key_F1));
  this->addAction(shortcuts);
  connect(shortcuts,
    &QAction::triggered,
    this,
    [this]()
    {
      ShortcutsDialog dialog(this->menuBar(), this);
      dialog.exec();
    });
  QAction* about = help->addAction(tr("&About Parallax"));
  about->setObjectName("actionAbout");
  about->setMenuRole(QAction::AboutRole);
  connect(about,
    &QAction::triggered,
    this,
    [this]()
    {
      AboutDialog dialog(this);
      dialog.exec();
    });
}

void MainWindow::createStatusBar()
{
  this->Progress = new QProgressBar(this);
  this->Progress->setRange(0, 1000);
  this->Progress->setMaximumWidth(220);
  this->Progress->setTextVisible(false);
  this->Progress->hide();
  this->CancelButton = new QToolButton(this);
  this->CancelButton->setObjectName("CancelLoadButton");
  this->CancelButton->setText(tr("Cancel"));
  this->CancelButton->setToolTip(tr("Stop loading (Esc)"));
  this->CancelButton->setShortcut(QKeySequence(Qt::Key_Escape));
  this->CancelButton->hide();
  connect(this->CancelButton, &QToolButton::clicked, this, &MainWindow::cancelLoading);
  this->NodeCount = new QLabel(this);
  this->statusBar()->addPermanentWidget(this->Progress);
  this->statusBar()->addPermanentWidget(this->CancelButton);
  this->statusBar()->addPermanentWidget(this->NodeCount);
}

// ---------------------------------------------------------------------------------------------
// Settings

void MainWindow::readSettings()
{
  if (!this->Settings.UseSettings)
  {
    return;
  }
  QSettings settings("Parallax", "Parallax");
  const QByteArray geometry = settings.value("window/geometry").toByteArray();
  if (!geometry.isEmpty())
  {
    this->restoreGeometry(geometry);
  }
  const QByteArray state = settings.value("window/state").toByteArray();
  if (!state.isEmpty())
  {
    this->restoreState(state);
  }
  this->setNavigationMode(ViewNavigation::parseMode(settings.value("navigation/mode").toString()));
  this->LastDirectory = settings.value("files/lastDirectory").toString();
  // Plugins/#9 hook: the remembered render pass (plugins are loaded by now) and tracker.
  const QString pass = settings.value("view/renderPass").toString();
  if (!pass.isEmpty())
  {
    this->setRenderPass(pass, false);
  }
  const QString tracker = settings.value("tracker/spec").toString();
  if (!tracker.isEmpty())
  {
    this->Display->setTrackerSource(tracker);
  }
}

void MainWindow::writeSettings()
{
  if (!this->Settings.UseSettings)
  {
    return;
  }
  QSettings settings("Parallax", "Parallax");
  settings.setValue("window/geometry", this->saveGeometry());
  settings.setValue("window/state", this->saveState());
  settings.setValue("navigation/mode", ViewNavigation::modeName(this->navigationMode()));
  settings.setValue("files/lastDirectory", this->LastDirectory);
}

QString MainWindow::dialogDirectory() const
{
  if (!this->LastDirectory.isEmpty() && QFileInfo(this->LastDirectory).isDir())
  {
    return this->LastDirectory;
  }
  if (!this->Document.path().empty())
  {
    return QFileInfo(QString::fromStdString(this->Document.path())).absolutePath();
  }
  return QDir::homePath();
}

void MainWindow::rememberDirectory(const QString& file)
{
  this->LastDirectory = QFileInfo(file).absolutePath();
  if (this->Settings.UseSettings)
  {
    QSettings("Parallax", "Parallax").setValue("files/lastDirectory", this->LastDirectory);
  }
}

// ---------------------------------------------------------------------------------------------
// Opening

void MainWindow::enqueue(LoadRequest request)
{
  request.Generation = this->Generation;
  this->Loader->enqueue(request);
}

void MainWindow::openStartupFiles(const QStringList& files)
{
  if (files.isEmpty())
  {
    try
    {
      LoadRequest request;
      request.What = LoadRequest::Kind::OpenScene;
      request.Paths << QString::fromStdString(parallax::demoScenePath());
      request.ConfirmedUndoCount = this->Document.undoCount();
      this->enqueue(request);
    }
    catch (const parallax::Error& e)
    {
      this->reportError(tr("Demo scene missing"), QString::fromStdString(e.what()));
    }
    return;
  }
  this->enqueueFiles(files, true);
}

void MainWindow::openFiles(const QStringList& files)
{
  this->enqueueFiles(files, false);
}

void MainWindow::enqueueFiles(const QStringList& files, bool atStartup)
{
  QStringList scenes;
  QStringList dataFiles;
  for (const QString& f : files)
  {
    (SceneFile::isSceneFile(f.toStdString()) ? scenes : dataFiles) << f;
  }
  if (!scenes.isEmpty())
  {
    // At start-up there is nothing to save yet.
    if (!atStartup && !this->maybeSave())
    {
      return;
    }
    LoadRequest request;
    request.What = LoadRequest::Kind::OpenScene;
    request.Paths << scenes.first();
    request.ConfirmedUndoCount = this->Document.undoCount();
    this->enqueue(request);
    for (int i = 1; i < scenes.size(); ++i)
    {
      this->Reporter.warning("only one scene can be open; ignoring " + scenes[i].toStdString());
    }
  }
  if (!dataFiles.isEmpty())
  {
    LoadRequest request;
    // At start-up, data files without a scene make a new scene; later they are added.
    request.What =
      (atStartup && scenes.isEmpty()) ? LoadRequest::Kind::NewFromData : LoadRequest::Kind::AddData;
    request.Paths = dataFiles;
    this->enqueue(request);
  }
}

bool MainWindow::isBusy() const
{
  return this->Loader && this->Loader->isBusy();
}

bool MainWindow::waitUntilIdle(int timeoutMs)
{
  const bool done = this->Loader->waitForIdle(timeoutMs);
  QApplication::processEvents(); // the coalesced render and the last status updates
  return done;
}

void MainWindow::cancelLoading()
{
  if (this->isBusy())
  {
    this->Reporter.info("cancelling...");
    this->Loader->cancelAll();
  }
}

void MainWindow::onLoadStarted(const QString& description)
{
  this->statusBar()->showMessage(description + "...");
  this->Progress->setValue(0);
  this->Progress->show();
  this->CancelButton->show();
}

void MainWindow::onProgress(double fraction, const QString& label)
{
  if (!this->isBusy())
  {
    return;
  }
  this->Progress->setValue(static_cast<int>(std::lround(fraction * 1000.0)));
  if (!label.isEmpty())
  {
    this->statusBar()->showMessage(label);
  }
}

void MainWindow::onLoadsIdle()
{
  this->Progress->hide();
  this->CancelButton->hide();
  this->statusBar()->clearMessage();
  this->updateStatus();
  emit this->loadsFinished();
}

void MainWindow::onLoadFinished(const LoadOutcome& outcome)
{
  for (const QString& error : outcome.Errors)
  {
    this->reportError(tr("Cannot open file"), error);
  }
  if (outcome.Cancelled)
  {
    this->Reporter.info("loading cancelled");
    this->statusBar()->showMessage(tr("Loading cancelled"), 4000);
    return;
  }
  if (outcome.Request.Generation != this->Generation)
  {
    return; // the document was replaced (File > New) while this was loading
  }
  switch (outcome.Request.What)
  {
    case LoadRequest::Kind::OpenScene:
    {
      if (!outcome.Loaded)
      {
        return;
      }
      if (this->Document.isModified() &&
          this->Document.undoCount() != outcome.Request.ConfirmedUndoCount && !this->maybeSave())
      {
        return; // edited while loading and the user kept the edits
      }
      const QString path = QFileInfo(outcome.Request.Paths.first()).absoluteFilePath();
      this->Document.reset(*outcome.Loaded, path.toStdString());
      this->applySceneChoices(); // plugins/#9
      this->reportRendererErrors(0, tr("Some objects could not be loaded"));
      if (this->Settings.UseSettings)
      {
        RecentFiles::add(path);
      }
      this->rememberDirectory(path);
      this->Reporter.info("opened " + path.toStdString() + " (" +
                          std::to_string(this->Document.scene().size()) + " nodes)");
      break;
    }
    case LoadRequest::Kind::AddData:
      this->addDataNodes(outcome.Files);
      break;
    case LoadRequest::Kind::NewFromData:
      this->newSceneFromData(outcome.Files);
      break;
  }
}

void MainWindow::addDataNodes(const QStringList& files)
{
  if (files.isEmpty())
  {
    return;
  }
  const bool hadObjects = this->sceneHasObjects();
  const std::size_t errorsBefore = this->Renderer->errors().size();
  NodeId last = NoNode;
  for (const QString& file : files)
  {
    Node node;
    node.Name = this->uniqueName(QFileInfo(file).fileName().toStdString());
    node.Object.Type = ObjectSpec::Kind::File;
    node.Object.File = file.toStdString(); // absolute; saving writes it relative to the scene
    node.Look.Color = this->nextColor();
    last = this->Document.addNode(node, NoNode);
    if (vtkActor* actor = this->Renderer->actor(last))
    {
      auto* poly = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
      if (poly)
      {
        this->Reporter.info("added " + file.toStdString() + ": " +
                            std::to_string(poly->GetNumberOfPoints()) + " points, " +
                            std::to_string(poly->GetNumberOfCells()) + " cells");
      }
    }
    if (this->Settings.UseSettings)
    {
      RecentFiles::add(file);
    }
    this->rememberDirectory(file);
  }
  this->reportRendererErrors(errorsBefore, tr("Cannot show file"));
  if (!hadObjects)
  {
    this->Renderer->resetCamera(CameraPreset::Default);
  }
  this->selectNode(last);
  this->requestRender();
}

void MainWindow::newSceneFromData(const QStringList& files)
{
  if (files.isEmpty())
  {
    return;
  }
  Scene scene;
  scene.Name =
    files.size() == 1 ? QFileInfo(files.first()).fileName().toStdString() : std::string("Untitled");
  for (const QString& file : files)
  {
    Node node;
    node.Name = QFileInfo(file).fileName().toStdString();
    node.Object.Type = ObjectSpec::Kind::File;
    node.Object.File = file.toStdString();
    node.Look.Color = this->nextColor();
    scene.add(node);
    if (this->Settings.UseSettings)
    {
      RecentFiles::add(file);
    }
    this->rememberDirectory(file);
  }
  this->Document.reset(std::move(scene));
  this->reportRendererErrors(0, tr("Cannot show file"));
}

void MainWindow::reportRendererErrors(std::size_t from, const QString& title)
{
  const std::vector<std::string>& errors = this->Renderer->errors();
  for (std::size_t i = from; i < errors.size(); ++i)
  {
    // The renderer has already written them to the log; show and record them.
    const QString text = QString::fromStdString(errors[i]);
    this->Errors << text;
    UserPrompts::showError(this, title, text);
  }
}

void MainWindow::reportError(const QString& title, const QString& text)
{
  this->Errors << text;
  this->Reporter.error(text.toStdString());
  UserPrompts::showError(this, title, text);
}

void MainWindow::showOpenDialog()
{
  QStringList patterns{ "*.parallax.json" };
  for (const std::string& e : ReaderRegistry::instance().extensions())
  {
    const QString ext = QString::fromStdString(e);
    patterns << "*" + ext << "*" + ext.toUpper();
  }
  const QString filter = tr("Scenes and data (%1)").arg(patterns.join(' ')) + ";;" +
                         QString::fromLatin1(SceneFilter) + ";;" +
                         QString::fromStdString(ReaderRegistry::instance().fileDialogFilter()) +
                         ";;" + tr("All files (*)");
  const QStringList files =
    QFileDialog::getOpenFileNames(this, tr("Open Scene or Data"), this->dialogDirectory(), filter);
  if (!files.isEmpty())
  {
    this->rememberDirectory(files.first());
    this->openFiles(files);
  }
}

void MainWindow::populateRecentMenu()
{
  this->RecentMenu->clear();
  const QStringList files = this->Settings.UseSettings ? RecentFiles::list() : QStringList();
  int n = 0;
  for (const QString& file : files)
  {
    ++n;
    const QString label = (n < 10 ? QString("&%1 ").arg(n) : QString("1&0 ")) +
                          QFileInfo(file).fileName().replace('&', "&&");
    QAction* a = this->RecentMenu->addAction(label);
    a->setToolTip(file);
    a->setStatusTip(file);
    connect(a,
      &QAction::triggered,
      this,
      [this, file]()
      {
        if (!QFileInfo::exists(file))
        {
          this->reportError(tr("Cannot open file"), file + ": " + tr("file not found"));
          RecentFiles::remove(file);
          return;
        }
        this->openFiles({ file });
      });
  }
  if (files.isEmpty())
  {
    this->RecentMenu->addAction(tr("(none)"))->setEnabled(false);
  }
  this->RecentMenu->addSeparator();
  QAction* clear = this->RecentMenu->addAction(tr("&Clear Recent Files"));
  clear->setObjectName("actionClearRecent");
  clear->setEnabled(!files.isEmpty());
  connect(clear, &QAction::triggered, this, []() { RecentFiles::clear(); });
}

// ---------------------------------------------------------------------------------------------
// Saving

bool MainWindow::maybeSave()
{
  if (!this->Document.isModified())
  {
    return true;
  }
  switch (UserPrompts::askToSave(this, QString::fromStdString(this->Document.scene().Name)))
  {
    case UserPrompts::SaveChoice::Save:
      return this->save();
    case UserPrompts::SaveChoice::Discard:
      return true;
    case UserPrompts::SaveChoice::Cancel:
      break;
  }
  return false;
}

bool MainWindow::newScene()
{
  if (!this->maybeSave())
  {
    return false;
  }
  this->Loader->cancelAll();
  ++this->Generation;
  this->Document.reset(Scene());
  this->Renderer->resetCamera(CameraPreset::Default);
  this->requestRender();
  return true;
}

bool MainWindow::isBundledDemo(const QString& path) const
{
  try
  {
    // Any scene of the bundled demo folder (demo.parallax.json, workbench.parallax.json).
    const QString demo = QString::fromStdString(parallax::demoScenePath());
    const QFileInfo target(path);
    return QFileInfo(demo).canonicalFilePath() == target.canonicalFilePath() ||
           (target.exists() && SceneFile::isSceneFile(path.toStdString()) &&
             QFileInfo(demo).canonicalPath() == target.canonicalPath());
  }
  catch (const parallax::Error&)
  {
    return false;
  }
}

bool MainWindow::save()
{
  const QString path = QString::fromStdString(this->Document.path());
  if (path.isEmpty() || this->isBundledDemo(path))
  {
    return this->saveAs(); // never overwrite the bundled demo
  }
  return this->saveTo(path);
}

bool MainWindow::saveAs()
{
  QString suggestion = QString::fromStdString(this->Document.scene().Name);
  suggestion.replace(QRegularExpression("[^A-Za-z0-9_. -]"), "_");
  if (suggestion.isEmpty())
  {
    suggestion = "scene";
  }
  const QString start = QDir(this->dialogDirectory()).filePath(withSceneSuffix(suggestion));
  const QString path = QFileDialog::getSaveFileName(
    this, tr("Save Scene As"), start, QString::fromLatin1(SceneFilter));
  if (path.isEmpty())
  {
    return false;
  }
  return this->saveTo(path);
}

void MainWindow::storeViewCamera()
{
  // In viewer-centred mode the mouse moves the scene in the room; the normal view is kept aside.
  const CameraSpec view =
    this->Viewer->isEnabled() ? this->Viewer->normalCamera() : this->Renderer->currentCamera();
  const std::optional<CameraSpec>& stored = this->Document.scene().Camera;
  if (!stored || !sameCamera(*stored, view))
  {
    this->Document.setCamera(view);
  }
}

bool MainWindow::saveTo(const QString& requested)
{
  const QString path = QFileInfo(withSceneSuffix(requested)).absoluteFilePath();
  if (this->isBundledDemo(path))
  {
    this->reportError(tr("Cannot save"),
      path + ": " + tr("this is the bundled demo scene; save a copy under another name"));
    return false;
  }
  this->storeViewCamera(); // the saved scene opens with the view as it is now
  try
  {
    const Scene& scene = this->Document.scene();
    const auto display = scene.Extensions.find("display");
    if (display == scene.Extensions.end())
    {
      SceneFile::save(scene, path.toStdString());
    }
    else
    {
      // A configuration file named by path stays found from the new folder.
      Scene copy = scene;
      copy.Extensions["display"] = ViewerSettings::relocateDisplaySection(
        display->second, scene.BaseDir, QFileInfo(path).absolutePath().toStdString());
      SceneFile::save(copy, path.toStdString());
    }
  }
  catch (const std::exception& e)
  {
    this->reportError(tr("Cannot save"), QString::fromStdString(e.what()));
    return false;
  }
  this->Document.setPath(path.toStdString());
  this->Document.markClean();
  if (this->Settings.UseSettings)
  {
    RecentFiles::add(path);
  }
  this->rememberDirectory(path);
  this->Reporter.info("saved " + path.toStdString());
  this->statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
  this->updateTitle();
  this->updateActions();
  return true;
}

void MainWindow::showExportDialog()
{
  QString name = QString::fromStdString(this->Document.scene().Name);
  name.replace(QRegularExpression("[^A-Za-z0-9_. -]"), "_");
  if (name.endsWith(QLatin1String(".parallax.json")))
  {
    name.chop(14);
  }
  const QString start =
    QDir(this->dialogDirectory()).filePath((name.isEmpty() ? "view" : name) + ".png");
  QString path =
    QFileDialog::getSaveFileName(this, tr("Export Screenshot"), start, tr("PNG image (*.png)"));
  if (path.isEmpty())
  {
    return;
  }
  if (!path.endsWith(".png", Qt::CaseInsensitive))
  {
    path += ".png";
  }
  this->exportScreenshot(path);
}

bool MainWindow::writePng(const QImage& image, const QString& path, QString* why)
{
  try
  {
    parallax::writeFileAtomically(path.toStdString(),
      [&image, &path](const std::string& temp)
      {
        if (!image.save(QString::fromStdString(temp), "PNG"))
        {
          throw parallax::Error(path.toStdString(), "cannot write the PNG image");
        }
      });
  }
  catch (const std::exception& e)
  {
    if (why)
    {
      *why = QString::fromStdString(e.what());
    }
    return false;
  }
  return true;
}

bool MainWindow::exportScreenshot(const QString& path)
{
  const QImage image = this->View->grabFrame();
  if (image.isNull())
  {
    this->reportError(tr("Cannot export screenshot"), path + ": " + tr("the 3D view is not shown"));
    return false;
  }
  QString why;
  if (!writePng(image, path, &why))
  {
    this->reportError(tr("Cannot export screenshot"), why);
    return false;
  }
  this->Reporter.info("wrote screenshot " + path.toStdString() + " (" +
                      std::to_string(image.width()) + "x" + std::to_string(image.height()) + ")");
  this->statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
  return true;
}

// ---------------------------------------------------------------------------------------------
// Editing

bool MainWindow::sceneHasObjects() const
{
  const Scene& scene = this->Document.scene();
  for (NodeId id : scene.depthFirst())
  {
    if (scene.at(id).Object.Type != ObjectSpec::Kind::None)
    {
      return true;
    }
  }
  return false;
}

NodeId MainWindow::insertionParent() const
{
  const Node* node = this->Document.scene().find(this->selectedNode());
  if (!node)
  {
    return NoNode;
  }
  return node->Object.Type == ObjectSpec::Kind::None ? node->Id : node->Parent;
}

std::string MainWindow::uniqueName(const std::string& base) const
{
  std::set<std::string> used;
  const Scene& scene = this->Document.scene();
  for (NodeId id : scene.depthFirst())
  {
    used.insert(scene.at(id).Name);
  }
  if (!used.count(base))
  {
    return base;
  }
  for (int n = 2;; ++n)
  {
    std::string candidate = base + " " + std::to_string(n);
    if (!used.count(candidate))
    {
      return candidate;
    }
  }
}

std::array<double, 3> MainWindow::nextColor()
{
  constexpr int count = static_cast<int>(sizeof(Palette) / sizeof(Palette[0]));
  return Palette[(this->ColorIndex++) % count];
}

NodeId MainWindow::addSource(const QString& source)
{
  const ProceduralSources::SourceInfo* info = ProceduralSources::find(source.toStdString());
  if (!info)
  {
    this->reportError(tr("Cannot add"), tr("unknown procedural source '%1'").arg(source));
    return NoNode;
  }
  const bool hadObjects = this->sceneHasObjects();
  const std::size_t errorsBefore = this->Renderer->errors().size();
  Node node;
  node.Name = this->uniqueName(info->Name);
  node.Object.Type = ObjectSpec::Kind::Source;
  node.Object.Source = info->Name;
  node.Look.Color = this->nextColor();
  const NodeId id = this->Document.addNode(node, this->insertionParent());
  this->reportRendererErrors(errorsBefore, tr("Cannot add"));
  if (!hadObjects)
  {
    this->Renderer->resetCamera(CameraPreset::Default);
  }
  this->selectNode(id);
  this->requestRender();
  return id;
}

NodeId MainWindow::addGroup()
{
  Node node;
  node.Name = this->uniqueName("group");
  const NodeId id = this->Document.addNode(node, this->insertionParent());
  this->selectNode(id);
  return id;
}

void MainWindow::deleteSelected()
{
  const NodeId id = this->selectedNode();
  if (id == NoNode || !this->Document.scene().find(id))
  {
    return;
  }
  try
  {
    this->Document.removeNode(id);
  }
  catch (const std::exception& e)
  {
    this->reportError(tr("Cannot delete"), QString::fromStdString(e.what()));
  }
}

// ---------------------------------------------------------------------------------------------
// Document, selection, view

void MainWindow::onSceneChanged(const SceneChange& change)
{
  const Scene& scene = this->Document.scene();
  switch (change.What)
  {
    case SceneChange::Kind::Reset:
      this->Viewer->disable(); // the new scene decides (its display section)
      if (this->PassOnEyes)
      {
        this->applyRenderPass(); // plugins/#9: back on the plain view
      }
      try
      {
        this->ScenePassSeen = SceneChoices::renderPass(scene);
      }
      catch (const std::exception&)
      {
        this->ScenePassSeen.clear();
      }
      this->Renderer->build(scene);
      this->Renderer->applySettings(scene);
      this->AppliedCamera = scene.Camera;
      this->AppliedBackground = scene.Back;
      this->Viewer->invalidateFit();
      break;
    case SceneChange::Kind::Structure:
      this->Renderer->sync(scene);
      this->Viewer->invalidateFit();
      break;
    case SceneChange::Kind::Node:
      this->Renderer->updateNode(scene, change.Id);
      break;
    case SceneChange::Kind::Settings:
    {
      // Plugins/#9: the scene's render pass changed (undo, redo of View > Render pass).
      std::string stored;
      try
      {
        stored = SceneChoices::renderPass(scene);
      }
      catch (const std::exception&)
      {
        stored = this->ScenePassSeen;
      }
      if (stored != this->ScenePassSeen)
      {
        this->ScenePassSeen = stored;
        this->setRenderPass(QString::fromStdString(stored), false);
      }
      // Only when the camera or background really changed: other settings (the display
      // sections, the name) must not move the view.
      const bool sameCameraSpec =
        this->AppliedCamera.has_value() == scene.Camera.has_value() &&
        (!scene.Camera || sameCamera(*this->AppliedCamera, *scene.Camera));
      const bool sameBackground = this->AppliedBackground.Gradient == scene.Back.Gradient &&
                                  this->AppliedBackground.Top == scene.Back.Top &&
                                  this->AppliedBackground.Bottom == scene.Back.Bottom;
      if (!sameCameraSpec || !sameBackground)
      {
        if (this->Viewer->isEnabled())
        {
          // The active camera navigates the room: the scene's camera is the normal one.
          const CameraSpec navigation = this->Renderer->currentCamera();
          this->Renderer->applySettings(scene);
          this->Viewer->setNormalCamera(this->Renderer->currentCamera());
          this->Renderer->applyCamera(navigation);
        }
        else
        {
          this->Renderer->applySettings(scene);
        }
        this->AppliedCamera = scene.Camera;
        this->AppliedBackground = scene.Back;
      }
      break;
    }
  }
  this->Display->sceneChanged(change);
  this->updateHighlight();
  this->updateTitle();
  this->updateActions();
  this->updateStatus();
  this->requestRender();
  // Again once the edit has fully returned (see the Redo action).
  if (!this->UiUpdatePending)
  {
    this->UiUpdatePending = true;
    QTimer::singleShot(0,
      this,
      [this]()
      {
        this->UiUpdatePending = false;
        this->updateTitle();
        this->updateActions();
      });
  }
}

NodeId MainWindow::selectedNode() const
{
  return this->Tree ? this->Tree->currentNode() : NoNode;
}

void MainWindow::selectNode(NodeId id)
{
  this->Tree->selectNode(id);
}

void MainWindow::onSelectionChanged(NodeId id)
{
  this->Properties->setNode(id);
  this->updateHighlight();
  this->updateActions();
  this->requestRender();
}

void MainWindow::onPropClicked(vtkProp* prop)
{
  this->selectNode(prop ? this->Renderer->nodeOf(prop) : NoNode);
}

void MainWindow::updateHighlight()
{
  const Scene& scene = this->Document.scene();
  const NodeId selected = this->selectedNode();
  if (!scene.find(selected))
  {
    this->Highlight->hide();
    return;
  }
  double bounds[6] = { VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  std::vector<NodeId> stack{ selected };
  while (!stack.empty())
  {
    const NodeId id = stack.back();
    stack.pop_back();
    const Node& node = scene.at(id);
    stack.insert(stack.end(), node.Children.begin(), node.Children.end());
    vtkActor* actor = this->Renderer->actor(id);
    if (!actor || !actor->GetVisibility())
    {
      continue;
    }
    const double* b = actor->GetBounds();
    if (!b || b[0] > b[1])
    {
      continue;
    }
    for (std::size_t k = 0; k < 3; ++k)
    {
      bounds[2 * k] = std::min(bounds[2 * k], b[2 * k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], b[2 * k + 1]);
    }
  }
  this->Highlight->show(bounds);
}

void MainWindow::resetView(CameraPreset preset)
{
  if (this->Viewer->isEnabled())
  {
    // The scene is fitted to the display; presets would only turn it about.
    this->Viewer->resetNavigation();
    this->statusBar()->showMessage(
      tr("Viewer-centred: the scene is fitted to the display again"), 4000);
    this->requestRoomUpdate();
    this->requestRender();
    return;
  }
  this->Renderer->resetCamera(preset);
  this->requestRender();
}

void MainWindow::setNavigationMode(ViewNavigation::Mode mode)
{
  this->Navigation->setMode(mode);
  (mode == ViewNavigation::Mode::Fly ? this->FlyAction : this->TrackballAction)->setChecked(true);
  if (this->Settings.UseSettings)
  {
    QSettings("Parallax", "Parallax").setValue("navigation/mode", ViewNavigation::modeName(mode));
  }
}

ViewNavigation::Mode MainWindow::navigationMode() const
{
  return this->Navigation->mode();
}

RenderView& MainWindow::view()
{
  return *this->View;
}

void MainWindow::requestRender()
{
  if (this->RenderPending)
  {
    return;
  }
  this->RenderPending = true;
  QTimer::singleShot(0,
    this,
    [this]()
    {
      this->RenderPending = false;
      this->View->render();
    });
}

void MainWindow::onRenderEnd(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<MainWindow*>(clientData);
  if (self->Viewer && self->Viewer->isEnabled())
  {
    // The room view shows where the navigation put the scene; it renders later, not inside
    // this frame.
    const std::array<double, 16> navigation = self->Viewer->navigation().rowMajor();
    if (navigation != self->RoomNavigation)
    {
      self->requestRoomUpdate();
    }
    QTimer::singleShot(0, self, [self]() { self->updateViewerReport(); });
  }
  emit self->frameRendered();
}

void MainWindow::updateTitle()
{
  const Scene& scene = this->Document.scene();
  const QString name = scene.Name.empty() ? tr("Untitled") : QString::fromStdString(scene.Name);
  const QString file = this->Document.path().empty()
                         ? tr("not saved")
                         : QFileInfo(QString::fromStdString(this->Document.path())).fileName();
  this->setWindowTitle(QString("%1%2 \u2014 %3 \u2014 Parallax")
                         .arg(name, this->Document.isModified() ? "*" : "", file));
}

void MainWindow::updateActions()
{
  const bool canUndo = this->Document.canUndo();
  const bool canRedo = this->Document.canRedo();
  this->UndoAction->setEnabled(canUndo);
  this->UndoAction->setText(
    canUndo ? tr("&Undo %1").arg(QString::fromStdString(this->Document.undoText())) : tr("&Undo"));
  this->RedoAction->setEnabled(canRedo);
  this->RedoAction->setText(
    canRedo ? tr("&Redo %1").arg(QString::fromStdString(this->Document.redoText())) : tr("&Redo"));
  const bool selected = this->Document.scene().find(this->selectedNode()) != nullptr;
  this->DeleteAction->setEnabled(selected);
  this->RenameAction->setEnabled(selected);
}

void MainWindow::updateStatus()
{
  const std::size_t nodes = this->Document.scene().size();
  this->NodeCount->setText(nodes == 1 ? tr("1 node") : tr("%1 nodes").arg(nodes));
}

QAction* MainWindow::action(const QString& objectName) const
{
  return this->findChild<QAction*>(objectName);
}

// ---------------------------------------------------------------------------------------------
// Viewer-centred display

void MainWindow::attachView()
{
  this->Renderer =
    std::make_unique<SceneRenderer>(this->View->renderer(), this->Cache, &this->Reporter);
  this->Highlight = std::make_unique<SelectionHighlight>(this->View->renderer());
  this->Navigation = std::make_unique<ViewNavigation>(*this->View);
  connect(this->Navigation.get(), &ViewNavigation::propClicked, this, &MainWindow::onPropClicked);
  // Viewer-centred frames are drawn for the tracked eye: pick along its line of sight.
  this->Navigation->setPickFunction(
    [this](double x, double y) -> std::optional<vtkProp*>
    {
      if (!this->Viewer->isEnabled())
      {
        return std::nullopt;
      }
      return this->Viewer->pick(x, y);
    });
  this->FrameTag =
    this->View->renderWindow()->AddObserver(vtkCommand::EndEvent, this->FrameObserver);
  this->Viewer->attach(this->View.get(), this->Renderer.get());
}

void MainWindow::detachView()
{
  this->Viewer->attach(nullptr, nullptr); // turns the pass off, the normal camera comes back
  this->View->renderWindow()->RemoveObserver(this->FrameTag);
  this->Navigation.reset();
  this->Highlight.reset();
  this->Renderer.reset();
}

bool MainWindow::setStereoView(bool on)
{
  if (on == this->StereoView)
  {
    return false;
  }
  const bool viewerCentred = this->Viewer->isEnabled();
  const ViewNavigation::Mode mode = this->Navigation->mode();
  this->Viewer->disable(); // the normal camera is back on the renderer
  const CameraSpec camera = this->Renderer->currentCamera();
  this->detachView();
  std::unique_ptr<RenderView> old = std::move(this->View);
  QWidget* oldWidget = old->widget();
  const bool hadFocus = oldWidget->hasFocus();
  this->ViewHost->layout()->removeWidget(oldWidget);
  if (on)
  {
    this->View = std::make_unique<QVTKStereoRenderView>(this->ViewHost);
  }
  else
  {
    this->View = std::make_unique<QVTKRenderView>(this->ViewHost);
  }
  this->ViewHost->layout()->addWidget(this->View->widget());
  // The old widget first: it releases its OpenGL resources while its context still exists.
  delete oldWidget;
  old.reset();
  this->StereoView = on;
  if (hadFocus)
  {
    this->View->widget()->setFocus();
  }

  this->attachView();
  const Scene& scene = this->Document.scene();
  this->Renderer->build(scene);
  this->Renderer->applySettings(scene);
  this->Renderer->applyCamera(camera);
  this->Navigation->setMode(mode);
  if (viewerCentred)
  {
    this->Viewer->enable(this->Display->settings());
  }
  this->PlainPass = nullptr; // plugins/#9: it belonged to the old view's context
  this->applyRenderPass();
  this->updateHighlight();
  this->Reporter.info(on ? "3D view: QVTKOpenGLStereoWidget (quad-buffer capable)"
                         : "3D view: QVTKOpenGLNativeWidget");
  emit this->viewChanged();
  this->requestRender();
  return true;
}

// ---------------------------------------------------------------------------------------------
// Render pass (plugins/#9 hook)

bool MainWindow::setRenderPass(const QString& name, bool remember)
{
  if (!name.isEmpty() && !RenderPassRegistry::instance().find(name.toStdString()))
  {
    this->Reporter.error("unknown render pass '" + name.toStdString() +
                         "' (known: " + RenderPassRegistry::instance().names() + ")");
    return false;
  }
  const QString previous = this->RenderPassName;
  this->RenderPassName = name;
  if (!this->applyRenderPass())
  {
    this->RenderPassName = previous;
    this->applyRenderPass();
    return false;
  }
  if (remember)
  {
    if (this->Settings.UseSettings)
    {
      QSettings("Parallax", "Parallax").setValue("view/renderPass", name);
    }
    const Scene& scene = this->Document.scene();
    std::string stored;
    try
    {
      stored = SceneChoices::renderPass(scene);
    }
    catch (const std::exception&)
    {
      stored = "\n"; // not a string: replaced
    }
    if (stored != name.toStdString())
    {
      this->ScenePassSeen = name.toStdString();
      this->Document.execute(std::make_unique<ExtensionEditCommand>(
        ExtensionEditCommand::Sections{ { "extensions",
          SceneChoices::withEntry(scene, SceneChoices::RenderPassKey, name.toStdString()) } },
        name.isEmpty() ? std::string("Render pass: none") : "Render pass: " + name.toStdString(),
        ++this->PassGesture)); // one undo step per choice
    }
  }
  this->requestRender();
  return true;
}

bool MainWindow::applyRenderPass()
{
  vtkRenderer* renderer = this->View->renderer();
  vtkRenderWindow* window = renderer->GetRenderWindow();
  const std::string name = this->RenderPassName.toStdString();
  try
  {
    if (this->Viewer->isEnabled())
    {
      // Viewer-centred: the pass draws each eye around the stereo pass's eye scene pass.
      vtkPxStereoPass* stereo = this->Viewer->pass();
      vtkSmartPointer<vtkRenderPass> eyes =
        name.empty()
          ? nullptr
          : RenderPassRegistry::instance().create(name, renderer, stereo->GetEyeScenePass());
      if (vtkRenderPass* old = stereo->GetEyePass())
      {
        old->ReleaseGraphicsResources(window);
      }
      stereo->SetEyePass(eyes);
      if (this->PlainPass)
      {
        this->PlainPass->ReleaseGraphicsResources(window);
        this->PlainPass = nullptr;
      }
      this->PassOnEyes = true;
    }
    else
    {
      vtkSmartPointer<vtkRenderPass> pass =
        name.empty() ? nullptr : RenderPassRegistry::instance().create(name, renderer);
      if (this->PlainPass)
      {
        this->PlainPass->ReleaseGraphicsResources(window);
      }
      renderer->SetPass(pass);
      this->PlainPass = pass;
      this->PassOnEyes = false;
    }
  }
  catch (const std::exception& failure)
  {
    this->Reporter.error(failure.what());
    return false;
  }
  this->requestRender();
  return true;
}

void MainWindow::applySceneChoices()
{
  try
  {
    const std::string pass = SceneChoices::renderPass(this->Document.scene());
    if (!pass.empty() && QString::fromStdString(pass) != this->RenderPassName)
    {
      this->setRenderPass(QString::fromStdString(pass), false);
    }
  }
  catch (const std::exception& e)
  {
    this->reportError(tr("Render pass"), QString::fromUtf8(e.what()));
  }
}

void MainWindow::setViewerCentred(bool on)
{
  this->Display->setViewerCentred(on);
}

bool MainWindow::isViewerCentred() const
{
  return this->Viewer->isEnabled();
}

void MainWindow::onViewerCentredChanged(bool on)
{
  const QSignalBlocker block(this->ViewerCentredAction);
  this->ViewerCentredAction->setChecked(on);
  this->statusBar()->showMessage(
    on ? tr("Viewer-centred display: %1, screen '%2'")
           .arg(QString::fromStdString(this->Display->settings().Display.Name),
             QString::fromStdString(this->Display->settings().screen().Name))
       : tr("Viewer-centred display off"),
    4000);
}

void MainWindow::onViewerSettingsChanged()
{
  const ViewerSettings& settings = this->Display->settings();
  const bool on = this->Display->isViewerCentred();
  QString why;
  if (on && settings.Mode == StereoMode::QuadBuffer && !this->Viewer->windowHasQuadBuffer() &&
      !this->StereoView)
  {
    // A stereo-capable widget can only help if the display has a stereo visual.
    static int supported = -1;
    static QString reason;
    if (supported < 0)
    {
      supported = QVTKStereoRenderView::displaySupportsQuadBuffer(&reason) ? 1 : 0;
    }
    why = reason;
    if (supported == 1)
    {
      this->setStereoView(true);
    }
  }
  else if (on && settings.Mode == StereoMode::QuadBuffer && !this->Viewer->windowHasQuadBuffer())
  {
    why = tr("the display offers no stereo (quad-buffer) OpenGL visual");
  }
  if (on)
  {
    if (this->Viewer->isEnabled())
    {
      this->Viewer->apply(settings);
    }
    else
    {
      this->Viewer->enable(settings);
    }
  }
  else
  {
    this->Viewer->disable();
    this->Viewer->apply(settings);
  }
  {
    const QSignalBlocker block(this->ViewerCentredAction);
    this->ViewerCentredAction->setChecked(on);
  }
  if (this->Viewer->isEnabled() != this->PassOnEyes)
  {
    this->applyRenderPass(); // plugins/#9: the pass moves between the view and the eyes
  }

  // Quad-buffer without a stereo view: say so once per request, and what is shown instead.
  const StereoMode shown = this->Viewer->expectedMode(settings.Mode);
  const bool fallback = on && settings.Mode == StereoMode::QuadBuffer && shown != settings.Mode;
  if (fallback && !this->FallbackReported)
  {
    const QString text =
      tr("Quad-buffer stereo needs a stereo-capable 3D view (QVTKOpenGLStereoWidget on a display "
         "with a stereo OpenGL visual): %1; showing %2 instead")
        .arg(why.isEmpty() ? tr("this view has none") : why,
          QString::fromLatin1(stereoModeName(shown)));
    this->Reporter.warning(text.toStdString());
    this->statusBar()->showMessage(text, 10000);
  }
  this->FallbackReported = fallback;
  this->updateViewerReport();
  this->requestRoomUpdate();
  this->requestRender();
}

void MainWindow::updateViewerReport()
{
  if (!this->Display)
  {
    return;
  }
  const ViewerSettings& settings = this->Display->settings();
  if (!this->Viewer->isEnabled())
  {
    this->Display->setReport(tr("Viewer-centred display is off: the main view shows the normal "
                                "camera."));
    return;
  }
  const StereoMode shown = this->Viewer->expectedMode(settings.Mode);
  QString text = tr("Main view: screen '%1', %2")
                   .arg(QString::fromStdString(settings.screen().Name),
                     QString::fromLatin1(stereoModeName(shown)));
  if (shown != settings.Mode)
  {
    text += tr(" (quad-buffer is not available in this view: fallback)");
  }
  if (!this->Viewer->eyesInFront() || !this->Viewer->pass()->GetLastRenderValid())
  {
    text += tr(". The head is on or behind this screen: nothing can be shown.");
  }
  this->Display->setReport(text);
}

void MainWindow::requestRoomUpdate()
{
  if (this->RoomUpdatePending || !this->Room)
  {
    return;
  }
  this->RoomUpdatePending = true;
  QTimer::singleShot(0,
    this,
    [this]()
    {
      this->RoomUpdatePending = false;
      double bounds[6];
      this->Renderer->visibleBounds(bounds);
      // Off, the room shows where the fit would put the scene.
      const Transform navigation =
        this->Viewer->isEnabled()
          ? this->Viewer->navigation()
          : ViewerCentredMode::fitToDisplay(bounds, this->Display->settings().Display);
      this->RoomNavigation = navigation.rowMajor();
      this->Room->update(this->Display->settings(), navigation, bounds);
      this->Room->render();
    });
}

// ---------------------------------------------------------------------------------------------
// Events

void MainWindow::closeEvent(QCloseEvent* event)
{
  if (!this->maybeSave())
  {
    event->ignore();
    return;
  }
  this->Loader->cancelAll();
  this->Loader->waitForIdle(30000);
  this->writeSettings();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
  if (!SceneTreeModel::localFiles(event->mimeData()).isEmpty())
  {
    event->acceptProposedAction();
  }
}

void MainWindow::dropEvent(QDropEvent* event)
{
  const QStringList files = SceneTreeModel::localFiles(event->mimeData());
  if (files.isEmpty())
  {
    return;
  }
  event->acceptProposedAction();
  // Questions (unsaved changes) must not be asked inside the drop.
  QTimer::singleShot(0, this, [this, files]() { this->openFiles(files); });
}
} // namespace gui
} // namespace parallax
