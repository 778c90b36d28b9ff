// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSegmentDefinition_h
#define pxSegmentDefinition_h

#include "ParallaxKinematicsModule.h"

#include <string>
#include <vector>

namespace parallax
{
/** A joint between two segments whose relative rotation is reported as Cardan angles. */
struct JointDefinition
{
  std::string Name;
  /** Segment names; the angles describe R_proximal^T R_distal. */
  std::string Proximal;
  std::string Distal;
  /** Axis order of the Cardan sequence, e.g. "XYZ" (see pxCardanAngles.h). */
  std::string Sequence = "XYZ";
};

/** One rigid body: the markers that move with it and their weights in the fit. */
struct SegmentDefinition
{
  std::string Name;
  std::vector<std::string> Markers;
  /** One non-negative weight per marker (all 1 when the file gives none). */
  std::vector<double> Weights;
};

/** The contents of a segment-definition file. */
struct SegmentSet
{
  std::vector<SegmentDefinition> Segments;
  std::vector<JointDefinition> Joints;

  /**
   * Parse the JSON text (subject names the file in errors):
   * {"segments": [{"name": "thigh", "markers": ["RTH1", "RTH2", "RTH3"],
   *                "weights": [1, 1, 1]}],
   *  "joints": [{"name": "knee", "proximal": "thigh", "distal": "shank",
   *              "sequence": "XYZ"}]}
   * "weights" and "joints" are optional. Throws parallax::Error naming subject and the JSON
   * path of the problem (duplicate names, fewer than 3 markers, negative weights, ...).
   */
  static SegmentSet parse(const std::string& text, const std::string& subject);
  /** Read and parse a file. */
  static SegmentSet read(const std::string& path);
  /** The segment with that name, or nullptr. */
  const SegmentDefinition* find(const std::string& name) const;
};
} // namespace parallax

#endif
