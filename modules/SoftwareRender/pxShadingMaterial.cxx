// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxShadingMaterial.h"

#include "pxScene.h"

namespace parallax
{
PhongReflection::Coefficients ShadingMaterial::coefficients(const Material& look) const
{
  PhongReflection::Coefficients k;
  k.Ka = this->Ambient.value_or(0.0);
  k.Kd = this->Diffuse.value_or(1.0);
  k.Ks = this->Specular.value_or(look.Specular);
  k.N = this->SpecularPower.value_or(look.SpecularPower);
  // As vtkProperty::SetColor (SceneRenderer): the highlight has the object's colour.
  k.SpecularColor = this->SpecularColor.value_or(look.Color);
  return k;
}
} // namespace parallax
