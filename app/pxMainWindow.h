// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMainWindow_h
#define pxMainWindow_h

#include "pxGeometryCache.h"
#include "pxGuiExtension.h"
#include "pxGuiReporter.h"
#include "pxPluginManager.h"
#include "pxSceneDocument.h"
#include "pxSceneRenderer.h"
#include "pxViewNavigation.h"

#include <QMainWindow>
#include <QStringList>

#include <vtkSmartPointer.h> // plugins/#9: the render pass

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;
class vtkCallbackCommand;
class vtkObject;
class vtkProp;
class vtkRenderPass; // plugins/#9

namespace parallax
{
namespace gui
{
class DisplayPanel;
class LogPanel;
class PropertiesPanel;
class RenderView;
class RoomView;
class SceneLoader;
class SceneTreeModel;
class SceneTreeView;
class SelectionHighlight;
class ShadingComparison;
class ScreenWindows;
class ViewerCentredMode;
struct LoadOutcome;
struct LoadRequest;

/**
 * The Parallax desktop window: the 3D view in the centre, docks "Scene" (the scene tree),
 * "Properties" (the selected node), "Log" (messages, VTK's included), "Display" (the
 * viewer-centred set-up) and "Room" (a third-person view of screens, head and frusta), and
 * the File, Edit, View and Help menus. It owns the SceneDocument (every edit goes through it, so
 * everything is undoable), the GeometryCache filled by the SceneLoader's worker thread, and the
 * SceneRenderer that puts the scene into the view.
 *
 * The public functions are what the menus call; tests drive the window through them.
 */
class MainWindow : public QMainWindow
{
  Q_OBJECT

public:
  struct Options
  {
    /** Read and write QSettings (geometry, docks, recent files, navigation, last folder). */
    bool UseSettings = true;
    /** Load plugins (the search path, see PluginManager) at start. */
    bool LoadPlugins = true;
    /** More plugin folders, searched first (--plugin-path). */
    QStringList PluginPaths;
  };

  explicit MainWindow(QWidget* parent = nullptr);
  explicit MainWindow(const Options& options, QWidget* parent = nullptr);
  ~MainWindow() override;

  // --- Opening and saving ---
  /**
   * The command line's files: none opens the demo scene; a scene file is opened; data files
   * make a new scene (or are added to the scene file given with them).
   */
  void openStartupFiles(const QStringList& files);
  /**
   * File > Open, drag and drop, Open Recent: a scene file replaces the document (after asking
   * about unsaved changes); data files are added to the current scene as new nodes.
   */
  void openFiles(const QStringList& files);
  /** Queue scene and data files; shared by start-up, File > Open and drag and drop. */
  void enqueueFiles(const QStringList& files, bool atStartup);
  /** File > New (asks about unsaved changes); false if the user cancelled. */
  bool newScene();
  /** File > Save: to the document's file, or Save As if it has none. */
  bool save();
  /** Save to path (".parallax.json" appended if missing), atomically; false on failure. */
  bool saveTo(const QString& path);
  /** PNG of the 3D view; false (and an error shown) on failure. */
  bool exportScreenshot(const QString& path);
  /**
   * Write image as a PNG atomically (a temporary file renamed over path), so a failure never
   * leaves a truncated file or destroys an old one; false with the reason in why.
   */
  static bool writePng(const QImage& image, const QString& path, QString* why = nullptr);

  /** A load is queued or running. */
  bool isBusy() const;
  /** Process events until all loads are done; false on timeout. */
  bool waitUntilIdle(int timeoutMs = 60000);
  /** Cancel the running load and the queued ones. */
  void cancelLoading();

  // --- Editing ---
  /** Add a procedural source node (Edit > Add); returns its id. */
  NodeId addSource(const QString& source);
  NodeId addGroup();
  void deleteSelected();

  // --- Selection and view ---
  NodeId selectedNode() const;
  void selectNode(NodeId id);
  void resetView(CameraPreset preset = CameraPreset::Default);
  void setNavigationMode(ViewNavigation::Mode mode);
  ViewNavigation::Mode navigationMode() const;
  /** Render soon (coalesced); render() renders now. */
  void requestRender();

  // --- Viewer-centred display ---
  /** View > Viewer-centred display (the Display panel's switch): an undoable edit. */
  void setViewerCentred(bool on);
  bool isViewerCentred() const;
  /**
   * Put a QVTKOpenGLStereoWidget-based view (on) or the QVTKOpenGLNativeWidget one (off) in
   * the centre; the scene, camera and viewer-centred state carry over. Choosing quad-buffer
   * does this by itself when the display has a stereo visual. False if nothing changed.
   */
  bool setStereoView(bool on);
  bool isStereoView() const { return this->StereoView; }

