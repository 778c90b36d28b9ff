// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCamera.h"

#include "pxAtomicFile.h"
#include "pxError.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <filesystem>

namespace parallax
{
namespace
{
/** OpenCV's own description of the failure, on one line. */
std::string reason(const cv::Exception& e)
{
  std::string text = e.err.empty() ? e.msg : e.err;
  for (char& c : text)
  {
    c = (c == '\n' || c == '\r') ? ' ' : c;
  }
  while (!text.empty() && text.back() == ' ')
  {
    text.pop_back();
  }
  return text;
}

std::array<double, 2> distort(const std::vector<double>& d, double a, double b)
{
  if (d.empty())
  {
    return { a, b };
  }
  const auto k = [&d](std::size_t i) { return i < d.size() ? d[i] : 0.0; };
  const double r2 = a * a + b * b;
  const double r4 = r2 * r2;
  const double r6 = r4 * r2;
  const double radial =
    (1.0 + k(0) * r2 + k(1) * r4 + k(4) * r6) / (1.0 + k(5) * r2 + k(6) * r4 + k(7) * r6);
  const double p1 = k(2);
  const double p2 = k(3);
  return { a * radial + 2.0 * p1 * a * b + p2 * (r2 + 2.0 * a * a),
    b * radial + p1 * (r2 + 2.0 * b * b) + 2.0 * p2 * a * b };
}

cv::Mat readMatrix(const cv::FileNode& node,
  const char* key,
  const std::string& subject,
  const std::string& where,
  bool required)
{
  cv::Mat m;
  const cv::FileNode n = node[key];
  if (n.empty())
  {
    if (required)
    {
      throw Error(subject, where + ": missing '" + key + "'");
    }
    return m;
  }
  try
  {
    n >> m;
  }
  catch (const cv::Exception& e)
  {
    throw Error(subject, where + "." + key + ": not a matrix (" + reason(e) + ")");
  }
  if (m.empty() && required)
  {
    throw Error(subject, where + "." + key + ": empty matrix");
  }
  m.convertTo(m, CV_64F);
  return m;
}

Camera readOne(const cv::FileNode& node,
  const std::string& subject,
  const std::string& where,
  bool needPose,
  std::size_t index)
{
  Camera cam;
  const cv::FileNode name = node["name"];
  cam.Name = name.isString() ? static_cast<std::string>(name) : "cam" + std::to_string(index);
  cam.Width = node["image_width"].empty() ? 0 : static_cast<int>(node["image_width"]);
  cam.Height = node["image_height"].empty() ? 0 : static_cast<int>(node["image_height"]);
  const cv::Mat k = readMatrix(node, "camera_matrix", subject, where, true);
  if (k.rows != 3 || k.cols != 3)
  {
    throw Error(subject, where + ".camera_matrix: expected 3x3");
  }
  for (int i = 0; i < 9; ++i)
  {
    cam.K[i] = k.at<double>(i / 3, i % 3);
  }
  const cv::Mat d = readMatrix(node, "distortion_coefficients", subject, where, false);
  if (!d.empty())
  {
    if (d.rows != 1 && d.cols != 1)
    {
      throw Error(subject, where + ".distortion_coefficients: expected a row or column");
    }
    for (int i = 0; i < static_cast<int>(d.total()); ++i)
    {
      cam.Distortion.push_back(d.at<double>(i));
    }
  }
  const cv::Mat r = readMatrix(node, "rotation", subject, where, false);
  const cv::Mat rvec = readMatrix(node, "rvec", subject, where, false);
  cv::Mat rot = cv::Mat::eye(3, 3, CV_64F);
  if (!r.empty())
  {
    if (r.rows != 3 || r.cols != 3)
    {
      throw Error(subject, where + ".rotation: expected 3x3");
    }
    rot = r;
  }
  else if (!rvec.empty())
  {
    if (rvec.total() != 3)
    {
      throw Error(subject, where + ".rvec: expected 3 numbers");
    }
    cv::Rodrigues(rvec.reshape(1, 3), rot);
  }
  else if (needPose)
  {
    throw Error(subject, where + ": missing 'rotation' (3x3) or 'rvec' (3x1)");
  }
  for (int i = 0; i < 9; ++i)
  {
    cam.R[i] = rot.at<double>(i / 3, i % 3);
  }
  const cv::Mat t = readMatrix(node, "translation", subject, where, needPose);
  if (!t.empty())
  {
    if (t.total() != 3)
    {
      throw Error(subject, where + ".translation: expected 3 numbers");
    }
    for (int i = 0; i < 3; ++i)
    {
      cam.t[i] = t.at<double>(i);
    }
  }
  cam.validate(subject + ": " + where);
  return cam;
}
} // namespace

std::array<double, 3> Camera::centre() const
{
  std::array<double, 3> c;
  for (int i = 0; i < 3; ++i)
  {
    c[i] = -(this->R[i] * this->t[0] + this->R[3 + i] * this->t[1] + this->R[6 + i] * this->t[2]);
  }
  return c;
}

std::array<double, 3> Camera::toCamera(const std::array<double, 3>& X) const
{
  std::array<double, 3> c;
  for (int i = 0; i < 3; ++i)
  {
    c[i] =
      this->R[3 * i] * X[0] + this->R[3 * i + 1] * X[1] + this->R[3 * i + 2] * X[2] + this->t[i];
  }
  return c;
}

std::array<double, 2> Camera::project(const std::array<double, 3>& X) const
{
  const auto c = this->toCamera(X);
  const auto d = distort(this->Distortion, c[0] / c[2], c[1] / c[2]);
  return { this->K[0] * d[0] + this->K[1] * d[1] + this->K[2], this->K[4] * d[1] + this->K[5] };
}

std::array<double, 2> Camera::undistort(double u, double v) const
{
  // Normalised distorted coordinates (K is upper triangular).
  const double bd = (v - this->K[5]) / this->K[4];
  const double ad = (u - this->K[2] - this->K[1] * bd) / this->K[0];
  if (this->Distortion.empty())
  {
    return { ad, bd };
  }
  // Newton's method on distort(a, b) = (ad, bd) with a numerical Jacobian, from the
  // distorted point; converges in a few steps for real lenses.
  double a = ad;
  double b = bd;
  for (int iter = 0; iter < 30; ++iter)
  {
    const auto f = distort(this->Distortion, a, b);
    const double ex = f[0] - ad;
    const double ey = f[1] - bd;
    if (std::abs(ex) + std::abs(ey) < 1e-15)
    {
      break;
    }
    const double h = 1e-7;
    const auto fa = distort(this->Distortion, a + h, b);
    const auto fb = distort(this->Distortion, a, b + h);
    const double j00 = (fa[0] - f[0]) / h;
    const double j10 = (fa[1] - f[1]) / h;
    const double j01 = (fb[0] - f[0]) / h;
    const double j11 = (fb[1] - f[1]) / h;
    const double det = j00 * j11 - j01 * j10;
    if (!(std::abs(det) > 1e-12))
    {
      break;
    }
    a -= (j11 * ex - j01 * ey) / det;
    b -= (-j10 * ex + j00 * ey) / det;
  }
  return { a, b };
}

std::array<double, 12> Camera::projectionMatrix() const
{
  std::array<double, 12> p{};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      double s = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        s += this->K[3 * i + k] * (j < 3 ? this->R[3 * k + j] : this->t[k]);
      }
      p[4 * i + j] = s;
    }
  }
  return p;
}

