// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxImageComparison_h
#define pxImageComparison_h

#include <string>

class vtkImageData;

namespace parallax
{
/**
 * Baseline comparison for rendering tests, as VTK's regression tests do it:
 * vtkImageDifference's thresholded error (per-pixel colour distance after its small
 * neighbourhood search, averaged) must not exceed Threshold = 0.15 against
 * tests/baselines/NAME.png or one of its alternates NAME_1.png, NAME_2.png.
 * On failure the actual image and the difference image are written to
 * build/Testing/Temporary/NAME.actual.png and NAME.diff.png.
 * With PARALLAX_UPDATE_BASELINES=1 a missing or failing baseline is (re)written instead.
 */
struct ImageComparison
{
  static constexpr double Threshold = 0.15;
  bool Passed = false;
  double Error = 0.0;
  std::string Message;

  static ImageComparison compare(vtkImageData* image, const std::string& name);
  /** The error between two images (no files involved). */
  static double difference(vtkImageData* a, vtkImageData* b);
};
} // namespace parallax

#endif
