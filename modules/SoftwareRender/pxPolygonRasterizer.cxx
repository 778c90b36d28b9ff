// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPolygonRasterizer.h"

#include "pxBresenhamLine.h"

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace
{
constexpr int MaxAttributes = 10; // position 3, normal 3, colour 3, 1/w

inline Color3 clamp01(const Color3& c)
{
  return { std::clamp(c[0], 0.0, 1.0), std::clamp(c[1], 0.0, 1.0), std::clamp(c[2], 0.0, 1.0) };
}
} // namespace

bool PolygonRasterizer::Rows::owns(int y) const
{
  if (this->Band >= 0 && this->BandRows > 0)
  {
    return y / this->BandRows == this->Band;
  }
  if (this->Parts <= 1)
  {
    return true;
  }
  if (this->BandRows <= 0)
  {
    return y >= this->begin() && y < this->end();
  }
  return (y / this->BandRows) % this->Parts == this->Index;
}

bool PolygonRasterizer::Rows::ownsAny(int first, int last) const
{
  if (this->Band >= 0 && this->BandRows > 0)
  {
    return first <= last && last >= this->begin() && first < this->end();
  }
  if (this->Parts <= 1)
  {
    return last >= first;
  }
  if (this->BandRows <= 0)
  {
    return first < this->end() && last >= this->begin();
  }
  first = std::max(first, 0);
  if (last < first)
  {
    return false;
  }
  const int b0 = first / this->BandRows, b1 = last / this->BandRows;
  if (b1 - b0 + 1 >= this->Parts)
  {
    return true;
  }
  for (int b = b0; b <= b1; ++b)
  {
    if (b % this->Parts == this->Index)
    {
      return true;
    }
  }
  return false;
}

int PolygonRasterizer::Rows::begin() const
{
  if (this->Band >= 0 && this->BandRows > 0)
  {
    return this->Band * this->BandRows;
  }
  if (this->Parts <= 1 || this->BandRows > 0)
  {
    return 0;
  }
  return static_cast<int>(static_cast<long long>(this->Height) * this->Index / this->Parts);
}

int PolygonRasterizer::Rows::end() const
{
  if (this->Band >= 0 && this->BandRows > 0)
  {
    return std::min(this->Height, (this->Band + 1) * this->BandRows);
  }
  if (this->Parts <= 1 || this->BandRows > 0)
  {
    return this->Height;
  }
  return static_cast<int>(static_cast<long long>(this->Height) * (this->Index + 1) / this->Parts);
}

PolygonRasterizer::PolygonRasterizer(FrameBuffer& target, const Rows& rows)
  : Target(target)
  , Part(rows)
  , Scan(target.width(), target.height())
  , Contours(1)
{
  this->Part.Height = target.height();
}

void PolygonRasterizer::setRows(const Rows& rows)
{
  this->Part = rows;
  this->Part.Height = this->Target.height();
}

std::size_t PolygonRasterizer::drawPolygon(const std::vector<ClipVertex>& poly,
  const std::vector<WindowPoint>& win,
  const Style& style)
{
  if (win.size() != poly.size())
  {
    return 0;
  }
  return this->drawPolygon(poly.data(), win.data(), poly.size(), style);
}

