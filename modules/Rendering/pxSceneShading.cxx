// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSceneShading.h"

#include "pxGpuShading.h"
#include "pxScene.h"
#include "pxSceneRenderer.h"
#include "pxShadingSettings.h"

#include <vtkActor.h>
#include <vtkLight.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace parallax
{
void applyLights(vtkRenderer* renderer, const std::vector<SoftwareLight>& lights)
{
  if (lights.empty())
  {
    return;
  }
  renderer->RemoveAllLights();
  renderer->AutomaticLightCreationOff();
  for (const SoftwareLight& l : lights)
  {
    vtkNew<vtkLight> light;
    const Vec3& v = l.Vector;
    if (l.Kind == SoftwareLight::Type::Directional)
    {
      // Towards the light: from the focal point to the position. Camera lights live in the
      // camera's frame (+z towards the viewer), as SoftwareLight's Frame::Camera.
      if (l.Space == SoftwareLight::Frame::Camera)
      {
        light->SetLightTypeToCameraLight();
      }
      else
      {
        light->SetLightTypeToSceneLight();
      }
      light->SetPositional(false);
      light->SetPosition(v[0], v[1], v[2]);
      light->SetFocalPoint(0, 0, 0);
    }
    else
    {
      light->SetLightTypeToSceneLight();
      light->SetPositional(true);
      light->SetPosition(v[0], v[1], v[2]);
      light->SetFocalPoint(v[0], v[1], v[2] - 1.0);
      // The seed's point light: no spot cone, no attenuation.
      light->SetConeAngle(180.0);
      light->SetAttenuationValues(1.0, 0.0, 0.0);
    }
    light->SetColor(l.Color[0], l.Color[1], l.Color[2]);
    light->SetIntensity(l.Intensity);
    renderer->AddLight(light);
  }
}

void applyClipPlanes(vtkActor* actor, const std::vector<ClipPlane>& planes)
{
  vtkMapper* mapper = actor->GetMapper();
  if (!mapper)
  {
    return;
  }
  mapper->RemoveAllClippingPlanes();
  for (const ClipPlane& p : planes)
  {
    if (!p.Enabled)
    {
      continue;
    }
    // vtkPlane keeps the side its normal points to: n . (x - origin) >= 0.
    vtkNew<vtkPlane> plane;
    const Vec3 o = p.origin();
    plane->SetOrigin(o[0], o[1], o[2]);
    plane->SetNormal(p.Normal[0], p.Normal[1], p.Normal[2]);
    mapper->AddClippingPlane(plane);
  }
}

void applyReflection(vtkActor* actor,
  double ka,
  double kd,
  double ks,
  double n,
  const std::array<double, 3>& specularColor)
{
  vtkProperty* p = actor->GetProperty();
  p->SetAmbient(ka);
  p->SetDiffuse(kd);
  p->SetSpecular(ks);
  p->SetSpecularPower(n);
  p->SetSpecularColor(specularColor[0], specularColor[1], specularColor[2]);
}

void applySceneShading(vtkRenderer* renderer,
  const SceneRenderer& staged,
  const Scene& scene,
  const ShadingSettings& settings,
  ShadingModel model)
{
  applyLights(renderer, settings.Lights);
  const bool halfVector = settings.highlight() == PhongReflection::Highlight::HalfVector;
  for (NodeId id : scene.depthFirst())
  {
    vtkActor* actor = staged.actor(id);
    if (!actor)
    {
      continue;
    }
    const Node& node = scene.at(id);
    ShadingMaterial look;
    if (const ShadingSettings::Object* o = settings.object(node.Name))
    {
      look = o->Look;
    }
    const PhongReflection::Coefficients k = look.coefficients(node.Look);
    applyReflection(actor, k.Ka, k.Kd, k.Ks, k.N, k.SpecularColor);
    applyClipPlanes(actor, settings.planesFor(node.Name));
    applyShadingModel(actor, model, halfVector);
  }
}
} // namespace parallax
