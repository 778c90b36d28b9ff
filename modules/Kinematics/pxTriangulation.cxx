// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTriangulation.h"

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
void finish(const std::vector<Camera>& cameras,
  const std::vector<ImageObservation>& obs,
  TriangulatedPoint& point)
{
  point.Views = static_cast<int>(obs.size());
  if (!std::isfinite(point.X[0]) || !std::isfinite(point.X[1]) || !std::isfinite(point.X[2]))
  {
    point.Valid = false;
    return;
  }
  double sum = 0.0;
  double worst = 0.0;
  bool inFront = true;
  for (const ImageObservation& o : obs)
  {
    const Camera& cam = cameras[o.Camera];
    if (!(cam.toCamera(point.X)[2] > 0.0))
    {
      inFront = false;
    }
    const auto uv = cam.project(point.X);
    const double d2 = (uv[0] - o.u) * (uv[0] - o.u) + (uv[1] - o.v) * (uv[1] - o.v);
    sum += d2;
    worst = std::max(worst, std::sqrt(d2));
  }
  point.ReprojectionRms = std::sqrt(sum / static_cast<double>(obs.size()));
  point.ReprojectionMax = worst;
  point.Valid = inFront && obs.size() >= 2;
}

void checkIndices(const std::vector<Camera>& cameras, const std::vector<ImageObservation>& obs)
{
  for (const ImageObservation& o : obs)
  {
    if (o.Camera >= cameras.size())
    {
      throw Error("triangulation",
        "camera index " + std::to_string(o.Camera) + " out of range (" +
          std::to_string(cameras.size()) + " cameras)");
    }
  }
}

double parseNumber(const std::string& cell,
  const std::string& path,
  std::size_t line,
  const char* column)
{
  double value = 0.0;
  const char* begin = cell.data();
  const char* end = cell.data() + cell.size();
  while (begin < end && (*begin == ' ' || *begin == '\t'))
  {
    ++begin;
  }
  while (end > begin && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r'))
  {
    --end;
  }
  const auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value))
  {
    throw Error(path,
      "line " + std::to_string(line) + ": " + column + " '" + cell + "' is not a finite number");
  }
  return value;
}

std::string trim(const std::string& s)
{
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos)
  {
    return "";
  }
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}
} // namespace

TriangulatedPoint triangulateDlt(const std::vector<Camera>& cameras,
  const std::vector<ImageObservation>& obs)
{
  checkIndices(cameras, obs);
  TriangulatedPoint point;
  if (obs.size() < 2)
  {
    point.Views = static_cast<int>(obs.size());
    return point;
  }
  // Conditioning: X = c + s X' with c the mean camera centre and s the mean distance of the
  // centres from it, so every column of A has a comparable size.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const ImageObservation& o : obs)
  {
    const auto cc = cameras[o.Camera].centre();
    c += Eigen::Vector3d(cc[0], cc[1], cc[2]);
  }
  c /= static_cast<double>(obs.size());
  double s = 0.0;
  for (const ImageObservation& o : obs)
  {
    const auto cc = cameras[o.Camera].centre();
    s += (Eigen::Vector3d(cc[0], cc[1], cc[2]) - c).norm();
  }
  s = s > 0.0 ? s / static_cast<double>(obs.size()) : 1.0;

  Eigen::MatrixXd a(2 * obs.size(), 4);
  for (std::size_t i = 0; i < obs.size(); ++i)
  {
    const Camera& cam = cameras[obs[i].Camera];
    const auto ab = cam.undistort(obs[i].u, obs[i].v);
    // P' = [R | t] T with T = [s I, c; 0, 1]: rows for the conditioned unknown.
    Eigen::Matrix<double, 3, 4> p;
    for (int r = 0; r < 3; ++r)
    {
      const Eigen::Vector3d row(cam.R[3 * r], cam.R[3 * r + 1], cam.R[3 * r + 2]);
      p.block<1, 3>(r, 0) = s * row.transpose();
      p(r, 3) = row.dot(c) + cam.t[r];
    }
    Eigen::Matrix<double, 2, 4> rows;
    rows.row(0) = ab[0] * p.row(2) - p.row(0);
    rows.row(1) = ab[1] * p.row(2) - p.row(1);
    // Equal weight per view whatever its distance.
    a.row(2 * i) = rows.row(0).normalized();
    a.row(2 * i + 1) = rows.row(1).normalized();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::Vector4d h = svd.matrixV().col(3);
  if (std::abs(h(3)) > 1e-300)
  {
    const Eigen::Vector3d x = c + s * h.head<3>() / h(3);
    point.X = { x(0), x(1), x(2) };
  }
  finish(cameras, obs, point);
  return point;
}

TriangulatedPoint triangulateOpenCv(const std::vector<Camera>& cameras,
  const ImageObservation& first,
  const ImageObservation& second)
{
  const std::vector<ImageObservation> obs{ first, second };
  checkIndices(cameras, obs);
  cv::Mat points[2];
  cv::Mat proj[2];
  for (int i = 0; i < 2; ++i)
  {
    const Camera& cam = cameras[obs[i].Camera];
    const cv::Mat k(3, 3, CV_64F, const_cast<double*>(cam.K.data()));
    cv::Mat d;
    if (!cam.Distortion.empty())
    {
      d = cv::Mat(1,
        static_cast<int>(cam.Distortion.size()),
        CV_64F,
        const_cast<double*>(cam.Distortion.data()));
    }
    const cv::Mat src(1, 1, CV_64FC2, cv::Scalar(obs[i].u, obs[i].v));
    cv::undistortPoints(src,
      points[i],
      k,
      d,
      cv::noArray(),
      k,
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-14));
    points[i] = points[i].reshape(1, 2); // 2x1: u, v
    const auto p = cam.projectionMatrix();
    proj[i] = cv::Mat(3, 4, CV_64F, const_cast<double*>(p.data())).clone();
  }
  cv::Mat h;
  cv::triangulatePoints(proj[0], proj[1], points[0], points[1], h);
  h.convertTo(h, CV_64F);
  TriangulatedPoint point;
  const double w = h.at<double>(3, 0);
  point.X = { h.at<double>(0, 0) / w, h.at<double>(1, 0) / w, h.at<double>(2, 0) / w };
  finish(cameras, obs, point);
  return point;
}

