// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxShadingModel.h"

namespace parallax
{
const char* shadingModelName(ShadingModel m)
{
  switch (m)
  {
    case ShadingModel::Flat:
      return "flat";
    case ShadingModel::Gouraud:
      return "gouraud";
    case ShadingModel::Phong:
      return "phong";
    case ShadingModel::Hybrid:
      return "hybrid";
  }
  return "phong";
}

bool parseShadingModel(const std::string& text, ShadingModel& out)
{
  for (ShadingModel m :
    { ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::Hybrid })
  {
    if (text == shadingModelName(m))
    {
      out = m;
      return true;
    }
  }
  return false;
}
} // namespace parallax
