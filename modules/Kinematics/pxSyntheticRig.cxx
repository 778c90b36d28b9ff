// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSyntheticRig.h"

#include <cmath>
#include <random>

namespace parallax
{
std::vector<Camera> makeRingRig(const RingRigOptions& o)
{
  std::vector<Camera> cameras;
  constexpr double Pi = 3.14159265358979323846;
  for (int i = 0; i < o.Cameras; ++i)
  {
    const double phi = 2.0 * Pi * i / o.Cameras;
    const std::array<double, 3> c{ o.Radius * std::cos(phi), o.Radius * std::sin(phi), o.Height };
    // Camera axes in world coordinates: z forward (to the target), x right, y down.
    std::array<double, 3> z{ o.Target[0] - c[0], o.Target[1] - c[1], o.Target[2] - c[2] };
    const double zn = std::sqrt(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
    for (double& v : z)
    {
      v /= zn;
    }
    const std::array<double, 3> up{ 0, 0, 1 };
    std::array<double, 3> x{
      z[1] * up[2] - z[2] * up[1], z[2] * up[0] - z[0] * up[2], z[0] * up[1] - z[1] * up[0]
    };
    const double xn = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    for (double& v : x)
    {
      v /= xn;
    }
    const std::array<double, 3> y{
      z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]
    };
    Camera cam;
    cam.Name = "cam" + std::to_string(i);
    cam.Width = o.Width;
    cam.Height = o.Height_px;
    cam.K = { o.Focal, 0.0, 0.5 * (o.Width - 1), 0.0, o.Focal, 0.5 * (o.Height_px - 1), 0, 0, 1 };
    cam.Distortion = o.Distortion;
    for (int k = 0; k < 3; ++k)
    {
      cam.R[k] = x[k];
      cam.R[3 + k] = y[k];
      cam.R[6 + k] = z[k];
    }
    for (int r = 0; r < 3; ++r)
    {
      cam.t[r] = -(cam.R[3 * r] * c[0] + cam.R[3 * r + 1] * c[1] + cam.R[3 * r + 2] * c[2]);
    }
    cameras.push_back(cam);
  }
  return cameras;
}

std::vector<ImageObservation> observePoint(const std::vector<Camera>& cameras,
  const std::array<double, 3>& X,
  double noiseSigma,
  std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noiseSigma > 0.0 ? noiseSigma : 1.0);
  std::vector<ImageObservation> out;
  for (std::size_t i = 0; i < cameras.size(); ++i)
  {
    const Camera& cam = cameras[i];
    if (!(cam.toCamera(X)[2] > 0.0))
    {
      continue;
    }
    auto uv = cam.project(X);
    if (noiseSigma > 0.0)
    {
      uv[0] += noise(rng);
      uv[1] += noise(rng);
    }
    if (uv[0] < 0 || uv[1] < 0 || (cam.Width > 0 && uv[0] > cam.Width - 1) ||
        (cam.Height > 0 && uv[1] > cam.Height - 1))
    {
      continue;
    }
    out.push_back({ i, uv[0], uv[1] });
  }
  return out;
}

GrayImage renderMarkers(const Camera& camera,
  const std::vector<std::array<double, 3>>& points,
  double sigma)
{
  GrayImage image;
  image.Width = camera.Width;
  image.Height = camera.Height;
  image.Pixels.assign(static_cast<std::size_t>(image.Width) * image.Height, 10.0f);
  const int reach = static_cast<int>(std::ceil(4.0 * sigma));
  for (const auto& X : points)
  {
    if (!(camera.toCamera(X)[2] > 0.0))
    {
      continue;
    }
    const auto uv = camera.project(X);
    const int cu = static_cast<int>(std::lround(uv[0]));
    const int cv = static_cast<int>(std::lround(uv[1]));
    for (int y = cv - reach; y <= cv + reach; ++y)
    {
      for (int x = cu - reach; x <= cu + reach; ++x)
      {
        if (x < 0 || y < 0 || x >= image.Width || y >= image.Height)
        {
          continue;
        }
        const double d2 = (x - uv[0]) * (x - uv[0]) + (y - uv[1]) * (y - uv[1]);
        float& p = image.Pixels[static_cast<std::size_t>(y) * image.Width + x];
        p = std::min(255.0f, p + static_cast<float>(230.0 * std::exp(-0.5 * d2 / (sigma * sigma))));
      }
    }
  }
  return image;
}
} // namespace parallax
