// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxBvhFile_h
#define pxBvhFile_h

#include "ParallaxMocapModule.h"
#include "pxMarkerTrial.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace parallax
{
/** One BVH channel. */
enum class BvhChannel
{
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};

/** A joint of the hierarchy (End Sites are joints without channels, EndSite true). */
struct PARALLAXMOCAP_EXPORT BvhJoint
{
  std::string Name;
  /** Index of the parent in BvhFile::Joints, -1 for a root. */
  int Parent = -1;
  std::array<double, 3> Offset{ 0.0, 0.0, 0.0 };
  /** In file order: the rotation order is the channel order. */
  std::vector<BvhChannel> Channels;
  /** Index of the first channel of this joint in a MOTION row. */
  std::size_t FirstChannel = 0;
  bool EndSite = false;
};

/**
 * A BVH file: the hierarchy (parents before children) and the MOTION rows.
 *
 * Forward kinematics: the local transform of a joint is T(Offset + position channels) times
 * the rotations in channel order (R = R_c1 R_c2 R_c3, degrees, column vectors), and the world
 * transform is parent world * local. A joint's position is the translation of its world
 * transform; an End Site's is its parent's world transform applied to its offset.
 */
struct PARALLAXMOCAP_EXPORT BvhFile
{
  std::vector<BvhJoint> Joints;
  std::size_t Frames = 0;
  double FrameTime = 0.0;
  std::size_t ChannelCount = 0;
  /** Frames x ChannelCount values. */
  std::vector<double> Motion;

  /** 4x4 row-major world transforms of every joint in frame (0-based). */
  std::vector<std::array<double, 16>> worldTransforms(std::size_t frame) const;
  /** Joints x 3 world positions in frame. */
  std::vector<double> jointPositions(std::size_t frame) const;
  /** Every joint (End Sites as "<parent>_EndSite") as a marker over all frames. */
  MarkerTrial jointTrial() const;
};

/** Read a BVH file; throws parallax::Error naming the file, the line and the reason. */
PARALLAXMOCAP_EXPORT BvhFile readBvh(const std::string& path);
} // namespace parallax

#endif