  // --- Parts, for tests ---
  SceneDocument& document() { return this->Document; }
  GeometryCache& cache() { return this->Cache; }
  RenderView& view();
  SceneRenderer& sceneRenderer() { return *this->Renderer; }
  GuiReporter& reporter() { return this->Reporter; }
  SceneTreeView* sceneTree() const { return this->Tree; }
  SceneTreeModel* sceneModel() const { return this->TreeModel; }
  PropertiesPanel* propertiesPanel() const { return this->Properties; }
  LogPanel* logPanel() const { return this->Log; }
  DisplayPanel* displayPanel() const { return this->Display; }
  RoomView& roomView() { return *this->Room; }
  ViewerCentredMode& viewerCentred() { return *this->Viewer; }
  /** View > Window per Screen: one top-level window per screen of the display. */
  ScreenWindows& screenWindows() { return *this->Screens; }
  SelectionHighlight& highlight() { return *this->Highlight; }
  /** Errors shown to the user by this window (file + reason each), oldest first. */
  QStringList errors() const { return this->Errors; }
  void clearErrors() { this->Errors.clear(); }
  /** An action by object name ("actionSave", "actionUndo", ...). */
  QAction* action(const QString& objectName) const;

  // --- Filters and plugins ---
  /**
   * Apply a filter to a node's object (Filters menu): a new node next to the input with the
   * filter's output, the input hidden (two undo steps). Returns the new node, or NoNode with
   * the reason reported (no object, invalid parameters).
   */
  NodeId applyFilter(const std::string& filter, const FilterParameters& parameters, NodeId input);
  PluginManager& plugins() { return *this->Plugins; }
  /** The dock of a plugin panel by its name, or nullptr. */
  QDockWidget* pluginPanel(const std::string& name) const;
  /** View > Shading Comparison: a non-modal window on the current scene (deleted on close). */
  ShadingComparison* showShadingComparison();
  /** Tools > Plugins (modal). */
  void showPluginManager();
  /** Add a folder to the plugin search path (remembered), rescan and load new plugins. */
  void addPluginFolder(const QString& folder);
  /**
   * Plugins/#9 hook: View > Render pass. The named pass of RenderPassRegistry ("" = none)
   * draws the view, in viewer-centred mode each eye (vtkPxStereoPass::SetEyePass). With
   * remember, the choice goes to the settings (view/renderPass) and, as an undoable edit, to
   * the scene (extensions.render_pass). False with the reason reported (unknown pass).
   */
  bool setRenderPass(const QString& name, bool remember = true);
  QString renderPass() const { return this->RenderPassName; }

  // --- Feature areas (app/extensions/, see pxGuiExtension.h) ---
  /** Add a dock panel (object name required) with its toggle in View > Panels. */
  void addPanel(QDockWidget* dock, Qt::DockWidgetArea area);
  /** The Tools menu, for the feature areas' commands. */
  QMenu* toolsMenu() const { return this->ToolsMenu; }
  /** The Edit > Add menu (procedural sources and the feature areas' sources). */
  QMenu* addMenu() const { return this->AddMenu; }
  /** The extensions installed in this window. */
  const std::vector<std::unique_ptr<GuiExtension>>& extensions() const { return this->Extensions; }

signals:
  /** The 3D view finished rendering a frame. */
  void frameRendered();
  /**
   * The centre view was replaced (quad-buffer stereo swaps the widget): view(), its renderer
   * and its interactor are new; mouse modes and widgets must move to them.
   */
  void viewChanged();
  /** The load queue ran empty (every requested file is in the scene or reported). */
  void loadsFinished();

protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void createDocks();
  void createActions();
  void createMenus();
  void createStatusBar();
  void loadPlugins();
  void addPluginPanels();
  void populateFiltersMenu();
  void showFilterDialog(const std::string& filter);
  void readSettings();
  void writeSettings();

  void onSceneChanged(const SceneChange& change);
  void onSelectionChanged(NodeId id);
  void onPropClicked(vtkProp* prop);
  void onLoadStarted(const QString& description);
  void onLoadFinished(const LoadOutcome& outcome);
  void onLoadsIdle();
  void onProgress(double fraction, const QString& label);
  void onViewerSettingsChanged();
  void onViewerCentredChanged(bool on);
  void updateViewerReport();
  void requestRoomUpdate();
  void attachView();
  void detachView();

