// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxUnits.h"

#include "pxError.h"

namespace parallax
{
LengthUnit parseLengthUnit(const std::string& text)
{
  if (text == "m" || text == "metre" || text == "meter" || text == "metres" || text == "meters")
  {
    return LengthUnit::Metre;
  }
  if (text == "cm" || text == "centimetre" || text == "centimeter")
  {
    return LengthUnit::Centimetre;
  }
  if (text == "mm" || text == "millimetre" || text == "millimeter")
  {
    return LengthUnit::Millimetre;
  }
  if (text == "in" || text == "inch")
  {
    return LengthUnit::Inch;
  }
  if (text == "ft" || text == "foot" || text == "feet")
  {
    return LengthUnit::Foot;
  }
  throw Error("units", "unknown length unit '" + text + "' (expected m, cm, mm, in or ft)");
}

const char* lengthUnitSymbol(LengthUnit unit)
{
  switch (unit)
  {
    case LengthUnit::Metre:
      return "m";
    case LengthUnit::Centimetre:
      return "cm";
    case LengthUnit::Millimetre:
      return "mm";
    case LengthUnit::Inch:
      return "in";
    case LengthUnit::Foot:
      return "ft";
  }
  return "m";
}

double metresPerUnit(LengthUnit unit)
{
  switch (unit)
  {
    case LengthUnit::Metre:
      return 1.0;
    case LengthUnit::Centimetre:
      return 0.01;
    case LengthUnit::Millimetre:
      return 0.001;
    case LengthUnit::Inch:
      return 0.0254;
    case LengthUnit::Foot:
      return 0.3048;
  }
  return 1.0;
}

double convertLength(double value, LengthUnit from, LengthUnit to)
{
  return value * metresPerUnit(from) / metresPerUnit(to);
}
} // namespace parallax
