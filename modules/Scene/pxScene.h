// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxScene_h
#define pxScene_h

#include "ParallaxSceneModule.h"

#include "pxFilterRegistry.h"
#include "pxTransform.h"
#include "pxUnits.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace parallax
{
/** Node ids are unique within a scene, never reused, and 0 means "none" (the top level). */
using NodeId = int;
constexpr NodeId NoNode = 0;

/**
 * What a node draws: nothing (a pure transform/group node), a data file, a VTK source, or a
 * filter (FilterRegistry) applied to another object.
 */
struct PARALLAXSCENE_EXPORT ObjectSpec
{
  enum class Kind
  {
    None,
    File,
    Source,
    Filter
  };
  Kind Type = Kind::None;
  /** Kind::File: the path as written in the scene file (relative to the scene's folder). */
  std::string File;
  /** Kind::Source: a procedural source name ("sphere", "cube", ...; see ProceduralSources). */
  std::string Source;
  /** Source parameters: a number is a vector of one value. */
  std::map<std::string, std::vector<double>> Params;
  /**
   * Kind::Source of a described source (ProceduralSources::addDescribed, e.g. "csg"): the
   * JSON text of its description (the scene file's {"csg": ...}); empty for other sources.
   */
  std::string Description;

  /** Kind::Filter: the filter's name, its parameters and its input (one object). */
  std::string Filter;
  FilterParameters FilterParams;
  std::vector<ObjectSpec> Inputs;

  bool operator==(const ObjectSpec& o) const
  {
    return Type == o.Type && File == o.File && Source == o.Source && Params == o.Params &&
           Description == o.Description && Filter == o.Filter && FilterParams == o.FilterParams &&
           Inputs == o.Inputs;
  }
  /** A one-line description: the file, "sphere", "clip(sphere)". */
  std::string describe() const;
};

enum class Representation
{
  Points,
  Wireframe,
  Surface,
  SurfaceWithEdges
};
PARALLAXSCENE_EXPORT const char* representationName(Representation r);
/** "points", "wireframe", "surface", "surface_with_edges"; false if unknown. */
PARALLAXSCENE_EXPORT bool parseRepresentation(const std::string& text, Representation& out);

struct PARALLAXSCENE_EXPORT Material
{
  std::array<double, 3> Color{ 0.85, 0.85, 0.85 }; // linear RGB in [0, 1]
  double Opacity = 1.0;
  Representation Style = Representation::Surface;
  double Specular = 0.3;
  double SpecularPower = 30.0;
  double PointSize = 3.0;
  double LineWidth = 1.0;
  /** Colour by the data's active point scalars (e.g. RGB of a scan) when it has them. */
  bool ScalarColoring = true;

  bool operator==(const Material& o) const
  {
    return Color == o.Color && Opacity == o.Opacity && Style == o.Style && Specular == o.Specular &&
           SpecularPower == o.SpecularPower && PointSize == o.PointSize &&
           LineWidth == o.LineWidth && ScalarColoring == o.ScalarColoring;
  }
};

/**
 * A node's transform relative to its parent: either translate/rotate/scale (rotation in
 * degrees about the fixed X, then Y, then Z axes; see Transform::fromTRS) or an explicit
 * matrix. The scene graph composes them top-down as in the seed's I.4.1:
 * world(node) = world(parent) * local(node).
 */
struct PARALLAXSCENE_EXPORT TransformSpec
{
  Vec3 Translate{ 0, 0, 0 };
  Vec3 Rotate{ 0, 0, 0 };
  Vec3 Scale{ 1, 1, 1 };
  std::optional<Transform> Matrix;

  Transform local() const;
  bool operator==(const TransformSpec& o) const
  {
    return Translate == o.Translate && Rotate == o.Rotate && Scale == o.Scale &&
           Matrix.has_value() == o.Matrix.has_value() && (!Matrix || *Matrix == *o.Matrix);
  }
};

struct PARALLAXSCENE_EXPORT Node
{
  NodeId Id = NoNode;
  NodeId Parent = NoNode;
  std::vector<NodeId> Children;
  std::string Name;
  bool Visible = true;
  TransformSpec Xform;
  ObjectSpec Object;
  Material Look;
  /**
   * Per-node sections other modules own ("exploration": colouring, volume, slices), as JSON
   * text kept verbatim on load and save (the scene file's node keys "exploration").
   */
  std::map<std::string, std::string> Sections;
};

struct PARALLAXSCENE_EXPORT CameraSpec
{
  Vec3 Position{ 0, 0, 1 };
  Vec3 FocalPoint{ 0, 0, 0 };
  Vec3 ViewUp{ 0, 1, 0 };
  double ViewAngle = 30.0; // vertical, degrees
};

struct PARALLAXSCENE_EXPORT Background
{
  std::array<double, 3> Bottom{ 0.10, 0.11, 0.13 };
  std::array<double, 3> Top{ 0.32, 0.36, 0.42 };
  bool Gradient = true;
};

/**
 * The scene graph: a forest of nodes with local transforms, plus camera, background and the
 * sections later parts own (display configuration, head pose, motion capture, sounds), which
 * are kept verbatim as JSON text so that saving never drops them.
 */
class PARALLAXSCENE_EXPORT Scene
{
public:
  Scene() = default;

  std::string Name = "Untitled";
  LengthUnit Units = LengthUnit::Metre;
  std::optional<CameraSpec> Camera;
  Background Back;
  /** Folder that relative object files resolve against ("" = current directory). */
  std::string BaseDir;
  /** Reserved top-level sections ("display", "head_pose", ...) as JSON text, kept as read. */
  std::map<std::string, std::string> Extensions;

  /** Insert a node under parent (NoNode = top level) at index (-1 = last); returns its id. */
  NodeId add(Node node, NodeId parent = NoNode, int index = -1);
  /** Insert keeping node.Id (undo); throws if the id is taken. */
  void insertWithId(Node node, NodeId parent, int index);
  /** Remove a node and its subtree; returns the removed nodes, the node itself first. */
  std::vector<Node> remove(NodeId id);
  /** Move id under newParent at index; throws parallax::Error on a cycle. */
  void reparent(NodeId id, NodeId newParent, int index = -1);

  const Node* find(NodeId id) const;
  Node* find(NodeId id);
  /** Like find() but throws parallax::Error for an unknown id. */
  const Node& at(NodeId id) const;
  Node& at(NodeId id);
  const std::vector<NodeId>& roots() const { return this->Roots; }
  const std::vector<NodeId>& children(NodeId id) const;
  /** Index of id among its parent's children. */
  int indexOf(NodeId id) const;
  /** All node ids, depth first, in child order. */
  std::vector<NodeId> depthFirst() const;
  std::size_t size() const { return this->Nodes.size(); }
  bool empty() const { return this->Nodes.empty(); }
  /** True if ancestor is id or one of id's ancestors. */
  bool isAncestorOrSelf(NodeId ancestor, NodeId id) const;

  Transform worldTransform(NodeId id) const;
  /** The node and all its ancestors are visible. */
  bool visibleInWorld(NodeId id) const;
  /** The absolute path of a node's file object (resolved against BaseDir). */
  std::string resolvePath(const std::string& file) const;

  /** A scene with one top-level node that shows the data file at path. */
  static Scene fromDataFile(const std::string& path);

private:
  std::map<NodeId, Node> Nodes;
  std::vector<NodeId> Roots;
  NodeId NextId = 1;
};
} // namespace parallax

#endif
