// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTriangulation_h
#define pxTriangulation_h

#include "ParallaxKinematicsModule.h"

#include "pxCamera.h"

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace parallax
{
/** One 2-D sighting of a marker: the camera's index and the (distorted) pixel position. */
struct ImageObservation
{
  std::size_t Camera = 0;
  double u = 0.0;
  double v = 0.0;
};

struct TriangulatedPoint
{
  std::array<double, 3> X{ std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::quiet_NaN() };
  /** At least two views, a finite solution in front of every camera that saw it. */
  bool Valid = false;
  int Views = 0;
  /** sqrt(mean over the views of the squared pixel distance |project(X) - (u, v)|^2). */
  double ReprojectionRms = std::numeric_limits<double>::quiet_NaN();
  /** The largest of those distances (pixels). */
  double ReprojectionMax = std::numeric_limits<double>::quiet_NaN();
};

/**
 * Direct linear transformation (Abdel-Aziz & Karara 1971) for any number of views: each
 * observation is undistorted to normalised coordinates (a, b) and contributes the rows
 * a P3 - P1 and b P3 - P2 of P = [R | t]; the homogeneous point is the right singular vector
 * of the smallest singular value (Eigen JacobiSVD) after the world coordinates are centred
 * on the cameras and scaled to unit size (Hartley's conditioning). Observations whose camera
 * index is out of range throw parallax::Error.
 */
PARALLAXKINEMATICS_EXPORT TriangulatedPoint triangulateDlt(const std::vector<Camera>& cameras,
  const std::vector<ImageObservation>& observations);

/**
 * The same two-view problem solved by OpenCV's cv::triangulatePoints (undistorted pixels from
 * cv::undistortPoints with P = K, and P = K [R | t]) for cross-checks; reprojection as above.
 */
PARALLAXKINEMATICS_EXPORT TriangulatedPoint triangulateOpenCv(const std::vector<Camera>& cameras,
  const ImageObservation& first,
  const ImageObservation& second);

/** Observations of one marker in one frame, as the observation file lists them. */
struct MarkerObservations
{
  long long Frame = 0;
  std::string Point;
  std::vector<ImageObservation> Views;
};

/**
 * Read an observation CSV: a header line "frame,point,camera,u,v" and one row per sighting;
 * camera is a camera's name in cameras (or its 0-based index); u, v are pixels. Rows of one
 * (frame, point) pair are grouped in first-appearance order. Throws parallax::Error naming the
 * file and the line of the problem.
 */
PARALLAXKINEMATICS_EXPORT std::vector<MarkerObservations> readObservations(const std::string& path,
  const std::vector<Camera>& cameras);
} // namespace parallax

#endif
