// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDepthPrecision_h
#define pxDepthPrecision_h

#include "ParallaxRenderingModule.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkImageData;
class vtkRenderWindow;

namespace parallax
{
/**
 * Depth-buffer precision (seed II.7): the analysis and an experiment that checks it.
 *
 * Analysis: a b-bit fixed-point z-buffer with near n and far f resolves, at eye distance z,
 * dz = z^2 (f - n) / (f n 2^b). A 32-bit float buffer with the usual [0, 1] mapping stores
 * d = f/(f-n) (1 - n/z), which lies in [0.5, 1) for all but the nearest depths, where floats are
 * spaced 2^-24: it resolves about as much as 24-bit fixed point (it helps only with a
 * reversed mapping, which VTK 9.1 does not use).
 *
 * Experiment: two parallel squares at distance z (tilted by 10 degrees so that their depth
 * spans many buffer levels), the back one a separation s behind the front one, rendered into an own
 * framebuffer (vtkFramebufferPass) with the chosen depth format and an explicit clipping range.
 * Below the resolution both land in the same depth value and the back square shows through
 * (z-fighting).
 *
 * Why an earlier demo's threshold did not move with the near plane: VTK replaces the camera's
 * clipping range with one fitted to the visible bounds whenever ResetCamera() or
 * ResetCameraClippingRange() runs (every interactor style does it on every interaction), so
 * the near plane the user set was never used. The experiment sets the range after all
 * resets and never resets it; then the threshold follows the formula.
 */
enum class DepthFormat
{
  Fixed16,
  Fixed24,
  Fixed32,
  Float32
};

PARALLAXRENDERING_EXPORT const char* depthFormatName(DepthFormat format);
/** "16", "24", "32", "32f"; false if unknown. */
PARALLAXRENDERING_EXPORT bool parseDepthFormat(const std::string& text, DepthFormat& format);

/** The analytic smallest separable depth difference at distance z (metres, like n and f). */
PARALLAXRENDERING_EXPORT double depthResolution(DepthFormat format, double n, double f, double z);

struct PARALLAXRENDERING_EXPORT FightingSample
{
  double Separation = 0.0;
  /** Fraction of the square's pixels where the back square shows (0 = resolved). */
  double BackFraction = 0.0;
};

class PARALLAXRENDERING_EXPORT DepthPrecisionExperiment
{
public:
  /** window: an OpenGL render window to draw in (an OSMesa one in headless programs). */
  explicit DepthPrecisionExperiment(vtkRenderWindow* window);

  DepthFormat Format = DepthFormat::Fixed16;
  double Near = 0.1;
  double Far = 100.0;
  /** Distance of the front square from the eye. */
  double Distance = 2.0;
  /**
   * Mimic an interactive viewer: call ResetCameraClippingRange() before rendering, as VTK's
   * interactor styles do (the cause of the near-plane-independent threshold).
   */
  bool ResetClippingRange = false;

  FightingSample measure(double separation) const;
  /**
   * The two squares (front red, back blue) at separation, rendered into the own framebuffer
   * with the chosen depth format: an RGB image of the window's size. backFirst: draw the back
   * square first.
   */
  vtkSmartPointer<vtkImageData> image(double separation, bool backFirst = false) const;
  /** Fraction of the squares' pixels in image where the back (blue) square shows. */
  static double backFraction(vtkImageData* image);
  /**
   * The smallest separation (to 5 %) from which the front square wins at at least 99 % of its
   * pixels, searched between 1e-4 and 1e4 times the analytic resolution.
   */
  double threshold() const;

private:
  vtkRenderWindow* Window;
};
} // namespace parallax

#endif
