// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxExtensionEditCommand.h"

namespace parallax
{
namespace gui
{
ExtensionEditCommand::ExtensionEditCommand(Sections after, std::string text, int gesture)
  : After(std::move(after))
  , Text(std::move(text))
  , Gesture(gesture)
{
}

void ExtensionEditCommand::apply(Scene& scene, const Sections& sections)
{
  for (const auto& [key, value] : sections)
  {
    if (value)
    {
      scene.Extensions[key] = *value;
    }
    else
    {
      scene.Extensions.erase(key);
    }
  }
}

SceneChange ExtensionEditCommand::redo(Scene& scene)
{
  if (!this->HaveBefore)
  {
    for (const auto& entry : this->After)
    {
      const auto it = scene.Extensions.find(entry.first);
      this->Before[entry.first] =
        it == scene.Extensions.end() ? std::nullopt : std::optional<std::string>(it->second);
    }
    this->HaveBefore = true;
  }
  apply(scene, this->After);
  return { SceneChange::Kind::Settings, NoNode };
}

SceneChange ExtensionEditCommand::undo(Scene& scene)
{
  apply(scene, this->Before);
  return { SceneChange::Kind::Settings, NoNode };
}

bool ExtensionEditCommand::mergeWith(const SceneCommand& next)
{
  const auto* other = dynamic_cast<const ExtensionEditCommand*>(&next);
  if (!other || other->Gesture != this->Gesture || other->Text != this->Text)
  {
    return false;
  }
  for (const auto& entry : other->After)
  {
    if (!this->After.count(entry.first))
    {
      return false;
    }
  }
  for (const auto& entry : other->After)
  {
    this->After[entry.first] = entry.second;
  }
  return true;
}
} // namespace gui
} // namespace parallax
