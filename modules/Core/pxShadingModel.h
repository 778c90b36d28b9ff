// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxShadingModel_h
#define pxShadingModel_h

#include "ParallaxCoreModule.h"

#include <string>

namespace parallax
{
/**
 * How the reflection model is applied to a polygon (seed III.2), shared by the software
 * pipeline (modules/SoftwareRender) and the GPU path (modules/Rendering/pxGpuShading.h).
 */
enum class ShadingModel
{
  Flat,    // one colour per polygon, from its face normal N_p (III.2.1)
  Gouraud, // lighting at the corners, colours interpolated (III.2.2)
  Phong,   // normals interpolated, lighting at every pixel (III.2.3)
  Hybrid   // the seed's speed-up: Phong at every 2nd pixel of a span, colours in between
};
PARALLAXCORE_EXPORT const char* shadingModelName(ShadingModel m);
/** "flat", "gouraud", "phong", "hybrid"; false if unknown. */
PARALLAXCORE_EXPORT bool parseShadingModel(const std::string& text, ShadingModel& out);
} // namespace parallax

#endif