std::size_t PolygonRasterizer::drawPolygon(const ClipVertex* poly,
  const WindowPoint* win,
  std::size_t n,
  const Style& style)
{
  if (n < 3)
  {
    return 0;
  }
  // Plane set-up from the corner triple (0, i, i+1) of largest area (all corners of a clipped
  // triangle lie on the same planes; the largest triple is the best conditioned).
  std::size_t bi = 0;
  double best = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const double a = (win[i].X - win[0].X) * (win[i + 1].Y - win[0].Y) -
                     (win[i + 1].X - win[0].X) * (win[i].Y - win[0].Y);
    if (std::abs(a) > best)
    {
      best = std::abs(a);
      bi = i;
    }
  }
  if (!(best > 1e-12))
  {
    return 0;
  }
  const WindowPoint& A = win[0];
  const WindowPoint& B = win[bi];
  const WindowPoint& C = win[bi + 1];
  const double bx = B.X - A.X, by = B.Y - A.Y, cx = C.X - A.X, cy = C.Y - A.Y;
  const double det = bx * cy - cx * by;
  auto gradient = [&](double fa, double fb, double fc, double& gx, double& gy)
  {
    gx = ((fb - fa) * cy - (fc - fa) * by) / det;
    gy = (bx * (fc - fa) - cx * (fb - fa)) / det;
  };

  double dgx, dgy;
  gradient(A.Depth, B.Depth, C.Depth, dgx, dgy);

  const ShadingModel mode = style.Shading;
  const int nA = mode == ShadingModel::Flat ? 0 : (mode == ShadingModel::Gouraud ? 3 : 9);
  const bool persp = style.PerspectiveCorrect && nA > 0;
  double base[MaxAttributes], gx[MaxAttributes], gy[MaxAttributes];
  if (nA > 0)
  {
    const ClipVertex* v[3] = { &poly[0], &poly[bi], &poly[bi + 1] };
    const WindowPoint* w[3] = { &A, &B, &C };
    double f[3][MaxAttributes];
    for (int j = 0; j < 3; ++j)
    {
      const double q = persp ? w[j]->InvW : 1.0;
      if (mode == ShadingModel::Gouraud)
      {
        for (int k = 0; k < 3; ++k)
        {
          f[j][k] = v[j]->Color[k] * q;
        }
      }
      else
      {
        for (int k = 0; k < 3; ++k)
        {
          f[j][k] = v[j]->Position[k] * q;
          f[j][3 + k] = v[j]->Normal[k] * q;
          f[j][6 + k] = v[j]->Color[k] * q;
        }
      }
      f[j][nA] = q;
    }
    for (int k = 0; k <= nA; ++k)
    {
      base[k] = f[0][k];
      gradient(f[0][k], f[1][k], f[2][k], gx[k], gy[k]);
    }
  }

  ScanConverter::Contour& contour = this->Contours[0];
  contour.resize(n);
  double yMin = win[0].Y, yMax = win[0].Y;
  for (std::size_t i = 0; i < n; ++i)
  {
    contour[i] = { win[i].X, win[i].Y };
    yMin = std::min(yMin, win[i].Y);
    yMax = std::max(yMax, win[i].Y);
  }
  const int firstRow = static_cast<int>(std::ceil(yMin - 0.5));
  const int lastRow = static_cast<int>(std::ceil(yMax - 0.5)) - 1;
  if (!this->Part.ownsAny(firstRow, lastRow))
  {
    return 0;
  }

  DepthBuffer& depth = this->Target.depth();
  const bool keepIds = this->Target.keepsIds();
  const bool opaque = style.Opacity >= 1.0;
  const float alpha = static_cast<float>(style.Opacity);
  const double flip = style.FlipNormals ? -1.0 : 1.0;
  const PhongReflection* lighting = style.Lighting;
  std::size_t written = 0;

  this->Scan.convert(this->Contours,
    this->Part.begin(),
    this->Part.end(),
    [&](int y, int x0, int x1)
    {
      if (!this->Part.owns(y))
      {
        return;
      }
      const double ox = x0 + 0.5 - A.X, oy = y + 0.5 - A.Y;
      const double d0 = A.Depth + dgx * ox + dgy * oy;
      double s[MaxAttributes];
      for (int k = 0; k <= nA && nA > 0; ++k)
      {
        s[k] = base[k] + gx[k] * ox + gy[k] * oy;
      }
      // Lighting at the k-th pixel of the span (Phong, Hybrid).
      auto phongAt = [&](int k) -> Color3
      {
        const double inv = persp ? 1.0 / (s[nA] + gx[nA] * k) : 1.0;
        double a[9];
        for (int j = 0; j < 9; ++j)
        {
          a[j] = (s[j] + gx[j] * k) * inv;
        }
        Vec3 nrm{ a[3], a[4], a[5] };
        const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        const double scale = len > 0 ? flip / len : 0.0;
        nrm = { nrm[0] * scale, nrm[1] * scale, nrm[2] * scale };
        return clamp01(lighting->shade({ a[0], a[1], a[2] }, nrm, style.K, { a[6], a[7], a[8] }));
      };
      int cacheIndex[2] = { -1, -1 };
      Color3 cacheColor[2];
      auto cachedPhongAt = [&](int k) -> const Color3&
      {
        const int slot = (k >> 1) & 1;
        if (cacheIndex[slot] != k)
        {
          cacheColor[slot] = phongAt(k);
          cacheIndex[slot] = k;
        }
        return cacheColor[slot];
      };
      for (int x = x0; x < x1; ++x)
      {
        const int k = x - x0;
        const std::uint32_t q = depth.quantize(d0 + dgx * k);
        if (!depth.test(x, y, q))
        {
          continue;
        }
        Color3 c;
        switch (mode)
        {
          case ShadingModel::Flat:
            c = style.FlatColor;
            break;
          case ShadingModel::Gouraud:
          {
            const double inv = persp ? 1.0 / (s[3] + gx[3] * k) : 1.0;
            c = clamp01(
              { (s[0] + gx[0] * k) * inv, (s[1] + gx[1] * k) * inv, (s[2] + gx[2] * k) * inv });
            break;
          }
          case ShadingModel::Phong:
            c = phongAt(k);
            break;
          default:
            // Hybrid: odd pixels inside a span take the mean of their lit neighbours.
            if ((x & 1) && x > x0 && x + 1 < x1)
            {
              const Color3 l = cachedPhongAt(k - 1);
              const Color3& r = cachedPhongAt(k + 1);
              c = { 0.5 * (l[0] + r[0]), 0.5 * (l[1] + r[1]), 0.5 * (l[2] + r[2]) };
            }
            else
            {
              c = cachedPhongAt(k);
            }
            break;
        }
        float* p = this->Target.color(x, y);
        if (opaque)
        {
          depth.store(x, y, q);
          p[0] = static_cast<float>(c[0]);
          p[1] = static_cast<float>(c[1]);
          p[2] = static_cast<float>(c[2]);
          if (keepIds)
          {
            this->Target.id(x, y) = style.Id;
          }
        }
        else
        {
          for (int j = 0; j < 3; ++j)
          {
            p[j] = alpha * static_cast<float>(c[j]) + (1.f - alpha) * p[j];
          }
        }
        ++written;
      }
    });
  return written;
}

