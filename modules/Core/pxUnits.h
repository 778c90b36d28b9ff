// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxUnits_h
#define pxUnits_h

#include "ParallaxCoreModule.h"

#include <string>

namespace parallax
{
/**
 * Lengths. Parallax works in metres internally (tracking, screens and eye separation are
 * physical quantities); a scene declares the unit its coordinates are written in and is
 * converted at load time where a physical size matters.
 */
enum class LengthUnit
{
  Metre,
  Centimetre,
  Millimetre,
  Inch,
  Foot
};

/** Accepts "m", "cm", "mm", "in", "ft" (and long forms); throws parallax::Error otherwise. */
PARALLAXCORE_EXPORT LengthUnit parseLengthUnit(const std::string& text);
PARALLAXCORE_EXPORT const char* lengthUnitSymbol(LengthUnit unit);
/** How many metres one unit is (1 in = 0.0254 m exactly, 1 ft = 0.3048 m exactly). */
PARALLAXCORE_EXPORT double metresPerUnit(LengthUnit unit);
PARALLAXCORE_EXPORT double convertLength(double value, LengthUnit from, LengthUnit to);
} // namespace parallax

#endif
