// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxGpuShading.h"

#include <vtkActor.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>

namespace parallax
{
namespace
{
// Up to eight directional lights, named as VTK names them (the renderer sets the ones it has;
// unset ones stay zero and add nothing). Declared the same way in both stages: one uniform.
const char* const LightDeclarations = R"(
uniform vec3 lightColor0; uniform vec3 lightDirectionVC0;
uniform vec3 lightColor1; uniform vec3 lightDirectionVC1;
uniform vec3 lightColor2; uniform vec3 lightDirectionVC2;
uniform vec3 lightColor3; uniform vec3 lightDirectionVC3;
uniform vec3 lightColor4; uniform vec3 lightDirectionVC4;
uniform vec3 lightColor5; uniform vec3 lightDirectionVC5;
uniform vec3 lightColor6; uniform vec3 lightDirectionVC6;
uniform vec3 lightColor7; uniform vec3 lightDirectionVC7;
)";

// The Phong reflection model with VTK's lights: diffuse and specular intensities (colours
// weighted by the light colours, not yet by the material) for normal n at position p (VC).
const char* const LightingFunction = R"(
void pxLight(vec3 color, vec3 direction, vec3 n, vec3 v, float power, inout vec3 diffuse,
  inout vec3 specular)
{
  if (dot(color, color) == 0.0) { return; }
  vec3 l = dot(direction, direction) > 0.0 ? normalize(direction) : vec3(0.0, 0.0, -1.0);
  float df = max(0.0, dot(n, -l));
  float sf = df > 0.0 ? pow(max(0.0, dot(reflect(l, n), v)), power) : 0.0;
  diffuse += df * color;
  specular += sf * color;
}
void pxPhong(vec3 n, vec3 p, float power, out vec3 diffuse, out vec3 specular)
{
  vec3 v = normalize(-p);
  if (dot(n, v) < 0.0) { n = -n; } // two-sided, as VTK
  diffuse = vec3(0.0);
  specular = vec3(0.0);
  pxLight(lightColor0, lightDirectionVC0, n, v, power, diffuse, specular);
  pxLight(lightColor1, lightDirectionVC1, n, v, power, diffuse, specular);
  pxLight(lightColor2, lightDirectionVC2, n, v, power, diffuse, specular);
  pxLight(lightColor3, lightDirectionVC3, n, v, power, diffuse, specular);
  pxLight(lightColor4, lightDirectionVC4, n, v, power, diffuse, specular);
  pxLight(lightColor5, lightDirectionVC5, n, v, power, diffuse, specular);
  pxLight(lightColor6, lightDirectionVC6, n, v, power, diffuse, specular);
  pxLight(lightColor7, lightDirectionVC7, n, v, power, diffuse, specular);
}
)";

void clearShading(vtkShaderProperty* sp)
{
  sp->ClearVertexShaderReplacement("//VTK::Light::Dec", true);
  sp->ClearVertexShaderReplacement("//VTK::Light::Impl", true);
  sp->ClearFragmentShaderReplacement("//VTK::Light::Dec", true);
  sp->ClearFragmentShaderReplacement("//VTK::Light::Impl", true);
}
} // namespace

void applyShadingModel(vtkActor* actor, ShadingModel model)
{
  vtkShaderProperty* sp = actor->GetShaderProperty();
  clearShading(sp);
  vtkProperty* property = actor->GetProperty();
  // The replacements assume lit triangles with normals: VTK draws edges, wireframes and
  // points with other shader variants, so those keep VTK's per-pixel path.
  if ((model == ShadingModel::Gouraud || model == ShadingModel::Hybrid) &&
      (property->GetEdgeVisibility() || property->GetRepresentation() != VTK_SURFACE))
  {
    property->SetInterpolationToPhong();
    return;
  }
  switch (model)
  {
    case ShadingModel::Flat:
      property->SetInterpolationToFlat();
      return;
    case ShadingModel::Phong:
      property->SetInterpolationToPhong();
      return;
    case ShadingModel::Gouraud:
    {
      property->SetInterpolationToGouraud();
      // Vertex stage: the whole reflection model per vertex.
      sp->AddVertexShaderReplacement("//VTK::Light::Dec",
        true,
        std::string(LightDeclarations) + "uniform float specularPowerUniform;\n" +
          LightingFunction + "out vec3 pxDiffuseVSOutput;\nout vec3 pxSpecularVSOutput;\n",
        false);
      sp->AddVertexShaderReplacement("//VTK::Light::Impl",
        true,
        "pxPhong(normalize(normalVCVSOutput), vertexVCVSOutput.xyz / vertexVCVSOutput.w,\n"
        "  specularPowerUniform, pxDiffuseVSOutput, pxSpecularVSOutput);\n",
        false);
      // Fragment stage: interpolated intensities only.
      sp->AddFragmentShaderReplacement("//VTK::Light::Dec",
        true,
        "in vec3 pxDiffuseVSOutput;\nin vec3 pxSpecularVSOutput;\n",
        false);
      sp->AddFragmentShaderReplacement("//VTK::Light::Impl",
        true,
        "gl_FragData[0] = vec4(ambientColor + pxDiffuseVSOutput * diffuseColor +\n"
        "  pxSpecularVSOutput * specularColor, opacity);\n",
        false);
      return;
    }
    case ShadingModel::Hybrid:
    {
      property->SetInterpolationToPhong();
      sp->AddFragmentShaderReplacement(
        "//VTK::Light::Dec", true, std::string(LightDeclarations) + LightingFunction, false);
      // Even columns: the interpolated normal. Odd columns: the mean of the intensities at
      // the neighbours x-1 and x+1, whose normals the screen-space derivative gives.
      sp->AddFragmentShaderReplacement("//VTK::Light::Impl",
        true,
        "vec3 pxN = normalize(normalVCVSOutput);\n"
        "vec3 pxP = vertexVCVSOutput.xyz / vertexVCVSOutput.w;\n"
        "vec3 pxDn = dFdx(normalVCVSOutput);\n"
        "vec3 pxDp = dFdx(pxP);\n"
        "vec3 pxD; vec3 pxS;\n"
        "if (mod(floor(gl_FragCoord.x), 2.0) < 0.5)\n"
        "{\n"
        "  pxPhong(pxN, pxP, specularPower, pxD, pxS);\n"
        "}\n"
        "else\n"
        "{\n"
        "  vec3 d0; vec3 s0; vec3 d1; vec3 s1;\n"
        "  pxPhong(normalize(normalVCVSOutput - pxDn), pxP - pxDp, specularPower, d0, s0);\n"
        "  pxPhong(normalize(normalVCVSOutput + pxDn), pxP + pxDp, specularPower, d1, s1);\n"
        "  pxD = 0.5 * (d0 + d1); pxS = 0.5 * (s0 + s1);\n"
        "}\n"
        "gl_FragData[0] = vec4(ambientColor + pxD * diffuseColor + pxS * specularColor,\n"
        "  opacity);\n",
        false);
      return;
    }
  }
}
} // namespace parallax
