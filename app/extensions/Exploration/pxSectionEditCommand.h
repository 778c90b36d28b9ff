// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSectionEditCommand_h
#define pxSectionEditCommand_h

#include "pxSceneDocument.h"

#include <optional>
#include <string>

namespace parallax
{
namespace gui
{
/**
 * An undoable change of one node's section (Node::Sections, e.g. "exploration"), run through
 * SceneDocument::execute like every other edit; std::nullopt removes the section. Listeners
 * hear a Node change, so the scene renderer redraws the node with its decorator. Consecutive
 * commands on the same node and section with the same gesture number merge (one slider or
 * slice drag is one undo step).
 */
class SectionEditCommand : public SceneCommand
{
public:
  SectionEditCommand(NodeId id,
    std::string key,
    std::optional<std::string> after,
    std::string text,
    int gesture);

  std::string text() const override { return this->Text; }
  SceneChange redo(Scene& scene) override;
  SceneChange undo(Scene& scene) override;
  bool mergeWith(const SceneCommand& next) override;

  /** A fresh gesture number (one per drag or per button press). */
  static int nextGesture();

private:
  void apply(Scene& scene, const std::optional<std::string>& value) const;

  NodeId Id;
  std::string Key;
  std::optional<std::string> After;
  std::optional<std::string> Before;
  bool HaveBefore = false;
  std::string Text;
  int Gesture;
};
} // namespace gui
} // namespace parallax

#endif
