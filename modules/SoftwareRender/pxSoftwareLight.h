// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoftwareLight_h
#define pxSoftwareLight_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxTransform.h"

#include <array>
#include <vector>

namespace parallax
{
/**
 * A light for the Phong reflection model (seed III.1): point-like, no intensity
 * distribution, no attenuation. Directional lights sit at infinity (the seed's first
 * simplification); point lights have a position.
 */
struct PARALLAXSOFTWARERENDER_EXPORT SoftwareLight
{
  enum class Type
  {
    Directional,
    Point
  };
  /** Camera: fixed to the viewer (view coordinates, +z towards the viewer). World: scene. */
  enum class Frame
  {
    Camera,
    World
  };
  Type Kind = Type::Directional;
  Frame Space = Frame::Camera;
  /** Directional: the direction TOWARDS the light (need not be unit). Point: its position. */
  Vec3 Vector{ 0, 0, 1 };
  std::array<double, 3> Color{ 1, 1, 1 };
  double Intensity = 1.0;

  /** A light at the eye shining along the line of sight. */
  static SoftwareLight headlight(double intensity = 1.0);
  static SoftwareLight directional(const Vec3& towardsLight,
    Frame space,
    double intensity = 1.0,
    const std::array<double, 3>& color = { 1, 1, 1 });
  static SoftwareLight point(const Vec3& position,
    Frame space,
    double intensity = 1.0,
    const std::array<double, 3>& color = { 1, 1, 1 });
  /** Direction towards a camera light at (elevation, azimuth) degrees, as vtkLight. */
  static Vec3 directionAngle(double elevationDeg, double azimuthDeg);
  /**
   * The five lights of VTK's vtkLightKit with its defaults, which SceneRenderer puts into
   * every OpenGL view: key (elevation 50, azimuth 10, intensity 0.75), fill (-75, -10,
   * 0.75 / 3), two back lights (0, +-110, 0.75 / 3.5) and a headlight (0.75 / 3), all
   * camera lights, coloured by the kit's warmth values (0.6, 0.4, 0.5, 0.5).
   */
  static std::vector<SoftwareLight> lightKit();
};
} // namespace parallax

#endif
