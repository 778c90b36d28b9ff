// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDltCalibration.h"

#include "pxError.h"

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace parallax
{
namespace
{
void measure(const CalibrationView& view, DltCalibrationResult& result)
{
  double sum = 0.0;
  double worst = 0.0;
  for (std::size_t i = 0; i < view.World.size(); ++i)
  {
    const auto uv = result.Camera.project(view.World[i]);
    const double du = uv[0] - view.Pixels[i][0];
    const double dv = uv[1] - view.Pixels[i][1];
    const double d2 = du * du + dv * dv;
    sum += d2;
    worst = std::max(worst, std::sqrt(d2));
  }
  result.Rms = view.World.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(view.World.size()));
  result.Max = worst;
}

std::string subjectOf(const CalibrationView& view)
{
  return view.Camera.empty() ? std::string("DLT calibration") : "camera " + view.Camera;
}

void checkView(const CalibrationView& view)
{
  if (view.World.size() != view.Pixels.size())
  {
    throw Error(subjectOf(view), "world points and pixels differ in number");
  }
  if (view.World.size() < 6)
  {
    throw Error(subjectOf(view),
      "DLT calibration needs at least 6 known points, the camera sees " +
        std::to_string(view.World.size()));
  }
}
} // namespace

DltCalibrationResult calibrateDlt(const CalibrationView& view)
{
  checkView(view);
  const std::string subject = subjectOf(view);
  const auto n = static_cast<Eigen::Index>(view.World.size());
  // Hartley's normalisation: centroid at the origin, mean distance sqrt(3) (world) and
  // sqrt(2) (pixels).
  Eigen::Vector3d wc = Eigen::Vector3d::Zero();
  Eigen::Vector2d pc = Eigen::Vector2d::Zero();
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const auto k = static_cast<std::size_t>(i);
    wc += Eigen::Vector3d(view.World[k][0], view.World[k][1], view.World[k][2]);
    pc += Eigen::Vector2d(view.Pixels[k][0], view.Pixels[k][1]);
  }
  wc /= static_cast<double>(n);
  pc /= static_cast<double>(n);
  double wd = 0.0;
  double pd = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const auto k = static_cast<std::size_t>(i);
    wd += (Eigen::Vector3d(view.World[k][0], view.World[k][1], view.World[k][2]) - wc).norm();
    pd += (Eigen::Vector2d(view.Pixels[k][0], view.Pixels[k][1]) - pc).norm();
  }
  wd /= static_cast<double>(n);
  pd /= static_cast<double>(n);
  if (!(wd > 0.0) || !(pd > 0.0))
  {
    throw Error(subject, "the calibration points (or their pixels) all coincide");
  }
  const double ws = std::sqrt(3.0) / wd;
  const double ps = std::sqrt(2.0) / pd;
  Eigen::Matrix4d Tw = Eigen::Matrix4d::Identity();
  Tw.block<3, 3>(0, 0) *= ws;
  Tw.block<3, 1>(0, 3) = -ws * wc;
  Eigen::Matrix3d Tp = Eigen::Matrix3d::Identity();
  Tp.block<2, 2>(0, 0) *= ps;
  Tp.block<2, 1>(0, 2) = -ps * pc;

  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 12);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector4d X =
      Tw * Eigen::Vector4d(view.World[k][0], view.World[k][1], view.World[k][2], 1.0);
    const Eigen::Vector3d x = Tp * Eigen::Vector3d(view.Pixels[k][0], view.Pixels[k][1], 1.0);
    A.block<1, 4>(2 * i, 0) = X.transpose();
    A.block<1, 4>(2 * i, 8) = -x[0] * X.transpose();
    A.block<1, 4>(2 * i + 1, 4) = X.transpose();
    A.block<1, 4>(2 * i + 1, 8) = -x[1] * X.transpose();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  // A rank below 11 (coplanar points, all on a line, ...) leaves P undetermined.
  if (!(s[10] > 1e-9 * s[0]))
  {
    throw Error(subject,
      "the calibration points do not determine the camera (coplanar or collinear points; "
      "the DLT needs a 3-D object)");
  }
  const Eigen::VectorXd p = svd.matrixV().col(11);
  Eigen::Matrix<double, 3, 4> Pn;
  Pn << p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], p[10], p[11];
  Eigen::Matrix<double, 3, 4> P = Tp.inverse() * Pn * Tw;
  // Scale: the last row of M a unit vector; sign: points in front (positive depth), which
  // also makes det(M) > 0 for a right-handed camera.
  P /= P.block<1, 3>(2, 0).norm();
  const Eigen::Vector4d first(view.World[0][0], view.World[0][1], view.World[0][2], 1.0);
  if ((P.row(2) * first) < 0.0)
  {
    P = -P;
  }
  Eigen::Matrix3d M = P.block<3, 3>(0, 0);
  if (M.determinant() < 0.0)
  {
    throw Error(subject,
      "the DLT solution is a mirror image (det M < 0): the pixel axes or the world axes "
      "are left-handed");
  }
  // RQ decomposition M = K R from the QR decomposition of the row-reversed transpose.
  Eigen::Matrix3d flip = Eigen::Matrix3d::Zero();
  flip(0, 2) = flip(1, 1) = flip(2, 0) = 1.0;
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr((flip * M).transpose());
  const Eigen::Matrix3d Q = qr.householderQ();
  const Eigen::Matrix3d Rq = qr.matrixQR().triangularView<Eigen::Upper>();
  Eigen::Matrix3d K = flip * Rq.transpose() * flip;
  Eigen::Matrix3d R = flip * Q.transpose();
  const Eigen::Vector3d signs(
    K(0, 0) < 0.0 ? -1.0 : 1.0, K(1, 1) < 0.0 ? -1.0 : 1.0, K(2, 2) < 0.0 ? -1.0 : 1.0);
  K = K * signs.asDiagonal();
  R = signs.asDiagonal() * R;
  if (R.determinant() < 0.0)
  {
    throw Error(subject, "the DLT rotation is improper (det R < 0)");
  }
  const Eigen::Vector3d t = K.inverse() * P.col(3);
  K /= K(2, 2);

  DltCalibrationResult result;
  Camera& cam = result.Camera;
  cam.Name = view.Camera;
  cam.Width = view.Width;
  cam.Height = view.Height;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      cam.K[static_cast<std::size_t>(3 * i + j)] = K(i, j);
      cam.R[static_cast<std::size_t>(3 * i + j)] = R(i, j);
    }
    cam.t[static_cast<std::size_t>(i)] = t[i];
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      result.P[static_cast<std::size_t>(4 * i + j)] = P(i, j);
    }
  }
  cam.validate(subject);
  measure(view, result);
  return result;
}

