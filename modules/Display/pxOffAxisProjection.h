// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxOffAxisProjection_h
#define pxOffAxisProjection_h

#include "ParallaxDisplayModule.h"

#include "pxTransform.h"

#include <string>

namespace parallax
{
/** A planar, rectangular screen in room (tracker) coordinates, metres, y up. */
struct PARALLAXDISPLAY_EXPORT Screen
{
  std::string Name;
  Vec3 LowerLeft{ -0.26, -0.16, 0.0 };
  Vec3 LowerRight{ 0.26, -0.16, 0.0 };
  Vec3 UpperLeft{ -0.26, 0.16, 0.0 };
  int PixelsX = 1920;
  int PixelsY = 1080;

  Vec3 upperRight() const;
  Vec3 centre() const;
  double width() const;
  double height() const;
  /** Unit vectors: right (vr), up (vu) and normal towards the viewer (vn = vr x vu). */
  Vec3 right() const;
  Vec3 up() const;
  Vec3 normal() const;
  /** Room -> screen frame: origin at the centre, axes vr, vu, vn (a rigid transform). */
  Transform roomToScreen() const;
  /** Room -> a frame with the screen's axes vr, vu, vn and its origin at `origin`. */
  Transform frameAt(const Vec3& origin) const;
  /** Signed distance of a room point from the screen plane (positive on the viewer side). */
  double distance(const Vec3& p) const;
};

/** OpenGL-style frustum extents on the near plane, in eye coordinates. */
struct PARALLAXDISPLAY_EXPORT Frustum
{
  double Left = 0, Right = 0, Bottom = 0, Top = 0, Near = 0, Far = 0;
};

/**
 * One eye's matrices for one screen. View maps room coordinates to the eye's coordinates
 * (eye at the origin, looking along -z perpendicular to the screen, y along the screen's
 * up); Projection (column vectors, OpenGL clip space, near plane at z_ndc = -1) maps eye
 * coordinates to clip space; Projection * View maps a room point to clip space.
 */
struct PARALLAXDISPLAY_EXPORT EyeProjection
{
  Transform View;
  Transform Projection;
  Frustum Extents;

  Transform viewProjection() const { return this->Projection * this->View; }
  /** Normalised device coordinates of a room point (after the division by w). */
  Vec3 ndc(const Vec3& roomPoint) const;
};

/**
 * Viewer-centred (off-axis) projection from physical screen corners and an eye position.
 * nearDistance and farDistance are distances from the eye along the screen normal.
 * The eye must be in front of the screen (distance > 0); otherwise parallax::Error.
 */
class PARALLAXDISPLAY_EXPORT OffAxisProjection
{
public:
  /** Kooima, "Generalized Perspective Projection" (2008). */
  static EyeProjection kooima(const Screen& screen,
    const Vec3& eye,
    double nearDistance,
    double farDistance);

  /**
   * The seed's construction (II.6.4), built as its six matrices in the seed's ROW-vector
   * convention (P' = P . M) and multiplied: 1 shear so the eye lies over the window centre,
   * 2 translate the eye to the origin, 3 scale the window to width and height 2,
   * 4 perspective scaling by z (pyramid to cuboid), 5 scale z to length 2, 6 translate z
   * so the volume is symmetric about 0. It works in a frame whose z axis is the screen
   * normal; windowCentre is the window centre in that frame's xy plane, so a frame with its
   * origin elsewhere (e.g. the lower-left corner) exercises the general, off-centre case
   * that the printed product does not cover. Returns the product as a seed (row-vector)
   * matrix in that frame.
   */
  static std::array<double, 16> sixStepSeedMatrix(const Vec3& eyeInFrame,
    double windowWidth,
    double windowHeight,
    double windowCentreX,
    double windowCentreY,
    double nearZ,
    double farZ);

  /** The six matrices themselves, in order, each in the seed's row-vector form. */
  static std::array<std::array<double, 16>, 6> sixSteps(const Vec3& eyeInFrame,
    double windowWidth,
    double windowHeight,
    double windowCentreX,
    double windowCentreY,
    double nearZ,
    double farZ);

  /**
   * The same projection as kooima(), computed through sixStepSeedMatrix() in the screen's
   * frame with its origin at `frameOrigin` (a point of the screen plane, room coordinates).
   * Returns Projection * View (room to clip space) in column-vector form.
   */
  static Transform sixStep(const Screen& screen,
    const Vec3& eye,
    double nearDistance,
    double farDistance,
    const Vec3& frameOrigin);

  /**
   * The seed's "very simple" central projection (II.5): projection centre at the origin,
   * screen at distance d along +z, x_s = x d / z. Row-vector form T_proj.
   */
  static std::array<double, 16> simpleCentralSeedMatrix(double d);
};
} // namespace parallax

#endif
