// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSceneDocument.h"

#include "pxError.h"

#include <algorithm>

namespace parallax
{
namespace
{
/** Re-insert removed nodes (parent first, as Scene::remove returns them). */
void reinsert(Scene& scene, const std::vector<Node>& nodes, NodeId parent, int index)
{
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    const Node& n = nodes[i];
    scene.insertWithId(n, i == 0 ? parent : n.Parent, i == 0 ? index : -1);
  }
}

class AddCommand : public SceneCommand
{
public:
  AddCommand(Node node, NodeId parent, int index)
    : Added(std::move(node))
    , Parent(parent)
    , Index(index)
  {
  }
  std::string text() const override { return "Add " + this->Added.Name; }
  SceneChange redo(Scene& scene) override
  {
    if (this->Added.Id == NoNode)
    {
      this->Added.Id = scene.add(this->Added, this->Parent, this->Index);
    }
    else
    {
      scene.insertWithId(this->Added, this->Parent, this->Index);
    }
    return { SceneChange::Kind::Structure, this->Added.Id };
  }
  SceneChange undo(Scene& scene) override
  {
    scene.remove(this->Added.Id);
    return { SceneChange::Kind::Structure, this->Parent };
  }
  NodeId id() const { return this->Added.Id; }

private:
  Node Added;
  NodeId Parent;
  int Index;
};

class RemoveCommand : public SceneCommand
{
public:
  explicit RemoveCommand(NodeId id)
    : Id(id)
  {
  }
  std::string text() const override { return "Delete " + this->Name; }
  SceneChange redo(Scene& scene) override
  {
    const Node& n = scene.at(this->Id);
    this->Name = n.Name;
    this->Parent = n.Parent;
    this->Index = scene.indexOf(this->Id);
    this->Removed = scene.remove(this->Id);
    return { SceneChange::Kind::Structure, this->Parent };
  }
  SceneChange undo(Scene& scene) override
  {
    reinsert(scene, this->Removed, this->Parent, this->Index);
    return { SceneChange::Kind::Structure, this->Id };
  }

private:
  NodeId Id;
  std::string Name;
  NodeId Parent = NoNode;
  int Index = -1;
  std::vector<Node> Removed;
};

class ReparentCommand : public SceneCommand
{
public:
  ReparentCommand(NodeId id, NodeId parent, int index)
    : Id(id)
    , NewParent(parent)
    , NewIndex(index)
  {
  }
  std::string text() const override { return "Move " + this->Name; }
  SceneChange redo(Scene& scene) override
  {
    const Node& n = scene.at(this->Id);
    this->Name = n.Name;
    this->OldParent = n.Parent;
    this->OldIndex = scene.indexOf(this->Id);
    scene.reparent(this->Id, this->NewParent, this->NewIndex);
    return { SceneChange::Kind::Structure, this->Id };
  }
  SceneChange undo(Scene& scene) override
  {
    scene.reparent(this->Id, this->OldParent, this->OldIndex);
    return { SceneChange::Kind::Structure, this->Id };
  }

private:
  NodeId Id;
  NodeId NewParent;
  int NewIndex;
  std::string Name;
  NodeId OldParent = NoNode;
  int OldIndex = -1;
};

/** Changes one field of one node; consecutive changes of the same field merge. */
template<typename T>
class NodeFieldCommand : public SceneCommand
{
public:
  using Field = T Node::*;
  NodeFieldCommand(NodeId id, Field field, T value, std::string what)
    : Id(id)
    , Member(field)
    , After(std::move(value))
    , What(std::move(what))
  {
  }
  std::string text() const override { return this->What; }
  SceneChange redo(Scene& scene) override
  {
    Node& n = scene.at(this->Id);
    if (!this->HaveBefore)
    {
      this->Before = n.*(this->Member);
      this->HaveBefore = true;
    }
    n.*(this->Member) = this->After;
    return { this->Change, this->Id };
  }
  SceneChange undo(Scene& scene) override
  {
    scene.at(this->Id).*(this->Member) = this->Before;
    return { this->Change, this->Id };
  }
  /** What listeners hear (an object edit rebuilds the node's geometry: Structure). */
  SceneChange::Kind Change = SceneChange::Kind::Node;
  bool mergeWith(const SceneCommand& next) override
  {
    auto* other = dynamic_cast<const NodeFieldCommand<T>*>(&next);
    if (!other || other->Id != this->Id || other->Member != this->Member)
    {
      return false;
    }
    this->After = other->After;
    return true;
  }

private:
  NodeId Id;
  Field Member;
  T Before{};
  T After;
  bool HaveBefore = false;
  std::string What;
};

/** Changes a scene-level setting (camera, background). */
template<typename T>
class SettingCommand : public SceneCommand
{
public:
  using Field = T Scene::*;
  SettingCommand(Field field, T value, std::string what)
    : Member(field)
    , After(std::move(value))
    , What(std::move(what))
  {
  }
  std::string text() const override { return this->What; }
  SceneChange redo(Scene& scene) override
  {
    if (!this->HaveBefore)
    {
      this->Before = scene.*(this->Member);
      this->HaveBefore = true;
    }
    scene.*(this->Member) = this->After;
    return { SceneChange::Kind::Settings, NoNode };
  }
  SceneChange undo(Scene& scene) override
  {
    scene.*(this->Member) = this->Before;
    return { SceneChange::Kind::Settings, NoNode };
  }
  bool mergeWith(const SceneCommand& next) override
  {
    auto* other = dynamic_cast<const SettingCommand<T>*>(&next);
    if (!other || other->Member != this->Member)
    {
      return false;
    }
    this->After = other->After;
    return true;
  }

private:
  Field Member;
  T Before{};
  T After;
  bool HaveBefore = false;
  std::string What;
};
} // namespace

