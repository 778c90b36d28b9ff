// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSceneDocument_h
#define pxSceneDocument_h

#include "ParallaxSceneModule.h"

#include "pxScene.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace parallax
{
/** What changed, for views that update incrementally. */
struct PARALLAXSCENE_EXPORT SceneChange
{
  enum class Kind
  {
    Reset,     // a whole new scene (load, new, or a structural undo): rebuild everything
    Structure, // nodes added, removed or moved: rebuild the tree, re-sync the actors
    Node,      // one node's name, visibility, transform or material changed (and its subtree)
    Settings   // camera, background, scene name or units
  };
  Kind What = Kind::Reset;
  NodeId Id = NoNode;
};

/** One undoable edit. Commands are given the scene to act on; they own no scene state. */
class PARALLAXSCENE_EXPORT SceneCommand
{
public:
  virtual ~SceneCommand();
  virtual std::string text() const = 0;
  virtual SceneChange redo(Scene& scene) = 0;
  virtual SceneChange undo(Scene& scene) = 0;
  /** Merge a following command into this one (e.g. consecutive drags of one slider). */
  virtual bool mergeWith(const SceneCommand& next);
};

/**
 * A scene plus the one undo stack every edit goes through (the GUI's Edit menu, scripts and
 * tests use the same calls). Listeners hear about each change; isModified() compares with
 * the state last marked clean (saved or loaded).
 */
class PARALLAXSCENE_EXPORT SceneDocument
{
public:
  using Listener = std::function<void(const SceneChange&)>;

  SceneDocument();
  ~SceneDocument();

  const Scene& scene() const { return this->Current; }
  /** Replace the scene (load/new): clears the undo stack, marks clean, notifies Reset. */
  void reset(Scene scene, std::string path = {});
  /** The file the document was loaded from or saved to ("" if none). */
  const std::string& path() const { return this->Path; }
  void setPath(std::string path) { this->Path = std::move(path); }

  // Edits, each one undoable.
  NodeId addNode(Node node, NodeId parent = NoNode, int index = -1);
  void removeNode(NodeId id);
  void reparent(NodeId id, NodeId newParent, int index = -1);
  void rename(NodeId id, const std::string& name);
  void setVisible(NodeId id, bool visible);
  void setTransform(NodeId id, const TransformSpec& xform);
  void setMaterial(NodeId id, const Material& look);
  /**
   * Replace what a node draws (a filter's parameters, its input, the file); listeners hear a
   * Structure change so views rebuild the node's geometry. Consecutive edits merge.
   */
  void setObject(NodeId id, const ObjectSpec& object);
  void setCamera(const CameraSpec& camera);
  void setBackground(const Background& background);

  /**
   * End the current gesture: the next edit starts a new undo step even if it changes the same
   * field of the same node (call it when a slider is released or another control is used).
   */
  void breakMerge();

  /** Run a command, push it (merging where the command allows), notify listeners. */
  void execute(std::unique_ptr<SceneCommand> command);

  bool canUndo() const;
  bool canRedo() const;
  std::string undoText() const;
  std::string redoText() const;
  void undo();
  void redo();
  std::size_t undoCount() const { return this->Index; }

  bool isModified() const { return this->Index != this->CleanIndex || this->CleanLost; }
  void markClean();

  int addListener(Listener listener);
  void removeListener(int handle);

private:
  void notify(const SceneChange& change);

  Scene Current;
  std::string Path;
  std::vector<std::unique_ptr<SceneCommand>> Stack;
  std::size_t Index = 0;      // commands [0, Index) are applied
  std::size_t CleanIndex = 0; // Index when last marked clean
  bool CleanLost = false;     // the clean state was dropped from the redo branch
  bool MergeAllowed = true;
  std::vector<std::pair<int, Listener>> Listeners;
  int NextHandle = 1;
};
} // namespace parallax

#endif