void Camera::validate(const std::string& subject) const
{
  for (double v : this->K)
  {
    if (!std::isfinite(v))
    {
      throw Error(subject, "camera '" + this->Name + "': camera matrix has non-finite entries");
    }
  }
  if (!(this->K[0] > 0.0) || !(this->K[4] > 0.0) || this->K[3] != 0.0 || this->K[6] != 0.0 ||
      this->K[7] != 0.0 || this->K[8] != 1.0)
  {
    throw Error(subject,
      "camera '" + this->Name +
        "': camera matrix must be [fx s cx; 0 fy cy; 0 0 1] with fx, fy > 0");
  }
  const std::size_t n = this->Distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8)
  {
    throw Error(subject,
      "camera '" + this->Name +
        "': expected 0, 4, 5 or 8 distortion "
        "coefficients (k1 k2 p1 p2 [k3 [k4 k5 k6]]), got " +
        std::to_string(n));
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double s = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        s += this->R[3 * k + i] * this->R[3 * k + j];
      }
      if (!(std::abs(s - (i == j ? 1.0 : 0.0)) < 1e-6))
      {
        throw Error(subject, "camera '" + this->Name + "': rotation is not orthonormal");
      }
    }
  }
  for (double v : this->t)
  {
    if (!std::isfinite(v))
    {
      throw Error(subject, "camera '" + this->Name + "': translation has non-finite entries");
    }
  }
}

