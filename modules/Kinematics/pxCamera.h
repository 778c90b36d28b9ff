// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCamera_h
#define pxCamera_h

#include "ParallaxKinematicsModule.h"

#include <array>
#include <string>
#include <vector>

namespace parallax
{
/**
 * A calibrated pinhole camera in OpenCV's model: x_cam = R X + t (world to camera),
 * (a, b) = (x_cam / z_cam, y_cam / z_cam), distorted by Distortion (OpenCV order
 * k1 k2 p1 p2 [k3 [k4 k5 k6]]: radial, tangential and the rational model), then
 * (u, v) = K (a', b', 1). Pixel centres are at integer coordinates (OpenCV's convention).
 * Matrices are row-major.
 */
struct PARALLAXKINEMATICS_EXPORT Camera
{
  std::string Name;
  int Width = 0;
  int Height = 0;
  std::array<double, 9> K{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  /** 0, 4, 5 or 8 coefficients. */
  std::vector<double> Distortion;
  std::array<double, 9> R{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::array<double, 3> t{ 0, 0, 0 };

  /** The camera centre in world coordinates, -R^T t. */
  std::array<double, 3> centre() const;
  /** X in camera coordinates. */
  std::array<double, 3> toCamera(const std::array<double, 3>& world) const;
  /** Pixel position of a world point (with distortion); z_cam must be positive. */
  std::array<double, 2> project(const std::array<double, 3>& world) const;
  /** Normalised undistorted coordinates (a, b) of a pixel (iterative inverse of the model). */
  std::array<double, 2> undistort(double u, double v) const;
  /** The 3x4 projection matrix K [R | t] (row-major), for an undistorted pixel. */
  std::array<double, 12> projectionMatrix() const;
  /** Throws parallax::Error (subject names the file) when K, R or Distortion are unusable. */
  void validate(const std::string& subject) const;
};

/**
 * Read cameras from an OpenCV FileStorage file (.yml/.yaml, .json or .xml, by extension):
 *
 *   cameras:
 *     - name: "cam0"
 *       image_width: 640
 *       image_height: 480
 *       camera_matrix: !!opencv-matrix { rows: 3, cols: 3, dt: d, data: [...] }
 *       distortion_coefficients: !!opencv-matrix { rows: 1, cols: 5, dt: d, data: [...] }
 *       rotation: 3x3 matrix (world to camera), or rvec: 3x1 Rodrigues vector
 *       translation: 3x1 matrix (x_cam = R X + t)
 *
 * A file with a single camera written by OpenCV's calibration sample (camera_matrix,
 * distortion_coefficients, image_width, image_height at the top level) is one camera at the
 * world origin. Throws parallax::Error naming the file and the reason.
 */
PARALLAXKINEMATICS_EXPORT std::vector<Camera> readCameras(const std::string& path);
/** Write cameras in the format readCameras reads (atomically; format by extension). */
PARALLAXKINEMATICS_EXPORT void writeCameras(const std::string& path,
  const std::vector<Camera>& cameras);
} // namespace parallax

#endif