DltCalibrationResult refineCalibration(const CalibrationView& view,
  const Camera& initial,
  bool distortion)
{
  checkView(view);
  const std::string subject = subjectOf(view);
  std::vector<std::vector<cv::Point3f>> object(1);
  std::vector<std::vector<cv::Point2f>> image(1);
  for (std::size_t i = 0; i < view.World.size(); ++i)
  {
    object[0].emplace_back(static_cast<float>(view.World[i][0]),
      static_cast<float>(view.World[i][1]),
      static_cast<float>(view.World[i][2]));
    image[0].emplace_back(
      static_cast<float>(view.Pixels[i][0]), static_cast<float>(view.Pixels[i][1]));
  }
  cv::Mat K(3, 3, CV_64F);
  for (int i = 0; i < 9; ++i)
  {
    K.at<double>(i / 3, i % 3) = initial.K[static_cast<std::size_t>(i)];
  }
  // OpenCV's model has no skew: the DLT's (small) K01 is dropped from the starting guess.
  K.at<double>(0, 1) = 0.0;
  cv::Mat dist = cv::Mat::zeros(1, 5, CV_64F);
  std::vector<cv::Mat> rvecs;
  std::vector<cv::Mat> tvecs;
  int flags = cv::CALIB_USE_INTRINSIC_GUESS;
  if (!distortion)
  {
    flags |= cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3;
  }
  const int width = view.Width > 0 ? view.Width : static_cast<int>(2.0 * initial.K[2] + 1.0);
  const int height = view.Height > 0 ? view.Height : static_cast<int>(2.0 * initial.K[5] + 1.0);
  try
  {
    cv::calibrateCamera(object, image, cv::Size(width, height), K, dist, rvecs, tvecs, flags);
  }
  catch (const cv::Exception& e)
  {
    throw Error(subject, std::string("OpenCV calibrateCamera failed: ") + e.what());
  }
  DltCalibrationResult result;
  Camera& cam = result.Camera;
  cam.Name = view.Camera;
  cam.Width = view.Width;
  cam.Height = view.Height;
  for (int i = 0; i < 9; ++i)
  {
    cam.K[static_cast<std::size_t>(i)] = K.at<double>(i / 3, i % 3);
  }
  cam.Distortion.clear();
  if (distortion)
  {
    for (int i = 0; i < 5; ++i)
    {
      cam.Distortion.push_back(dist.at<double>(0, i));
    }
  }
  cv::Mat R;
  cv::Rodrigues(rvecs[0], R);
  for (int i = 0; i < 9; ++i)
  {
    cam.R[static_cast<std::size_t>(i)] = R.at<double>(i / 3, i % 3);
  }
  for (int i = 0; i < 3; ++i)
  {
    cam.t[static_cast<std::size_t>(i)] = tvecs[0].at<double>(i, 0);
  }
  cam.validate(subject);
  const std::array<double, 12> P = cam.projectionMatrix();
  const double norm = std::sqrt(P[8] * P[8] + P[9] * P[9] + P[10] * P[10]);
  for (std::size_t i = 0; i < 12; ++i)
  {
    result.P[i] = P[i] / norm;
  }
  result.Refined = true;
  measure(view, result);
  return result;
}

