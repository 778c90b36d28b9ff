// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCameraCalibration.h"

#include "pxError.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

namespace parallax
{
namespace
{
std::vector<cv::Point3f> boardPoints(const ChessboardOptions& o)
{
  std::vector<cv::Point3f> pts;
  for (int r = 0; r < o.Rows; ++r)
  {
    for (int c = 0; c < o.Columns; ++c)
    {
      pts.emplace_back(
        static_cast<float>(c * o.SquareSize), static_cast<float>(r * o.SquareSize), 0.0f);
    }
  }
  return pts;
}

cv::Mat loadGray(const std::string& path, cv::Size& size)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    throw Error(path, "no such file");
  }
  cv::Mat m;
  try
  {
    m = cv::imread(path, cv::IMREAD_GRAYSCALE);
  }
  catch (const cv::Exception& e)
  {
    throw Error(path, "cannot read the image: " + e.err);
  }
  if (m.empty())
  {
    throw Error(path, "not an image OpenCV can read");
  }
  if (size.width == 0)
  {
    size = m.size();
  }
  else if (size != m.size())
  {
    throw Error(path,
      "image size " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
        " differs from the first image's " + std::to_string(size.width) + "x" +
        std::to_string(size.height));
  }
  return m;
}

bool detect(const cv::Mat& gray, const ChessboardOptions& o, std::vector<cv::Point2f>& corners)
{
  const cv::Size pattern(o.Columns, o.Rows);
  if (!cv::findChessboardCorners(
        gray, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
  {
    return false;
  }
  cv::cornerSubPix(gray,
    corners,
    cv::Size(11, 11),
    cv::Size(-1, -1),
    cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 30, 0.01));
  return true;
}

Camera toCamera(const cv::Mat& k, const cv::Mat& d, cv::Size size, const std::string& name)
{
  Camera cam;
  cam.Name = name;
  cam.Width = size.width;
  cam.Height = size.height;
  for (int i = 0; i < 9; ++i)
  {
    cam.K[i] = k.at<double>(i / 3, i % 3);
  }
  for (int i = 0; i < static_cast<int>(d.total()); ++i)
  {
    cam.Distortion.push_back(d.at<double>(i));
  }
  return cam;
}
} // namespace

ChessboardView findChessboard(const std::string& path, const ChessboardOptions& options)
{
  cv::Size size;
  const cv::Mat gray = loadGray(path, size);
  ChessboardView view;
  view.Image = path;
  std::vector<cv::Point2f> corners;
  view.Found = detect(gray, options, corners);
  for (const auto& c : corners)
  {
    view.Corners.push_back({ c.x, c.y });
  }
  return view;
}

CalibrationResult calibrateChessboard(const std::vector<std::string>& images,
  const ChessboardOptions& options)
{
  CalibrationResult result;
  cv::Size size;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> imagePoints;
  for (const std::string& path : images)
  {
    const cv::Mat gray = loadGray(path, size);
    std::vector<cv::Point2f> corners;
    if (detect(gray, options, corners))
    {
      imagePoints.push_back(corners);
      object.push_back(boardPoints(options));
      result.Used.push_back(path);
    }
    else
    {
      result.Rejected.push_back(path);
    }
  }
  if (imagePoints.size() < 3)
  {
    throw Error(images.empty() ? "calibration" : images.front(),
      "the chessboard was found in " + std::to_string(imagePoints.size()) +
        " images; calibration needs at least 3");
  }
  cv::Mat k;
  cv::Mat d;
  std::vector<cv::Mat> rvecs;
  std::vector<cv::Mat> tvecs;
  try
  {
    result.Rms = cv::calibrateCamera(object, imagePoints, size, k, d, rvecs, tvecs);
  }
  catch (const cv::Exception& e)
  {
    throw Error(images.front(), "calibration failed: " + e.err);
  }
  result.Camera = toCamera(k, d, size, "cam0");
  return result;
}

StereoCalibrationResult calibrateStereo(const std::vector<std::string>& left,
  const std::vector<std::string>& right,
  const ChessboardOptions& options)
{
  if (left.size() != right.size())
  {
    throw Error("stereo calibration", "expected as many left images as right images");
  }
  StereoCalibrationResult result;
  cv::Size size;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> points[2];
  for (std::size_t i = 0; i < left.size(); ++i)
  {
    std::vector<cv::Point2f> a;
    std::vector<cv::Point2f> b;
    const cv::Mat ga = loadGray(left[i], size);
    const cv::Mat gb = loadGray(right[i], size);
    if (detect(ga, options, a) && detect(gb, options, b))
    {
      points[0].push_back(a);
      points[1].push_back(b);
      object.push_back(boardPoints(options));
      result.UsedPairs.push_back(left[i] + " " + right[i]);
    }
  }
  if (object.size() < 3)
  {
    throw Error(left.empty() ? "stereo calibration" : left.front(),
      "the chessboard was found in both images of " + std::to_string(object.size()) +
        " pairs; stereo calibration needs at least 3");
  }
  cv::Mat k[2];
  cv::Mat d[2];
  for (int c = 0; c < 2; ++c)
  {
    std::vector<cv::Mat> rvecs;
    std::vector<cv::Mat> tvecs;
    cv::calibrateCamera(object, points[c], size, k[c], d[c], rvecs, tvecs);
  }
  cv::Mat r;
  cv::Mat t;
  cv::Mat e;
  cv::Mat f;
  result.Rms = cv::stereoCalibrate(object,
    points[0],
    points[1],
    k[0],
    d[0],
    k[1],
    d[1],
    size,
    r,
    t,
    e,
    f,
    cv::CALIB_USE_INTRINSIC_GUESS,
    cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-6));
  Camera a = toCamera(k[0], d[0], size, "left");
  Camera b = toCamera(k[1], d[1], size, "right");
  for (int i = 0; i < 9; ++i)
  {
    b.R[i] = r.at<double>(i / 3, i % 3);
  }
  for (int i = 0; i < 3; ++i)
  {
    b.t[i] = t.at<double>(i);
  }
  result.Cameras = { a, b };
  return result;
}
} // namespace parallax
