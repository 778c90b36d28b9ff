// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSectionEditCommand.h"

namespace parallax
{
namespace gui
{
SectionEditCommand::SectionEditCommand(NodeId id,
  std::string key,
  std::optional<std::string> after,
  std::string text,
  int gesture)
  : Id(id)
  , Key(std::move(key))
  , After(std::move(after))
  , Text(std::move(text))
  , Gesture(gesture)
{
}

int SectionEditCommand::nextGesture()
{
  static int gesture = 0;
  return ++gesture;
}

void SectionEditCommand::apply(Scene& scene, const std::optional<std::string>& value) const
{
  Node& node = scene.at(this->Id);
  if (value)
  {
    node.Sections[this->Key] = *value;
  }
  else
  {
    node.Sections.erase(this->Key);
  }
}

SceneChange SectionEditCommand::redo(Scene& scene)
{
  if (!this->HaveBefore)
  {
    const Node& node = scene.at(this->Id);
    const auto it = node.Sections.find(this->Key);
    this->Before =
      it == node.Sections.end() ? std::nullopt : std::optional<std::string>(it->second);
    this->HaveBefore = true;
  }
  this->apply(scene, this->After);
  return { SceneChange::Kind::Node, this->Id };
}

SceneChange SectionEditCommand::undo(Scene& scene)
{
  this->apply(scene, this->Before);
  return { SceneChange::Kind::Node, this->Id };
}

bool SectionEditCommand::mergeWith(const SceneCommand& next)
{
  const auto* other = dynamic_cast<const SectionEditCommand*>(&next);
  if (!other || other->Gesture != this->Gesture || other->Id != this->Id || other->Key != this->Key)
  {
    return false;
  }
  this->After = other->After;
  return true;
}
} // namespace gui
} // namespace parallax
