// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxVolumePresets_h
#define pxVolumePresets_h

#include "ParallaxExplorationModule.h"

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkImageData;
class vtkVolume;
class vtkVolumeProperty;

namespace parallax
{
/**
 * A volume-rendering transfer function: colour and opacity control points over the scalar
 * value. CT presets are in Hounsfield units; Relative presets (MR, whose intensities have no
 * absolute scale) put their points at fractions 0..1 of the data range.
 *
 * - ct-bone: 3D Slicer's "CT-Bone" (bone opaque and ivory, soft tissue invisible).
 * - ct-soft-tissue: the soft-tissue window (level 40 HU, width 400 HU: -160..240 HU) as a
 *   translucent flesh ramp, bone kept half opaque.
 * - mr: a grey-brown ramp from 10 % to 100 % of the range (background invisible).
 */
struct PARALLAXEXPLORATION_EXPORT TransferFunctionPreset
{
  std::string Name;
  bool Relative = false;
  std::vector<std::array<double, 4>> Colors;    // value, r, g, b
  std::vector<std::array<double, 2>> Opacities; // value, opacity

  static std::vector<std::string> names();
  /** Throws parallax::Error listing the known presets. */
  static const TransferFunctionPreset& preset(const std::string& name);
  /** ct-bone for data that reaches below -500 (Hounsfield units), mr otherwise. */
  static const TransferFunctionPreset& guess(const std::array<double, 2>& range);

  /** A volume property for data with scalar range (linear interpolation, shading on). */
  vtkSmartPointer<vtkVolumeProperty> makeProperty(const std::array<double, 2>& range) const;
  /**
   * A vtkVolume of image (first scalar component) through vtkSmartVolumeMapper. Throws
   * parallax::Error when the image has no scalars.
   */
  static vtkSmartPointer<vtkVolume> makeVolume(vtkImageData* image, const std::string& presetName);
  /** The same with this transfer function (an edited one) instead of a named preset. */
  vtkSmartPointer<vtkVolume> makeVolume(vtkImageData* image) const;
  /** A copy with absolute values (Relative points placed on range); sorted by value. */
  TransferFunctionPreset absolute(const std::array<double, 2>& range) const;
  /**
   * Check an edited function: at least one colour and one opacity point, finite values,
   * colours and opacities in [0, 1]. Throws parallax::Error naming what is wrong.
   */
  void validate(const std::string& where) const;
};
} // namespace parallax

#endif
