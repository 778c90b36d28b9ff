// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPhongReflection_h
#define pxPhongReflection_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxSoftwareLight.h"
#include "pxTransform.h"

#include <array>
#include <vector>

namespace parallax
{
using Color3 = std::array<double, 3>;

/**
 * Stage 7a: Phong's local reflection model (seed III.1), evaluated in view coordinates:
 *
 *   I = Ia ka C + sum_i Ii ( kd C max(0, L_i . N) + ks Cs max(0, R_i . V)^n )
 *
 * with C the surface colour, Cs the specular colour (white for the seed's highlight in the
 * light's colour; ShadingMaterial defaults it to C, as VTK), Ii = light colour x intensity, R_i = 2
 * (N . L_i) N - L_i the mirrored light vector and V the unit vector towards the viewer. The
 * specular term is left out where L . N <= 0 (no highlight on the unlit side).
 *
 * Options follow the seed's simplifications: Highlight::HalfVector replaces R . V by N . H
 * with H the unit vector along L + V (the seed writes H = (L + V) / 2, which is unit only
 * when L = V; we normalise) -- Blinn's model; localViewer = false puts the viewer at infinity,
 * V = (0, 0, 1), so that with directional lights I depends on N alone. The result is not
 * clamped; the caller clamps to [0, 1] where it stores a colour.
 */
class PARALLAXSOFTWARERENDER_EXPORT PhongReflection
{
public:
  enum class Highlight
  {
    ReflectionVector, // (R . V)^n, Phong (what VTK's OpenGL shaders use)
    HalfVector        // (N . H)^n, Blinn
  };
  /** Reflection coefficients of a surface. */
  struct Coefficients
  {
    double Ka = 0.0; // ambient
    double Kd = 1.0; // diffuse
    double Ks = 0.0; // specular
    double N = 1.0;  // specular exponent ("Rauigkeit"; mirror: n -> infinity)
    Color3 SpecularColor{ 1, 1, 1 };
  };

  PhongReflection() = default;
  /**
   * lights: camera lights are taken as given (view coordinates), world lights are carried
   * into view coordinates by view. eye: the viewer in view coordinates (the centre of
   * projection; used when localViewer).
   */
  PhongReflection(const std::vector<SoftwareLight>& lights,
    const Transform& view,
    const Color3& ambientLight,
    Highlight highlight,
    bool localViewer,
    const Vec3& eye = { 0, 0, 0 });

  /** position and unit normal in view coordinates. */
  Color3 shade(const Vec3& position,
    const Vec3& normal,
    const Coefficients& k,
    const Color3& color) const;

  Highlight highlight() const { return this->Mode; }

private:
  struct ViewLight
  {
    bool Directional;
    Vec3 Vector; // unit direction towards the light, or its position
    Color3 Radiance;
  };
  std::vector<ViewLight> Lights;
  Color3 Ambient{ 1, 1, 1 };
  Highlight Mode = Highlight::ReflectionVector;
  bool LocalViewer = true;
  Vec3 Eye{ 0, 0, 0 };
};
} // namespace parallax

#endif
