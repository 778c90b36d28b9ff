// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSceneRenderer_h
#define pxSceneRenderer_h

#include "ParallaxSceneModule.h"

#include "pxScene.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

class vtkActor;
class vtkProp;
class vtkRenderer;

namespace parallax
{
class GeometryCache;
class Reporter;

/** Named camera views for the CLI (--camera) and the GUI's View menu. */
enum class CameraPreset
{
  Default, // front, turned 30 degrees about up and raised 20 degrees
  Front,   // looking down -Z
  Back,
  Left,
  Right,
  Top,
  Bottom,
  Isometric
};
PARALLAXSCENE_EXPORT bool parseCameraPreset(const std::string& text, CameraPreset& out);

/**
 * Puts a Scene into a vtkRenderer: one actor per node with an object, its UserMatrix the
 * node's world transform, its property the node's material. Used identically by the GUI's
 * render view and the headless CLI renderer. Objects that fail to load are reported and
 * listed in errors(); the rest of the scene still shows.
 */
class PARALLAXSCENE_EXPORT SceneRenderer
{
public:
  /**
   * Shows a node's Sections (installed by the module that owns them; Exploration colours,
   * volume-renders and slices). Called after the node's material is applied, for nodes with
   * sections; the props it returns (added to the renderer by it) are removed before the next
   * call. A node that had sections gets a fresh mapper on its surface first, so what the
   * decorator changed on the mapper does not outlive the section.
   */
  using NodeDecorator = std::function<std::vector<vtkSmartPointer<
    vtkProp>>(vtkRenderer* renderer, const Scene& scene, const Node& node, vtkActor* actor)>;
  /** Install (or, with an empty function, remove) the decorator of every SceneRenderer. */
  static void setNodeDecorator(NodeDecorator decorator);
  /** Props the decorator added for a node (volumes, slices, scalar bars). */
  std::vector<vtkProp*> decorations(NodeId id) const;

  SceneRenderer(vtkRenderer* renderer, GeometryCache& cache, Reporter* reporter = nullptr);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /** Remove all actors and rebuild from scene (objects come from the cache). */
  void build(const Scene& scene);
  /** Re-sync actors with the scene after structural edits (adds/removes actors as needed). */
  void sync(const Scene& scene);
  /** Update one node and its subtree (transform, visibility, material). */
  void updateNode(const Scene& scene, NodeId id);
  /** Background and, if the scene has one, its camera; otherwise resetCamera(Default). */
  void applySettings(const Scene& scene);

  void applyCamera(const CameraSpec& camera);
  void resetCamera(CameraPreset preset = CameraPreset::Default);
  CameraSpec currentCamera() const;

  vtkActor* actor(NodeId id) const;
  /** The node a picked prop belongs to, or NoNode. */
  NodeId nodeOf(vtkProp* prop) const;
  const std::vector<std::string>& errors() const { return this->Errors; }
  /** Bounds of all visible actors (VTK order xmin xmax ymin ymax zmin zmax). */
  void visibleBounds(double bounds[6]) const;

private:
  vtkSmartPointer<vtkActor> makeActor(const Scene& scene, const Node& node);
  void applyNode(const Scene& scene, const Node& node, vtkActor* actor);
  void removeDecorations(NodeId id);

  vtkRenderer* Renderer;
  GeometryCache& Cache;
  Reporter* Target;
  std::map<NodeId, vtkSmartPointer<vtkActor>> Actors;
  std::map<NodeId, ObjectSpec> BuiltFrom;
  std::map<NodeId, std::vector<vtkSmartPointer<vtkProp>>> Decorations;
  std::set<NodeId> Decorated; // nodes whose actor the decorator has changed
  std::vector<std::string> Errors;
};
} // namespace parallax

#endif