std::vector<Camera> readCameras(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    throw Error(path, "no such file");
  }
  if (std::filesystem::file_size(path, ec) == 0)
  {
    throw Error(path, "empty file (expected OpenCV FileStorage YAML, JSON or XML)");
  }
  cv::FileStorage fs;
  try
  {
    if (!fs.open(path, cv::FileStorage::READ))
    {
      throw Error(path, "not an OpenCV FileStorage file (YAML, JSON or XML)");
    }
  }
  catch (const cv::Exception& e)
  {
    throw Error(path, "cannot parse camera file: " + reason(e));
  }
  std::vector<Camera> cameras;
  try
  {
    const cv::FileNode list = fs["cameras"];
    if (!list.empty())
    {
      if (!list.isSeq())
      {
        throw Error(path, "'cameras' must be a sequence");
      }
      for (std::size_t i = 0; i < list.size(); ++i)
      {
        cameras.push_back(
          readOne(list[static_cast<int>(i)], path, "cameras[" + std::to_string(i) + "]", true, i));
      }
    }
    else if (!fs["camera_matrix"].empty())
    {
      cameras.push_back(readOne(fs.root(), path, "camera", false, 0));
    }
    else
    {
      throw Error(path, "no 'cameras' sequence and no top-level 'camera_matrix'");
    }
  }
  catch (const cv::Exception& e)
  {
    throw Error(path, "cannot parse camera file: " + reason(e));
  }
  if (cameras.empty())
  {
    throw Error(path, "the file lists no cameras");
  }
  return cameras;
}

void writeCameras(const std::string& path, const std::vector<Camera>& cameras)
{
  const std::string ext = std::filesystem::path(path).extension().string();
  int format = cv::FileStorage::FORMAT_YAML;
  if (ext == ".json")
  {
    format = cv::FileStorage::FORMAT_JSON;
  }
  else if (ext == ".xml")
  {
    format = cv::FileStorage::FORMAT_XML;
  }
  cv::FileStorage fs(".", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | format);
  fs << "cameras"
     << "[";
  for (const Camera& cam : cameras)
  {
    fs << "{";
    fs << "name" << cam.Name;
    fs << "image_width" << cam.Width << "image_height" << cam.Height;
    fs << "camera_matrix" << cv::Mat(3, 3, CV_64F, const_cast<double*>(cam.K.data()));
    if (!cam.Distortion.empty())
    {
      fs << "distortion_coefficients"
         << cv::Mat(1,
              static_cast<int>(cam.Distortion.size()),
              CV_64F,
              const_cast<double*>(cam.Distortion.data()));
    }
    fs << "rotation" << cv::Mat(3, 3, CV_64F, const_cast<double*>(cam.R.data()));
    fs << "translation" << cv::Mat(3, 1, CV_64F, const_cast<double*>(cam.t.data()));
    fs << "}";
  }
  fs << "]";
  writeTextAtomically(path, fs.releaseAndGetString());
}
} // namespace parallax