SceneCommand::~SceneCommand() = default;

bool SceneCommand::mergeWith(const SceneCommand&)
{
  return false;
}

SceneDocument::SceneDocument() = default;
SceneDocument::~SceneDocument() = default;

void SceneDocument::reset(Scene scene, std::string path)
{
  this->Current = std::move(scene);
  this->Path = std::move(path);
  this->Stack.clear();
  this->Index = 0;
  this->CleanIndex = 0;
  this->CleanLost = false;
  this->MergeAllowed = false;
  this->notify({ SceneChange::Kind::Reset, NoNode });
}

void SceneDocument::execute(std::unique_ptr<SceneCommand> command)
{
  const SceneChange change = command->redo(this->Current);
  if (this->Index < this->Stack.size())
  {
    if (this->CleanIndex > this->Index)
    {
      this->CleanLost = true;
    }
    this->Stack.erase(
      this->Stack.begin() + static_cast<std::ptrdiff_t>(this->Index), this->Stack.end());
  }
  // Merge only into the newest command, and never across the saved state.
  const bool canMerge = this->MergeAllowed && this->Index > 0 && this->Index != this->CleanIndex;
  if (!(canMerge && this->Stack.back()->mergeWith(*command)))
  {
    this->Stack.push_back(std::move(command));
    ++this->Index;
  }
  this->MergeAllowed = true;
  this->notify(change);
}

NodeId SceneDocument::addNode(Node node, NodeId parent, int index)
{
  node.Id = NoNode;
  auto command = std::make_unique<AddCommand>(std::move(node), parent, index);
  AddCommand* raw = command.get();
  this->MergeAllowed = false;
  this->execute(std::move(command));
  return raw->id();
}

void SceneDocument::removeNode(NodeId id)
{
  this->Current.at(id);
  this->MergeAllowed = false;
  this->execute(std::make_unique<RemoveCommand>(id));
}

void SceneDocument::reparent(NodeId id, NodeId newParent, int index)
{
  this->Current.at(id);
  if (newParent != NoNode && this->Current.isAncestorOrSelf(id, newParent))
  {
    throw Error(
      "scene", "cannot move '" + this->Current.at(id).Name + "' under itself or its own child");
  }
  this->MergeAllowed = false;
  this->execute(std::make_unique<ReparentCommand>(id, newParent, index));
}

