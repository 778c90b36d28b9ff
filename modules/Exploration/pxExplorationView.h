// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxExplorationView_h
#define pxExplorationView_h

#include "ParallaxExplorationModule.h"

#include "pxVolumePresets.h"

#include <vtkSmartPointer.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

class vtkActor;
class vtkDataObject;
class vtkProp;
class vtkRenderer;

namespace parallax
{
/**
 * How one object is shown for exploration: coloured by an array, volume-rendered, sliced. The
 * CLI's `render --color-by/--volume/--slice` and the GUI's Colour dock apply it per object.
 */
struct PARALLAXEXPLORATION_EXPORT ExplorationView
{
  std::string ColorBy;  // "[point:|cell:]NAME[:COMPONENT]" (ColorBy::parse)
  std::string ColorMap; // empty: viridis (grey for slices without ColorBy)
  std::optional<std::array<double, 2>> Range;
  bool LogScale = false;
  bool ScalarBar = true;
  bool Volume = false;
  std::string VolumePreset; // "" or "auto": TransferFunctionPreset::guess
  /**
   * An edited transfer function (absolute values); replaces VolumePreset when set. For a
   * surface coloured by ColorBy (not volume-rendered) it is the custom colour map: its colour
   * points give the colours, its opacity points the per-value alpha, over Range (256 entries).
   */
  std::optional<TransferFunctionPreset> Transfer;
  std::vector<std::string> Slices; // "x|y|z:POSITION" or "oblique:OX,OY,OZ:NX,NY,NZ"
  /** Window and level of the slices (grey range level -/+ window/2); overrides Range there. */
  std::optional<std::array<double, 2>> WindowLevel;

  /** Volume and slices need the object's data as read (image data), not just its surface. */
  bool needsData() const { return this->Volume || !this->Slices.empty(); }

  /** What apply() did for one object. */
  struct Outcome
  {
    bool Colored = false;
    bool Volume = false;
    int Slices = 0;
    std::string Skipped;                         // why the object was left as it was
    std::vector<vtkSmartPointer<vtkProp>> Props; // added to the renderer
  };

  /**
   * Apply to one object shown by actor (a vtkPolyDataMapper on its surface, its UserMatrix the
   * object's transform). data is the object as read (needed when needsData()). Volumes and
   * slices replace the surface by its outline; added props get the actor's matrix. A scalar
   * bar is added when addScalarBar and an array was coloured. Throws parallax::Error for bad
   * options (unknown colour map, bad slice syntax); objects without the array or without
   * image data are skipped (Outcome::Skipped says why).
   */
  Outcome apply(vtkRenderer* renderer,
    vtkActor* actor,
    vtkDataObject* data,
    bool addScalarBar) const;
};
} // namespace parallax

#endif
