// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSyntheticRig_h
#define pxSyntheticRig_h

#include "ParallaxKinematicsModule.h"

#include "pxBlobDetection.h"
#include "pxCamera.h"
#include "pxTriangulation.h"

#include <array>
#include <cstdint>
#include <vector>

namespace parallax
{
/** A ring of cameras with known calibration, for tests and benchmarks (ground truth). */
struct RingRigOptions
{
  int Cameras = 4;
  /** Ring radius and height of the cameras above the z = 0 floor (world units, e.g. mm). */
  double Radius = 3000.0;
  double Height = 2000.0;
  /** Every camera looks at this point; world z is "up" in the images. */
  std::array<double, 3> Target{ 0.0, 0.0, 1000.0 };
  int Width = 1280;
  int Height_px = 1024;
  double Focal = 1400.0;
  /** OpenCV coefficients given to every camera (k1 k2 p1 p2 k3), empty for none. */
  std::vector<double> Distortion{ -0.12, 0.05, 0.0005, -0.0003, 0.0 };
};

/** Cameras evenly spaced on the ring (names cam0, cam1, ...). */
PARALLAXKINEMATICS_EXPORT std::vector<Camera> makeRingRig(const RingRigOptions& options = {});

/**
 * Project X into every camera that sees it inside the image (z_cam > 0); with noiseSigma > 0
 * Gaussian pixel noise (seeded, reproducible) is added to u and v.
 */
PARALLAXKINEMATICS_EXPORT std::vector<ImageObservation> observePoint(
  const std::vector<Camera>& cameras,
  const std::array<double, 3>& X,
  double noiseSigma = 0.0,
  std::uint32_t seed = 1);

/**
 * A dark image (background level 10) with a bright Gaussian spot (peak 240, standard
 * deviation sigma pixels) at every projected point: a rendered view of retro-reflective
 * markers for blob detection. Points outside the image or behind the camera are skipped.
 */
PARALLAXKINEMATICS_EXPORT GrayImage renderMarkers(const Camera& camera,
  const std::vector<std::array<double, 3>>& points,
  double sigma = 1.5);
} // namespace parallax

#endif
