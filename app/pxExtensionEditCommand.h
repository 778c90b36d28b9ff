// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxExtensionEditCommand_h
#define pxExtensionEditCommand_h

#include "pxSceneDocument.h"

#include <map>
#include <optional>
#include <string>

namespace parallax
{
namespace gui
{
/**
 * An undoable change of the scene's reserved top-level sections (Scene::Extensions: "display",
 * "head_pose"), run through SceneDocument::execute like every other edit. A section set to
 * std::nullopt is removed. Consecutive commands merge when they carry the same gesture number
 * and touch the same sections (one head-slider drag is one undo step).
 *
 * SceneDocument has no call for these sections yet; this is what a
 * SceneDocument::setExtension(key, json) would do.
 */
class ExtensionEditCommand : public SceneCommand
{
public:
  using Sections = std::map<std::string, std::optional<std::string>>;

  ExtensionEditCommand(Sections after, std::string text, int gesture);

  std::string text() const override { return this->Text; }
  SceneChange redo(Scene& scene) override;
  SceneChange undo(Scene& scene) override;
  bool mergeWith(const SceneCommand& next) override;

private:
  static void apply(Scene& scene, const Sections& sections);

  Sections After;
  Sections Before;
  bool HaveBefore = false;
  std::string Text;
  int Gesture;
};
} // namespace gui
} // namespace parallax

#endif