std::vector<MarkerObservations> readObservations(const std::string& path,
  const std::vector<Camera>& cameras)
{
  std::ifstream in(path);
  if (!in)
  {
    throw Error(path, "cannot open the observations");
  }
  std::string line;
  if (!std::getline(in, line))
  {
    throw Error(path, "empty file (expected the header frame,point,camera,u,v)");
  }
  {
    std::string header;
    for (char ch : line)
    {
      if (ch != ' ' && ch != '\t' && ch != '\r')
      {
        header += ch;
      }
    }
    if (header != "frame,point,camera,u,v")
    {
      throw Error(path, "line 1: expected the header frame,point,camera,u,v");
    }
  }
  std::map<std::string, std::size_t> byName;
  for (std::size_t i = 0; i < cameras.size(); ++i)
  {
    byName[cameras[i].Name] = i;
  }
  std::vector<MarkerObservations> out;
  std::map<std::pair<long long, std::string>, std::size_t> index;
  std::size_t number = 1;
  while (std::getline(in, line))
  {
    ++number;
    if (trim(line).empty())
    {
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ','))
    {
      cells.push_back(cell);
    }
    if (cells.size() != 5)
    {
      throw Error(path,
        "line " + std::to_string(number) + ": expected 5 columns, got " +
          std::to_string(cells.size()));
    }
    const double frame = parseNumber(cells[0], path, number, "frame");
    if (frame != std::floor(frame))
    {
      throw Error(path, "line " + std::to_string(number) + ": frame must be an integer");
    }
    const std::string point = trim(cells[1]);
    if (point.empty())
    {
      throw Error(path, "line " + std::to_string(number) + ": empty point name");
    }
    const std::string camName = trim(cells[2]);
    std::size_t cam = 0;
    const auto it = byName.find(camName);
    if (it != byName.end())
    {
      cam = it->second;
    }
    else
    {
      const double c = parseNumber(camName, path, number, "camera");
      if (c < 0 || c != std::floor(c) || c >= static_cast<double>(cameras.size()))
      {
        throw Error(path, "line " + std::to_string(number) + ": unknown camera '" + camName + "'");
      }
      cam = static_cast<std::size_t>(c);
    }
    ImageObservation o;
    o.Camera = cam;
    o.u = parseNumber(cells[3], path, number, "u");
    o.v = parseNumber(cells[4], path, number, "v");
    const auto key = std::make_pair(static_cast<long long>(frame), point);
    auto found = index.find(key);
    if (found == index.end())
    {
      found = index.emplace(key, out.size()).first;
      MarkerObservations m;
      m.Frame = key.first;
      m.Point = point;
      out.push_back(std::move(m));
    }
    for (const ImageObservation& prev : out[found->second].Views)
    {
      if (prev.Camera == cam)
      {
        throw Error(path,
          "line " + std::to_string(number) + ": point '" + point + "' in frame " +
            std::to_string(key.first) + " is seen twice by camera '" + cameras[cam].Name + "'");
      }
    }
    out[found->second].Views.push_back(o);
  }
  return out;
}
} // namespace parallax