std::vector<DltCalibrationResult> calibrateRig(const std::vector<CalibrationView>& views,
  bool refine)
{
  std::vector<DltCalibrationResult> out;
  for (const CalibrationView& view : views)
  {
    DltCalibrationResult r = calibrateDlt(view);
    if (refine)
    {
      r = refineCalibration(view, r.Camera, true);
    }
    out.push_back(std::move(r));
  }
  return out;
}

namespace
{
std::vector<std::string> splitCsv(const std::string& line)
{
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ','))
  {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' '))
    {
      cell.pop_back();
    }
    while (!cell.empty() && cell.front() == ' ')
    {
      cell.erase(0, 1);
    }
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',')
  {
    out.emplace_back();
  }
  return out;
}

double numberAt(const std::string& path, std::size_t line, const std::string& cell)
{
  double v = 0.0;
  const char* end = cell.data() + cell.size();
  const auto r = std::from_chars(cell.data(), end, v);
  if (cell.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
  {
    throw Error(path, "line " + std::to_string(line) + ": '" + cell + "' is not a number");
  }
  return v;
}

/** The rows of a CSV with the given header (the names, in this order). */
std::vector<std::vector<std::string>> readTable(const std::string& path,
  const std::vector<std::vector<std::string>>& headers,
  std::size_t& which)
{
  std::ifstream in(path);
  if (!in)
  {
    throw Error(path, "cannot be opened for reading");
  }
  std::string line;
  if (!std::getline(in, line))
  {
    throw Error(path, "the file is empty");
  }
  const std::vector<std::string> head = splitCsv(line);
  which = headers.size();
  for (std::size_t h = 0; h < headers.size(); ++h)
  {
    if (head == headers[h])
    {
      which = h;
    }
  }
  if (which == headers.size())
  {
    std::string expected;
    for (const auto& h : headers)
    {
      std::string joined;
      for (const auto& c : h)
      {
        joined += (joined.empty() ? "" : ",") + c;
      }
      expected += (expected.empty() ? "'" : " or '") + joined + "'";
    }
    throw Error(path, "line 1: expected the header " + expected + ", got '" + line + "'");
  }
  std::vector<std::vector<std::string>> rows;
  std::size_t number = 1;
  while (std::getline(in, line))
  {
    ++number;
    if (line.empty() || line == "\r")
    {
      continue;
    }
    std::vector<std::string> cells = splitCsv(line);
    if (cells.size() != headers[which].size())
    {
      throw Error(path,
        "line " + std::to_string(number) + ": expected " + std::to_string(headers[which].size()) +
          " cells, got " + std::to_string(cells.size()));
    }
    cells.push_back(std::to_string(number));
    rows.push_back(std::move(cells));
  }
  return rows;
}
} // namespace

std::vector<CalibrationView> readCalibrationViews(const std::string& objectPath,
  const std::string& observationPath,
  int width,
  int height)
{
  std::size_t which = 0;
  std::map<std::string, std::array<double, 3>> object;
  for (const auto& row : readTable(objectPath, { { "point", "x", "y", "z" } }, which))
  {
    const std::size_t line = std::stoul(row[4]);
    if (!object
           .emplace(row[0],
             std::array<double, 3>{ numberAt(objectPath, line, row[1]),
               numberAt(objectPath, line, row[2]),
               numberAt(objectPath, line, row[3]) })
           .second)
    {
      throw Error(objectPath, "line " + std::to_string(line) + ": point '" + row[0] + "' twice");
    }
  }
  std::vector<CalibrationView> views;
  std::map<std::string, std::size_t> index;
  const auto rows = readTable(observationPath,
    { { "point", "camera", "u", "v" }, { "frame", "point", "camera", "u", "v" } },
    which);
  const std::size_t offset = which == 1 ? 1 : 0;
  for (const auto& row : rows)
  {
    const std::size_t line = std::stoul(row.back());
    const std::string& point = row[offset];
    const std::string& camera = row[offset + 1];
    const auto known = object.find(point);
    if (known == object.end())
    {
      throw Error(observationPath,
        "line " + std::to_string(line) + ": point '" + point + "' is not in " + objectPath);
    }
    auto [it, fresh] = index.emplace(camera, views.size());
    if (fresh)
    {
      CalibrationView view;
      view.Camera = camera;
      view.Width = width;
      view.Height = height;
      views.push_back(std::move(view));
    }
    CalibrationView& view = views[it->second];
    view.World.push_back(known->second);
    view.Pixels.push_back({ numberAt(observationPath, line, row[offset + 2]),
      numberAt(observationPath, line, row[offset + 3]) });
  }
  if (views.empty())
  {
    throw Error(observationPath, "no observations");
  }
  return views;
}
} // namespace parallax