bool PolygonRasterizer::writeLinePixel(int x, int y, double d, const Color3& c, double bias)
{
  DepthBuffer& depth = this->Target.depth();
  const std::uint32_t q = depth.quantize(d);
  if (!depth.test(x, y, depth.quantize(d - bias)))
  {
    return false;
  }
  if (depth.test(x, y, q))
  {
    depth.store(x, y, q);
  }
  if (this->Target.keepsIds())
  {
    this->Target.id(x, y) = -2;
  }
  float* p = this->Target.color(x, y);
  p[0] = static_cast<float>(std::clamp(c[0], 0.0, 1.0));
  p[1] = static_cast<float>(std::clamp(c[1], 0.0, 1.0));
  p[2] = static_cast<float>(std::clamp(c[2], 0.0, 1.0));
  return true;
}

std::size_t PolygonRasterizer::drawLine(const WindowPoint& a,
  const WindowPoint& b,
  const Color3& ca,
  const Color3& cb,
  double bias)
{
  const int w = this->Target.width(), h = this->Target.height();
  auto px = [](double v, int size)
  { return std::clamp(static_cast<int>(std::floor(v)), 0, size - 1); };
  const int x0 = px(a.X, w), y0 = px(a.Y, h), x1 = px(b.X, w), y1 = px(b.Y, h);
  if (!this->Part.ownsAny(std::min(y0, y1), std::max(y0, y1)))
  {
    return 0;
  }
  std::size_t written = 0;
  BresenhamLine::walk(x0,
    y0,
    x1,
    y1,
    [&](int x, int y, int step, int steps)
    {
      if (!this->Part.owns(y))
      {
        return;
      }
      const double t = steps > 0 ? static_cast<double>(step) / steps : 0.0;
      const Color3 c{
        ca[0] + t * (cb[0] - ca[0]), ca[1] + t * (cb[1] - ca[1]), ca[2] + t * (cb[2] - ca[2])
      };
      written += this->writeLinePixel(x, y, a.Depth + t * (b.Depth - a.Depth), c, bias) ? 1 : 0;
    });
  return written;
}

std::size_t PolygonRasterizer::drawPoint(const WindowPoint& p,
  const Color3& color,
  int size,
  double bias)
{
  const int w = this->Target.width(), h = this->Target.height();
  size = std::max(size, 1);
  const int cx = static_cast<int>(std::floor(p.X)), cy = static_cast<int>(std::floor(p.Y));
  const int xs = cx - (size - 1) / 2, ys = cy - (size - 1) / 2;
  std::size_t written = 0;
  for (int y = std::max(ys, 0); y < std::min(ys + size, h); ++y)
  {
    if (!this->Part.owns(y))
    {
      continue;
    }
    for (int x = std::max(xs, 0); x < std::min(xs + size, w); ++x)
    {
      written += this->writeLinePixel(x, y, p.Depth, color, bias) ? 1 : 0;
    }
  }
  return written;
}
} // namespace parallax
