// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSceneChoices.h"

#include "pxError.h"
#include "pxScene.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace parallax
{
namespace
{
const char* const Section = "extensions";

QJsonObject section(const Scene& scene)
{
  const auto it = scene.Extensions.find(Section);
  if (it == scene.Extensions.end())
  {
    return {};
  }
  return QJsonDocument::fromJson(QByteArray::fromStdString(it->second)).object();
}

std::string entry(const Scene& scene, const char* key, const char* what)
{
  const QJsonValue v = section(scene).value(QLatin1String(key));
  if (v.isUndefined() || v.isNull())
  {
    return "";
  }
  if (!v.isString())
  {
    throw Error(std::string("/extensions/") + key, std::string("must be a string (") + what + ")");
  }
  return v.toString().toStdString();
}
} // namespace

std::string SceneChoices::renderPass(const Scene& scene)
{
  return entry(scene, RenderPassKey, "a render pass name, see 'parallax passes'");
}

std::string SceneChoices::tracker(const Scene& scene)
{
  return entry(scene, TrackerKey, "a tracker spec DRIVER:ARGUMENT, see 'parallax tracker list'");
}

std::optional<std::string> SceneChoices::withEntry(const Scene& scene,
  const std::string& key,
  const std::string& value)
{
  QJsonObject s = section(scene);
  if (value.empty())
  {
    s.remove(QString::fromStdString(key));
  }
  else
  {
    s.insert(QString::fromStdString(key), QString::fromStdString(value));
  }
  if (s.isEmpty())
  {
    return std::nullopt;
  }
  return QJsonDocument(s).toJson(QJsonDocument::Compact).toStdString();
}

void SceneChoices::set(Scene& scene, const std::string& key, const std::string& value)
{
  const std::optional<std::string> text = withEntry(scene, key, value);
  if (text)
  {
    scene.Extensions[Section] = *text;
  }
  else
  {
    scene.Extensions.erase(Section);
  }
}
} // namespace parallax
