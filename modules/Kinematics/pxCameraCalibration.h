// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCameraCalibration_h
#define pxCameraCalibration_h

#include "ParallaxKinematicsModule.h"

#include "pxCamera.h"

#include <array>
#include <string>
#include <vector>

namespace parallax
{
/** A planar chessboard target: inner corners per row and column, square size. */
struct ChessboardOptions
{
  int Columns = 9;
  int Rows = 6;
  /** Edge of one square in world units (the unit of the calibrated translations). */
  double SquareSize = 1.0;
};

/** The inner corners found in one image (sub-pixel), row by row. */
struct ChessboardView
{
  std::string Image;
  bool Found = false;
  std::vector<std::array<double, 2>> Corners;
};

/** OpenCV findChessboardCorners + cornerSubPix on one image file. */
PARALLAXKINEMATICS_EXPORT ChessboardView findChessboard(const std::string& path,
  const ChessboardOptions& options = {});

struct CalibrationResult
{
  /** Intrinsics and 5 distortion coefficients; R = I, t = 0. */
  parallax::Camera Camera;
  /** OpenCV's RMS reprojection error over all used corners (pixels). */
  double Rms = 0.0;
  std::vector<std::string> Used;
  std::vector<std::string> Rejected;
};

/**
 * Intrinsic calibration (cv::calibrateCamera) from chessboard images; images where the board
 * is not found are listed in Rejected. Throws parallax::Error when fewer than 3 images can be
 * used or the images differ in size.
 */
PARALLAXKINEMATICS_EXPORT CalibrationResult calibrateChessboard(
  const std::vector<std::string>& images,
  const ChessboardOptions& options = {});

struct StereoCalibrationResult
{
  /** The first camera at the world origin, the second at (R, t) from cv::stereoCalibrate. */
  std::vector<Camera> Cameras;
  double Rms = 0.0;
  std::vector<std::string> UsedPairs;
};

/**
 * Stereo calibration of two cameras from image pairs (left[i], right[i]) of the same board:
 * each camera is calibrated alone first, then cv::stereoCalibrate refines the intrinsics
 * (CALIB_USE_INTRINSIC_GUESS) and finds the pose of the second camera.
 */
PARALLAXKINEMATICS_EXPORT StereoCalibrationResult calibrateStereo(
  const std::vector<std::string>& left,
  const std::vector<std::string>& right,
  const ChessboardOptions& options = {});
} // namespace parallax

#endif
