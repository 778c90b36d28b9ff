// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDltCalibration_h
#define pxDltCalibration_h

#include "ParallaxKinematicsModule.h"
#include "pxCamera.h"

#include <array>
#include <string>
#include <vector>

namespace parallax
{
/** One camera's view of a calibration object: world points and their pixels, pairwise. */
struct CalibrationView
{
  std::string Camera;
  int Width = 0;
  int Height = 0;
  std::vector<std::array<double, 3>> World;
  std::vector<std::array<double, 2>> Pixels;
};

struct DltCalibrationResult
{
  /** K, R, t from the DLT (no distortion), or refined (with distortion) when asked. */
  parallax::Camera Camera;
  /** The 3x4 DLT projection matrix, row-major, scaled so that |P3| (row 3 of M) = 1. */
  std::array<double, 12> P{};
  /** sqrt(mean squared pixel distance |project(X) - (u, v)|^2) over the points. */
  double Rms = 0.0;
  double Max = 0.0;
  /** true when refineCalibration (OpenCV) ran. */
  bool Refined = false;
};

/**
 * Camera calibration by the direct linear transformation (Abdel-Aziz & Karara 1971) from at
 * least 6 known, non-coplanar world points: the 11 parameters of P = K [R | t] as the null
 * vector of the 2n x 12 system (Hartley's normalisation of pixels and world points, Eigen
 * JacobiSVD), then K (upper triangular, positive diagonal, K22 = 1), the rotation R (det +1)
 * and t from the RQ decomposition of P's left 3x3 block. The camera is in front of the
 * points (P is negated when needed). No lens distortion. Throws parallax::Error (subject
 * names the view) for fewer than 6 points, coplanar or degenerate configurations.
 */
PARALLAXKINEMATICS_EXPORT DltCalibrationResult calibrateDlt(const CalibrationView& view);

/**
 * Refine a calibration with OpenCV's cv::calibrateCamera (Levenberg-Marquardt over K, the
 * distortion k1 k2 p1 p2 k3 when distortion is true, and the pose) starting from initial's
 * intrinsics (CALIB_USE_INTRINSIC_GUESS, required for a non-planar object; the DLT's skew
 * K01 is dropped, OpenCV's model has none): the peer of calibrateDlt and the step that adds
 * lens distortion. Without distortion only K and the pose are refined.
 */
PARALLAXKINEMATICS_EXPORT DltCalibrationResult refineCalibration(const CalibrationView& view,
  const parallax::Camera& initial,
  bool distortion = true);

/**
 * Calibrate a rig of cameras (any number; the DLT needs no stereo pairs) from one calibration
 * object seen by every camera: calibrateDlt per view, then refineCalibration when refine is
 * set. The result keeps the views' order.
 */
PARALLAXKINEMATICS_EXPORT std::vector<DltCalibrationResult> calibrateRig(
  const std::vector<CalibrationView>& views,
  bool refine = false);

/**
 * Read the inputs of a rig calibration: object (CSV "point,x,y,z", one row per known point)
 * and observations (CSV "point,camera,u,v" or the observation format "frame,point,camera,u,v";
 * the frame is ignored), cameras named as in the file, in first-appearance order, each with
 * the image size width x height. Throws parallax::Error naming the file and line.
 */
PARALLAXKINEMATICS_EXPORT std::vector<CalibrationView> readCalibrationViews(
  const std::string& objectPath,
  const std::string& observationPath,
  int width,
  int height);
} // namespace parallax

#endif
