// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxGpuShading.h"

#include <vtkActor.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>

#include <string>

namespace parallax
{
namespace
{
// Up to eight lights, named as VTK names them (vtkOpenGLRenderer::UpdateLightingUniforms sets
// the ones it has; positions only when a light is positional; unset ones stay zero and add
// nothing). Declared the same way in both stages: one uniform.
constexpr int MaxLights = 8;

std::string lightDeclarations()
{
  std::string s;
  for (int i = 0; i < MaxLights; ++i)
  {
    const std::string k = std::to_string(i);
    s += "uniform vec3 lightColor" + k + "; uniform vec3 lightDirectionVC" + k +
         "; uniform vec3 lightPositionVC" + k + "; uniform int lightPositional" + k + ";\n";
  }
  return s;
}

// The Phong reflection model with VTK's lights: diffuse and specular intensities (colours
// weighted by the light colours, not yet by the material) for normal n at position p (VC).
// The highlight is (R.V)^n, or (N.H)^n with H = normalize(L + V) when PX_BLINN is defined.
// Point lights (positional) shine from their position, without attenuation or cone (the
// seed's point light; vtkLight's defaults give the same in VTK's own shaders).
const char* const LightingFunction = R"(
void pxLight(vec3 color, vec3 direction, vec3 position, int positional, vec3 p, vec3 n, vec3 v,
  float power, inout vec3 diffuse, inout vec3 specular)
{
  if (dot(color, color) == 0.0) { return; }
  vec3 l; // the direction the light travels
  if (positional == 1) { l = normalize(p - position); }
  else { l = dot(direction, direction) > 0.0 ? normalize(direction) : vec3(0.0, 0.0, -1.0); }
  float df = max(0.0, dot(n, -l));
  float sf = 0.0;
  if (df > 0.0)
  {
#ifdef PX_BLINN
    float c = dot(n, normalize(v - l));
#else
    float c = dot(reflect(l, n), v);
#endif
    sf = c > 0.0 ? pow(c, power) : 0.0;
  }
  diffuse += df * color;
  specular += sf * color;
}
)";

/**
 * pxPhong(): the sum over the eight light slots, one pxLight call per slot (GLSL 1.50 cannot
 * index the separately named uniforms in a loop, so the calls are generated here).
 */
std::string sumOverLights()
{
  std::string s = "void pxPhong(vec3 n, vec3 p, float power, out vec3 diffuse, out vec3 specular)\n"
                  "{\n"
                  "  vec3 v = normalize(-p);\n"
                  "  if (dot(n, v) < 0.0) { n = -n; } // two-sided, as VTK\n"
                  "  diffuse = vec3(0.0);\n"
                  "  specular = vec3(0.0);\n";
  for (int i = 0; i < MaxLights; ++i)
  {
    const std::string k = std::to_string(i);
    s += "  pxLight(lightColor" + k + ", lightDirectionVC" + k + ", lightPositionVC" + k +
         ", lightPositional" + k + ", p, n, v, power, diffuse, specular);\n";
  }
  return s + "}\n";
}

/** Declarations and the lighting functions for one highlight term. */
std::string lightingCode(bool halfVector)
{
  return std::string(halfVector ? "#define PX_BLINN\n" : "") + lightDeclarations() +
         LightingFunction + sumOverLights();
}

// Per-fragment lighting with the normal VTK's Normal::Impl left in normalVCVSOutput (the
// interpolated normal, or the facet normal from derivatives for flat shading).
const char* const PerFragmentLighting =
  "vec3 pxD; vec3 pxS;\n"
  "pxPhong(normalize(normalVCVSOutput), vertexVCVSOutput.xyz / vertexVCVSOutput.w,\n"
  "  specularPower, pxD, pxS);\n"
  "gl_FragData[0] = vec4(ambientColor + pxD * diffuseColor + pxS * specularColor, opacity);\n";

void clearShading(vtkShaderProperty* sp)
{
  sp->ClearVertexShaderReplacement("//VTK::Light::Dec", true);
  sp->ClearVertexShaderReplacement("//VTK::Light::Impl", true);
  sp->ClearFragmentShaderReplacement("//VTK::Light::Dec", true);
  sp->ClearFragmentShaderReplacement("//VTK::Light::Impl", true);
}
} // namespace

void applyShadingModel(vtkActor* actor, ShadingModel model, bool halfVector)
{
  vtkShaderProperty* sp = actor->GetShaderProperty();
  clearShading(sp);
  vtkProperty* property = actor->GetProperty();
  // The replacements assume lit triangles with normals: VTK draws edges, wireframes and
  // points with other shader variants, so those keep VTK's per-pixel path.
  if ((model == ShadingModel::Gouraud || model == ShadingModel::Hybrid || halfVector) &&
      (property->GetEdgeVisibility() || property->GetRepresentation() != VTK_SURFACE))
  {
    if (model == ShadingModel::Flat)
    {
      property->SetInterpolationToFlat();
    }
    else
    {
      property->SetInterpolationToPhong();
    }
    return;
  }
  switch (model)
  {
    case ShadingModel::Flat:
    case ShadingModel::Phong:
      if (model == ShadingModel::Flat)
      {
        property->SetInterpolationToFlat();
      }
      else
      {
        property->SetInterpolationToPhong();
      }
      // R.V is VTK's own term; N.H replaces the lighting (same normals, same lights).
      if (halfVector)
      {
        sp->AddFragmentShaderReplacement("//VTK::Light::Dec", true, lightingCode(true), false);
        sp->AddFragmentShaderReplacement("//VTK::Light::Impl", true, PerFragmentLighting, false);
      }
      return;
    case ShadingModel::Gouraud:
    {
      property->SetInterpolationToGouraud();
      // Vertex stage: the whole reflection model per vertex.
      sp->AddVertexShaderReplacement("//VTK::Light::Dec",
        true,
        lightingCode(halfVector) + "uniform float specularPowerUniform;\n" +
          "out vec3 pxDiffuseVSOutput;\nout vec3 pxSpecularVSOutput;\n",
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
      sp->AddFragmentShaderReplacement("//VTK::Light::Dec", true, lightingCode(halfVector), false);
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
