// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSceneLoader.h"

#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxGuiReporter.h"
#include "pxSceneFile.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>

#include <vtkPolyData.h>

namespace parallax
{
namespace gui
{
namespace
{
QString describe(const LoadRequest& request)
{
  const QString first =
    request.Paths.isEmpty() ? QString() : QFileInfo(request.Paths.first()).fileName();
  switch (request.What)
  {
    case LoadRequest::Kind::OpenScene:
      return QObject::tr("Opening %1").arg(first);
    case LoadRequest::Kind::AddData:
    case LoadRequest::Kind::NewFromData:
      return request.Paths.size() == 1 ? QObject::tr("Reading %1").arg(first)
                                       : QObject::tr("Reading %1 files").arg(request.Paths.size());
  }
  return {};
}
} // namespace

SceneLoader::SceneLoader(GeometryCache& cache, GuiReporter& reporter, QObject* parent)
  : QObject(parent)
  , Cache(cache)
  , Reporter(reporter)
{
  connect(&this->Watcher, &QFutureWatcherBase::finished, this, &SceneLoader::onWorkerFinished);
}

SceneLoader::~SceneLoader()
{
  this->Pending.clear();
  if (this->Running)
  {
    this->Reporter.cancel();
    this->Watcher.waitForFinished();
  }
}

void SceneLoader::enqueue(const LoadRequest& request)
{
  if (request.Paths.isEmpty())
  {
    return;
  }
  this->Pending.enqueue(request);
  if (!this->Running)
  {
    this->startNext();
  }
}

void SceneLoader::cancelAll()
{
  this->Pending.clear();
  if (this->Running)
  {
    this->Reporter.cancel();
  }
}

bool SceneLoader::waitForIdle(int timeoutMs)
{
  QDeadlineTimer deadline(timeoutMs);
  while (this->isBusy())
  {
    if (deadline.hasExpired())
    {
      return false;
    }
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    if (this->Running)
    {
      QThread::msleep(2);
    }
  }
  return true;
}

void SceneLoader::startNext()
{
  if (this->Pending.isEmpty())
  {
    emit this->idle();
    return;
  }
  const LoadRequest request = this->Pending.dequeue();
  this->Running = true;
  this->Reporter.resetCancel();
  emit this->started(describe(request));
  GeometryCache* cache = &this->Cache;
  GuiReporter* reporter = &this->Reporter;
  this->Watcher.setFuture(QtConcurrent::run([request, cache, reporter]()
    { return std::make_shared<LoadOutcome>(SceneLoader::run(request, *cache, *reporter)); }));
}

void SceneLoader::onWorkerFinished()
{
  std::shared_ptr<LoadOutcome> outcome = this->Watcher.result();
  this->Running = false;
  if (outcome)
  {
    emit this->finished(*outcome);
  }
  // A slot above may have queued more (or started a nested event loop that did).
  if (!this->Running)
  {
    this->startNext();
  }
}

LoadOutcome SceneLoader::run(const LoadRequest& request,
  GeometryCache& cache,
  GuiReporter& reporter)
{
  LoadOutcome outcome;
  outcome.Request = request;
  auto failed = [&](const QString& path, const QString& why)
  {
    if (reporter.cancelled())
    {
      outcome.Cancelled = true;
    }
    else
    {
      outcome.Errors << (path.isEmpty() ? why : path + ": " + why);
    }
  };
  try
  {
    if (request.What == LoadRequest::Kind::OpenScene)
    {
      const QString path = QFileInfo(request.Paths.first()).absoluteFilePath();
      reporter.progress(0.0, "Reading " + QFileInfo(path).fileName().toStdString());
      auto scene = std::make_shared<Scene>(SceneFile::load(path.toStdString()));
      const std::vector<NodeId> ids = scene->depthFirst();
      std::size_t done = 0;
      for (NodeId id : ids)
      {
        const Node& node = scene->at(id);
        ++done;
        if (node.Object.Type == ObjectSpec::Kind::None)
        {
          continue;
        }
        if (reporter.cancelled())
        {
          outcome.Cancelled = true;
          return outcome;
        }
        reporter.progress(
          static_cast<double>(done - 1) / static_cast<double>(ids.size()), "Loading " + node.Name);
        try
        {
          cache.object(node.Object, *scene, &reporter);
        }
        catch (const std::exception&)
        {
          // The scene still opens; the renderer reports the object that failed.
          if (reporter.cancelled())
          {
            outcome.Cancelled = true;
            return outcome;
          }
        }
      }
      reporter.progress(1.0, "Opened " + QFileInfo(path).fileName().toStdString());
      outcome.Loaded = std::move(scene);
      return outcome;
    }

    const int count = request.Paths.size();
    for (int i = 0; i < count; ++i)
    {
      if (reporter.cancelled())
      {
        outcome.Cancelled = true;
        return outcome;
      }
      const QString path = QFileInfo(request.Paths[i]).absoluteFilePath();
      const std::string name = QFileInfo(path).fileName().toStdString();
      reporter.progress(static_cast<double>(i) / count,
        "Reading " + name +
          (count > 1 ? " (" + std::to_string(i + 1) + "/" + std::to_string(count) + ")" : ""));
      try
      {
        cache.file(path.toStdString(), &reporter);
        outcome.Files << path;
      }
      catch (const parallax::Error& e)
      {
        failed(QString(), QString::fromStdString(e.what()));
      }
      catch (const std::exception& e)
      {
        failed(path, QString::fromStdString(e.what()));
      }
      if (outcome.Cancelled)
      {
        return outcome;
      }
    }
    reporter.progress(1.0, "Done");
  }
  catch (const parallax::Error& e)
  {
    failed(QString(), QString::fromStdString(e.what()));
  }
  catch (const std::exception& e)
  {
    failed(request.Paths.value(0), QString::fromStdString(e.what()));
  }
  catch (...)
  {
    failed(request.Paths.value(0), QObject::tr("unknown error"));
  }
  return outcome;
}
} // namespace gui
} // namespace parallax
