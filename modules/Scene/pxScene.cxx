// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxScene.h"

#include "pxError.h"

#include <algorithm>
#include <filesystem>

namespace parallax
{
const char* representationName(Representation r)
{
  switch (r)
  {
    case Representation::Points:
      return "points";
    case Representation::Wireframe:
      return "wireframe";
    case Representation::Surface:
      return "surface";
    case Representation::SurfaceWithEdges:
      return "surface_with_edges";
  }
  return "surface";
}

bool parseRepresentation(const std::string& text, Representation& out)
{
  for (auto r : { Representation::Points,
         Representation::Wireframe,
         Representation::Surface,
         Representation::SurfaceWithEdges })
  {
    if (text == representationName(r))
    {
      out = r;
      return true;
    }
  }
  return false;
}

Transform TransformSpec::local() const
{
  if (this->Matrix)
  {
    return *this->Matrix;
  }
  return Transform::fromTRS(this->Translate, this->Rotate, this->Scale);
}

NodeId Scene::add(Node node, NodeId parent, int index)
{
  node.Id = this->NextId;
  node.Children.clear();
  this->insertWithId(std::move(node), parent, index);
  return this->NextId - 1;
}

void Scene::insertWithId(Node node, NodeId parent, int index)
{
  if (node.Id <= NoNode)
  {
    throw Error("scene", "invalid node id " + std::to_string(node.Id));
  }
  if (this->Nodes.count(node.Id))
  {
    throw Error("scene", "node id " + std::to_string(node.Id) + " is already used");
  }
  if (parent != NoNode && !this->find(parent))
  {
    throw Error("scene", "no parent node with id " + std::to_string(parent));
  }
  std::vector<NodeId>& siblings = parent == NoNode ? this->Roots : this->Nodes[parent].Children;
  const int count = static_cast<int>(siblings.size());
  const int at = (index < 0 || index > count) ? count : index;
  siblings.insert(siblings.begin() + at, node.Id);
  node.Parent = parent;
  const NodeId id = node.Id;
  // Children listed in the node (undo of a subtree removal) must already be or become
  // present; they are re-inserted by the caller in order, so the list starts empty.
  node.Children.clear();
  this->Nodes.emplace(id, std::move(node));
  this->NextId = std::max(this->NextId, id + 1);
}

std::vector<Node> Scene::remove(NodeId id)
{
  Node& node = this->at(id);
  std::vector<Node> removed;
  // Depth first, parent before children, so re-inserting in order rebuilds the subtree.
  std::vector<NodeId> order;
  std::vector<NodeId> stack{ id };
  while (!stack.empty())
  {
    const NodeId n = stack.back();
    stack.pop_back();
    order.push_back(n);
    const auto& ch = this->Nodes[n].Children;
    for (auto it = ch.rbegin(); it != ch.rend(); ++it)
    {
      stack.push_back(*it);
    }
  }
  std::vector<NodeId>& siblings =
    node.Parent == NoNode ? this->Roots : this->Nodes[node.Parent].Children;
  siblings.erase(std::remove(siblings.begin(), siblings.end(), id), siblings.end());
  for (NodeId n : order)
  {
    removed.push_back(this->Nodes[n]);
  }
  for (NodeId n : order)
  {
    this->Nodes.erase(n);
  }
  return removed;
}

void Scene::reparent(NodeId id, NodeId newParent, int index)
{
  Node& node = this->at(id);
  if (newParent != NoNode)
  {
    this->at(newParent);
    if (this->isAncestorOrSelf(id, newParent))
    {
      throw Error("scene", "cannot move '" + node.Name + "' under itself or its own child");
    }
  }
  std::vector<NodeId>& oldSiblings =
    node.Parent == NoNode ? this->Roots : this->Nodes[node.Parent].Children;
  oldSiblings.erase(std::remove(oldSiblings.begin(), oldSiblings.end(), id), oldSiblings.end());
  std::vector<NodeId>& siblings =
    newParent == NoNode ? this->Roots : this->Nodes[newParent].Children;
  const int count = static_cast<int>(siblings.size());
  const int at = (index < 0 || index > count) ? count : index;
  siblings.insert(siblings.begin() + at, id);
  node.Parent = newParent;
}

const Node* Scene::find(NodeId id) const
{
  auto it = this->Nodes.find(id);
  return it == this->Nodes.end() ? nullptr : &it->second;
}

Node* Scene::find(NodeId id)
{
  auto it = this->Nodes.find(id);
  return it == this->Nodes.end() ? nullptr : &it->second;
}

const Node& Scene::at(NodeId id) const
{
  const Node* n = this->find(id);
  if (!n)
  {
    throw Error("scene", "no node with id " + std::to_string(id));
  }
  return *n;
}

Node& Scene::at(NodeId id)
{
  Node* n = this->find(id);
  if (!n)
  {
    throw Error("scene", "no node with id " + std::to_string(id));
  }
  return *n;
}

const std::vector<NodeId>& Scene::children(NodeId id) const
{
  return id == NoNode ? this->Roots : this->at(id).Children;
}

int Scene::indexOf(NodeId id) const
{
  const auto& siblings = this->children(this->at(id).Parent);
  return static_cast<int>(std::find(siblings.begin(), siblings.end(), id) - siblings.begin());
}

std::vector<NodeId> Scene::depthFirst() const
{
  std::vector<NodeId> order;
  std::vector<NodeId> stack(this->Roots.rbegin(), this->Roots.rend());
  while (!stack.empty())
  {
    const NodeId n = stack.back();
    stack.pop_back();
    order.push_back(n);
    const auto& ch = this->at(n).Children;
    stack.insert(stack.end(), ch.rbegin(), ch.rend());
  }
  return order;
}

bool Scene::isAncestorOrSelf(NodeId ancestor, NodeId id) const
{
  for (NodeId n = id; n != NoNode; n = this->at(n).Parent)
  {
    if (n == ancestor)
    {
      return true;
    }
  }
  return false;
}

Transform Scene::worldTransform(NodeId id) const
{
  const Node& node = this->at(id);
  const Transform local = node.Xform.local();
  return node.Parent == NoNode ? local : this->worldTransform(node.Parent) * local;
}

bool Scene::visibleInWorld(NodeId id) const
{
  for (NodeId n = id; n != NoNode; n = this->at(n).Parent)
  {
    if (!this->at(n).Visible)
    {
      return false;
    }
  }
  return true;
}

std::string ObjectSpec::describe() const
{
  switch (this->Type)
  {
    case Kind::None:
      return "";
    case Kind::File:
      return this->File;
    case Kind::Source:
      return this->Source;
    case Kind::Filter:
      return this->Filter + "(" + (this->Inputs.empty() ? "" : this->Inputs.front().describe()) +
             ")";
  }
  return "";
}

std::string Scene::resolvePath(const std::string& file) const
{
  namespace fs = std::filesystem;
  fs::path p(file);
  if (p.is_relative() && !this->BaseDir.empty())
  {
    p = fs::path(this->BaseDir) / p;
  }
  std::error_code ec;
  const fs::path abs = fs::absolute(p, ec);
  return (ec ? p : abs).lexically_normal().string();
}

Scene Scene::fromDataFile(const std::string& path)
{
  namespace fs = std::filesystem;
  Scene scene;
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  scene.Name = fs::path(path).filename().string();
  scene.BaseDir = abs.parent_path().string();
  Node node;
  node.Name = fs::path(path).filename().string();
  node.Object.Type = ObjectSpec::Kind::File;
  node.Object.File = abs.filename().string();
  scene.add(std::move(node));
  return scene;
}
} // namespace parallax
