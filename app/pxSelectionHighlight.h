// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSelectionHighlight_h
#define pxSelectionHighlight_h

#include <vtkActor.h>         // for a vtkNew member
#include <vtkNew.h>           // for the members
#include <vtkOutlineSource.h> // for a vtkNew member

class vtkRenderer;

namespace parallax
{
namespace gui
{
/**
 * The selected node's highlight in the 3D view: a bright box around the world bounds of its
 * visible actors (its subtree's, for a group). It is an extra actor that is not pickable and
 * not part of the scene, so it is never saved and never picked.
 */
class SelectionHighlight
{
public:
  explicit SelectionHighlight(vtkRenderer* renderer);
  ~SelectionHighlight();
  SelectionHighlight(const SelectionHighlight&) = delete;
  SelectionHighlight& operator=(const SelectionHighlight&) = delete;

  /** Show the box around bounds (xmin xmax ymin ymax zmin zmax), a little padded. */
  void show(const double bounds[6]);
  void hide();
  bool isShown() const;
  vtkActor* actor() const { return this->Actor; }

private:
  vtkRenderer* Renderer;
  vtkNew<vtkOutlineSource> Outline;
  vtkNew<vtkActor> Actor;
};
} // namespace gui
} // namespace parallax

#endif