void SceneDocument::rename(NodeId id, const std::string& name)
{
  this->Current.at(id);
  this->execute(std::make_unique<NodeFieldCommand<std::string>>(id, &Node::Name, name, "Rename"));
}

void SceneDocument::setVisible(NodeId id, bool visible)
{
  const std::string what = (visible ? "Show " : "Hide ") + this->Current.at(id).Name;
  this->MergeAllowed = false;
  this->execute(std::make_unique<NodeFieldCommand<bool>>(id, &Node::Visible, visible, what));
}

void SceneDocument::setTransform(NodeId id, const TransformSpec& xform)
{
  const std::string what = "Transform " + this->Current.at(id).Name;
  this->execute(std::make_unique<NodeFieldCommand<TransformSpec>>(id, &Node::Xform, xform, what));
}

void SceneDocument::setMaterial(NodeId id, const Material& look)
{
  const std::string what = "Change material of " + this->Current.at(id).Name;
  this->execute(std::make_unique<NodeFieldCommand<Material>>(id, &Node::Look, look, what));
}

void SceneDocument::setObject(NodeId id, const ObjectSpec& object)
{
  const Node& n = this->Current.at(id);
  const std::string what =
    "Edit " + (object.Type == ObjectSpec::Kind::Filter ? object.Filter + " of " : std::string()) +
    n.Name;
  auto command = std::make_unique<NodeFieldCommand<ObjectSpec>>(id, &Node::Object, object, what);
  command->Change = SceneChange::Kind::Structure;
  this->execute(std::move(command));
}

void SceneDocument::setCamera(const CameraSpec& camera)
{
  this->execute(std::make_unique<SettingCommand<std::optional<CameraSpec>>>(
    &Scene::Camera, camera, "Change camera"));
}

void SceneDocument::setBackground(const Background& background)
{
  this->execute(
    std::make_unique<SettingCommand<Background>>(&Scene::Back, background, "Change background"));
}

bool SceneDocument::canUndo() const
{
  return this->Index > 0;
}

bool SceneDocument::canRedo() const
{
  return this->Index < this->Stack.size();
}

std::string SceneDocument::undoText() const
{
  return this->canUndo() ? this->Stack[this->Index - 1]->text() : std::string();
}

std::string SceneDocument::redoText() const
{
  return this->canRedo() ? this->Stack[this->Index]->text() : std::string();
}

void SceneDocument::undo()
{
  if (!this->canUndo())
  {
    return;
  }
  --this->Index;
  this->MergeAllowed = false;
  this->notify(this->Stack[this->Index]->undo(this->Current));
}

void SceneDocument::redo()
{
  if (!this->canRedo())
  {
    return;
  }
  this->MergeAllowed = false;
  const SceneChange change = this->Stack[this->Index]->redo(this->Current);
  ++this->Index; // before notifying, so listeners see the new canRedo/undoText/isModified
  this->notify(change);
}

void SceneDocument::breakMerge()
{
  this->MergeAllowed = false;
}

void SceneDocument::markClean()
{
  this->CleanIndex = this->Index;
  this->CleanLost = false;
  this->MergeAllowed = false;
}

int SceneDocument::addListener(Listener listener)
{
  const int handle = this->NextHandle++;
  this->Listeners.emplace_back(handle, std::move(listener));
  return handle;
}

void SceneDocument::removeListener(int handle)
{
  this->Listeners.erase(std::remove_if(this->Listeners.begin(),
                          this->Listeners.end(),
                          [handle](const auto& l) { return l.first == handle; }),
    this->Listeners.end());
}

void SceneDocument::notify(const SceneChange& change)
{
  const auto listeners = this->Listeners; // a listener may add or remove listeners
  for (const auto& [handle, listener] : listeners)
  {
    listener(change);
  }
}
} // namespace parallax
