// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSceneLoader_h
#define pxSceneLoader_h

#include "pxScene.h"

#include <QFutureWatcher>
#include <QObject>
#include <QQueue>
#include <QStringList>

#include <cstddef>
#include <memory>

namespace parallax
{
class GeometryCache;

namespace gui
{
class GuiReporter;

/** What to load. */
struct LoadRequest
{
  enum class Kind
  {
    OpenScene,  // Paths[0] is a scene file that replaces the document
    AddData,    // data files that become new nodes of the current scene
    NewFromData // data files that become a new, unmodified scene
  };
  Kind What = Kind::AddData;
  QStringList Paths;
  /** OpenScene: the undo count when the user agreed to drop unsaved changes. */
  std::size_t ConfirmedUndoCount = 0;
  /**
   * The generation of the document the request was made for: File > New starts a new one,
   * and loads queued before it are dropped. (Opening a scene does not: data files queued
   * after a scene file are meant for that scene.)
   */
  unsigned Generation = 0;
};

/** What a load produced; applied to the document on the GUI thread. */
struct LoadOutcome
{
  LoadRequest Request;
  bool Cancelled = false;
  /** OpenScene: the parsed scene (its objects are in the cache). */
  std::shared_ptr<Scene> Loaded;
  /** Data files read into the cache (absolute paths). */
  QStringList Files;
  /** One "file: reason" line per failure. */
  QStringList Errors;
};

/**
 * Loads scenes and data files off the GUI thread. Requests queue up and run one at a time on
 * a QtConcurrent worker, which fills the GeometryCache (thread-safe) and reports progress and
 * polls cancellation through the GuiReporter; finished() hands the outcome to the GUI thread,
 * which then builds the view from the cache. The GUI never waits on a file.
 */
class SceneLoader : public QObject
{
  Q_OBJECT

public:
  SceneLoader(GeometryCache& cache, GuiReporter& reporter, QObject* parent = nullptr);
  /** Cancels and waits for the running load. */
  ~SceneLoader() override;

  void enqueue(const LoadRequest& request);
  /** Cancel the running load and drop the queued ones. */
  void cancelAll();
  bool isBusy() const { return this->Running || !this->Pending.isEmpty(); }
  /** Run the event loop until nothing is queued or running; false on timeout. */
  bool waitForIdle(int timeoutMs);

  /** The work itself (any thread): read everything the request needs into cache. */
  static LoadOutcome run(const LoadRequest& request, GeometryCache& cache, GuiReporter& reporter);

signals:
  /** A load starts; description says what ("Opening demo.parallax.json"). */
  void started(const QString& description);
  /** A load ended (successfully, with errors, or cancelled). Direct connections only. */
  void finished(const parallax::gui::LoadOutcome& outcome);
  /** The queue ran empty. */
  void idle();

private:
  void startNext();
  void onWorkerFinished();

  GeometryCache& Cache;
  GuiReporter& Reporter;
  QQueue<LoadRequest> Pending;
  QFutureWatcher<std::shared_ptr<LoadOutcome>> Watcher;
  bool Running = false;
};
} // namespace gui
} // namespace parallax

#endif
