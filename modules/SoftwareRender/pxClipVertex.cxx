// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxClipVertex.h"

namespace parallax
{
ClipVertex ClipVertex::lerp(const ClipVertex& a, const ClipVertex& b, double t)
{
  ClipVertex r;
  for (int i = 0; i < 4; ++i)
  {
    r.Clip[i] = a.Clip[i] + t * (b.Clip[i] - a.Clip[i]);
  }
  for (int i = 0; i < 3; ++i)
  {
    r.Position[i] = a.Position[i] + t * (b.Position[i] - a.Position[i]);
    r.Normal[i] = a.Normal[i] + t * (b.Normal[i] - a.Normal[i]);
    r.Color[i] = a.Color[i] + t * (b.Color[i] - a.Color[i]);
  }
  return r;
}
} // namespace parallax
