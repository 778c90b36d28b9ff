// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxShadingMaterial_h
#define pxShadingMaterial_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxPhongReflection.h"

#include <optional>

namespace parallax
{
struct Material;

/**
 * An object's coefficients for Phong's reflection model (seed III.1), the part of its look
 * that the scene's Material does not hold: ka, kd and the specular colour, plus ks and n when
 * they should differ from Material::Specular and Material::SpecularPower. Unset values fall
 * back to VTK's vtkProperty defaults (ka 0, kd 1) and the Material (ks, n, and the highlight
 * colour: the object's colour, as vtkProperty::SetColor sets it in every OpenGL view).
 */
struct PARALLAXSOFTWARERENDER_EXPORT ShadingMaterial
{
  std::optional<double> Ambient;       // ka in [0, 1]
  std::optional<double> Diffuse;       // kd in [0, 1]
  std::optional<double> Specular;      // ks in [0, 1]
  std::optional<double> SpecularPower; // n in [0, 128]
  /**
   * Colour of the highlight. Unset: the object's colour (Material::Color), what VTK's
   * vtkProperty::SetColor gives the OpenGL view, so both paths agree without a section; set
   * it to white for the seed's highlight in the light's colour (plastics, III.1).
   */
  std::optional<Color3> SpecularColor;

  /** The coefficients for look (ks and n from it unless set here). */
  PhongReflection::Coefficients coefficients(const Material& look) const;
  bool empty() const
  {
    return !Ambient && !Diffuse && !Specular && !SpecularPower && !SpecularColor;
  }
  bool operator==(const ShadingMaterial& o) const
  {
    return Ambient == o.Ambient && Diffuse == o.Diffuse && Specular == o.Specular &&
           SpecularPower == o.SpecularPower && SpecularColor == o.SpecularColor;
  }
  bool operator!=(const ShadingMaterial& o) const { return !(*this == o); }
};
} // namespace parallax

#endif