  bool applyRenderPass();   // plugins/#9: put RenderPassName on the view (or the eyes)
  void applySceneChoices(); // plugins/#9: the opened scene's render pass

  void enqueue(LoadRequest request);
  void addDataNodes(const QStringList& files);
  void newSceneFromData(const QStringList& files);
  void reportRendererErrors(std::size_t from, const QString& title);
  void reportError(const QString& title, const QString& text);
  bool maybeSave();
  bool saveAs();
  bool isBundledDemo(const QString& path) const;
  void storeViewCamera();
  void showOpenDialog();
  void showExportDialog();
  void populateRecentMenu();
  void updateTitle();
  void updateActions();
  void updateHighlight();
  void updateStatus();
  bool sceneHasObjects() const;
  NodeId insertionParent() const;
  std::string uniqueName(const std::string& base) const;
  std::array<double, 3> nextColor();
  QString dialogDirectory() const;
  void rememberDirectory(const QString& file);
  static void onRenderEnd(vtkObject*, unsigned long, void* clientData, void*);

  Options Settings;
  SceneDocument Document;
  GeometryCache Cache;
  GuiReporter Reporter;
  std::unique_ptr<RenderView> View;
  std::unique_ptr<SceneRenderer> Renderer;
  std::unique_ptr<SelectionHighlight> Highlight;
  std::unique_ptr<ViewNavigation> Navigation;
  std::unique_ptr<ViewerCentredMode> Viewer;
  std::unique_ptr<ScreenWindows> Screens; // after Viewer: its windows use the viewer's state
  std::unique_ptr<RoomView> Room;
  SceneLoader* Loader = nullptr;
  SceneTreeModel* TreeModel = nullptr;
  SceneTreeView* Tree = nullptr;
  PropertiesPanel* Properties = nullptr;
  LogPanel* Log = nullptr;
  DisplayPanel* Display = nullptr;
  QWidget* ViewHost = nullptr;
  QDockWidget* SceneDock = nullptr;
  QDockWidget* PropertiesDock = nullptr;
  QDockWidget* LogDock = nullptr;
  QDockWidget* DisplayDock = nullptr;
  QDockWidget* RoomDock = nullptr;
  QLabel* NodeCount = nullptr;
  QProgressBar* Progress = nullptr;
  QToolButton* CancelButton = nullptr;
  QMenu* RecentMenu = nullptr;
  QMenu* PanelsMenu = nullptr;
  QMenu* ToolsMenu = nullptr;
  QMenu* AddMenu = nullptr;
  std::vector<std::unique_ptr<GuiExtension>> Extensions;
  std::unique_ptr<PluginManager> Plugins;
  std::set<std::string> DisabledPlugins;
  std::map<std::string, QDockWidget*> PluginDocks;
  QMenu* FiltersMenu = nullptr;
  QActionGroup* NavigationGroup = nullptr;

  QAction* NewAction = nullptr;
  QAction* OpenAction = nullptr;
  QAction* SaveAction = nullptr;
  QAction* SaveAsAction = nullptr;
  QAction* ExportAction = nullptr;
  QAction* QuitAction = nullptr;
  QAction* UndoAction = nullptr;
  QAction* RedoAction = nullptr;
  QAction* DeleteAction = nullptr;
  QAction* RenameAction = nullptr;
  QAction* AddGroupAction = nullptr;
  QAction* ResetViewAction = nullptr;
  QAction* TrackballAction = nullptr;
  QAction* FlyAction = nullptr;
  QAction* ViewerCentredAction = nullptr;
  QString RenderPassName;                   // plugins/#9
  vtkSmartPointer<vtkRenderPass> PlainPass; // plugins/#9: on the renderer outside viewer mode
  bool PassOnEyes = false;                  // plugins/#9: RenderPassName is on the stereo pass
  std::string ScenePassSeen;                // plugins/#9: the scene's extensions.render_pass
  int PassGesture = 1 << 24;                // plugins/#9: undo steps of View > Render pass

  QStringList Errors;
  QString LastDirectory;
  int ListenerHandle = 0;
  unsigned Generation = 0;
  int ColorIndex = 0;
  bool RenderPending = false;
  bool UiUpdatePending = false;
  bool RoomUpdatePending = false;
  bool StereoView = false;
  bool FallbackReported = false;
  std::array<double, 16> RoomNavigation{};
  std::optional<CameraSpec> AppliedCamera; // what the view last took from the scene
  Background AppliedBackground;
  vtkCallbackCommand* FrameObserver = nullptr;
  unsigned long FrameTag = 0;
};
} // namespace gui
} // namespace parallax

#endif
