// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPropertyEditCommand.h"

namespace parallax
{
namespace gui
{
PropertyEditCommand::PropertyEditCommand(NodeId id, Field field, std::string text, int gesture)
  : Id(id)
  , What(field)
  , Text(std::move(text))
  , Gesture(gesture)
{
}

std::unique_ptr<PropertyEditCommand> PropertyEditCommand::transform(NodeId id,
  const TransformSpec& xform,
  std::string text,
  int gesture)
{
  std::unique_ptr<PropertyEditCommand> c(
    new PropertyEditCommand(id, Field::Transform, std::move(text), gesture));
  c->XformAfter = xform;
  return c;
}

std::unique_ptr<PropertyEditCommand> PropertyEditCommand::material(NodeId id,
  const Material& look,
  std::string text,
  int gesture)
{
  std::unique_ptr<PropertyEditCommand> c(
    new PropertyEditCommand(id, Field::Material, std::move(text), gesture));
  c->LookAfter = look;
  return c;
}

SceneChange PropertyEditCommand::redo(Scene& scene)
{
  Node& node = scene.at(this->Id); // throws parallax::Error for an unknown node
  if (!this->HaveBefore)
  {
    this->XformBefore = node.Xform;
    this->LookBefore = node.Look;
    this->HaveBefore = true;
  }
  if (this->What == Field::Transform)
  {
    node.Xform = this->XformAfter;
  }
  else
  {
    node.Look = this->LookAfter;
  }
  return { SceneChange::Kind::Node, this->Id };
}

SceneChange PropertyEditCommand::undo(Scene& scene)
{
  Node& node = scene.at(this->Id);
  if (this->What == Field::Transform)
  {
    node.Xform = this->XformBefore;
  }
  else
  {
    node.Look = this->LookBefore;
  }
  return { SceneChange::Kind::Node, this->Id };
}

bool PropertyEditCommand::mergeWith(const SceneCommand& next)
{
  const auto* other = dynamic_cast<const PropertyEditCommand*>(&next);
  if (!other || other->Id != this->Id || other->What != this->What ||
      other->Gesture != this->Gesture)
  {
    return false;
  }
  this->XformAfter = other->XformAfter;
  this->LookAfter = other->LookAfter;
  return true;
}
} // namespace gui
} // namespace parallax
