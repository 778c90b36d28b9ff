// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPropertyEditCommand_h
#define pxPropertyEditCommand_h

#include "pxSceneDocument.h"

#include <string>

namespace parallax
{
namespace gui
{
/**
 * An edit made in the properties panel: a node's new transform or material, run through
 * SceneDocument::execute like every other edit. Consecutive edits merge only when they carry
 * the same gesture number (one slider drag, one held spin-box arrow, one burst of typing in
 * the same field), so each gesture is exactly one undo step, but changing the colour and then
 * the opacity are two. (SceneDocument::setMaterial merges every consecutive material change
 * of a node, which would fold separate gestures into one step.)
 */
class PropertyEditCommand : public SceneCommand
{
public:
  static std::unique_ptr<PropertyEditCommand> transform(NodeId id,
    const TransformSpec& xform,
    std::string text,
    int gesture);
  static std::unique_ptr<PropertyEditCommand> material(NodeId id,
    const Material& look,
    std::string text,
    int gesture);

  std::string text() const override { return this->Text; }
  SceneChange redo(Scene& scene) override;
  SceneChange undo(Scene& scene) override;
  bool mergeWith(const SceneCommand& next) override;

private:
  enum class Field
  {
    Transform,
    Material
  };
  PropertyEditCommand(NodeId id, Field field, std::string text, int gesture);

  NodeId Id;
  Field What;
  std::string Text;
  int Gesture;
  bool HaveBefore = false;
  TransformSpec XformBefore, XformAfter;
  Material LookBefore, LookAfter;
};
} // namespace gui
} // namespace parallax

#endif
