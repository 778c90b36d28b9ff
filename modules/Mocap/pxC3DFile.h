// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxC3DFile_h
#define pxC3DFile_h

#include "ParallaxMocapModule.h"
#include "pxMarkerTrial.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace parallax
{
/**
 * One C3D parameter as stored in the parameter section. Type is the C3D data type: -1
 * character, 1 byte, 2 int16, 4 float. Character data is split along the first dimension into
 * Strings (trailing blanks and NULs removed); numeric data is in Values in file order (first
 * dimension fastest), int16 as signed, bytes as unsigned.
 */
struct PARALLAXMOCAP_EXPORT C3DParameter
{
  std::string Name;
  std::string Description;
  int Type = 2;
  bool Locked = false;
  std::vector<int> Dimensions;
  std::vector<std::string> Strings;
  std::vector<double> Values;

  /** Number of elements (product of Dimensions; 1 for a scalar). */
  std::size_t elementCount() const;
  /** The i-th numeric value, or fallback when absent. */
  double value(std::size_t i = 0, double fallback = 0.0) const
  {
    return i < this->Values.size() ? this->Values[i] : fallback;
  }
  /** The i-th int16 value read as unsigned (counts above 32767 are stored that way). */
  long long unsignedValue(std::size_t i = 0) const;
};

/** A parameter group (POINT, ANALOG, EVENT, FORCE_PLATFORM, ...), in file order. */
struct PARALLAXMOCAP_EXPORT C3DGroup
{
  std::string Name;
  std::string Description;
  int Id = 0;
  bool Locked = false;
  std::vector<C3DParameter> Parameters;

  const C3DParameter* find(const std::string& name) const;
  C3DParameter* find(const std::string& name);
};

/** An event from the header's event table or from the EVENT group. */
struct PARALLAXMOCAP_EXPORT C3DEvent
{
  std::string Label;
  std::string Context;
  std::string Description;
  /** Seconds from the start of the trial (EVENT:TIMES minutes * 60 + seconds). */
  double Time = 0.0;
  /** true: from the header's event table; false: from the EVENT group. */
  bool FromHeader = false;
  /** Header events: display flag on (true) or off. */
  bool Displayed = true;
};

/**
 * The samples of a ROTATION group (6-DoF segment poses as written by Theia3D, Vicon, ezc3d):
 * ROTATION:USED 4x4 homogeneous matrices per sample, ROTATION:RATIO samples per point frame
 * (or ROTATION:RATE / POINT:RATE), stored from block ROTATION:DATA_START on as 16 floats in
 * column-major order and a reliability float per matrix. A negative reliability marks an
 * invalid sample: its 16 values are NaN here.
 */
struct PARALLAXMOCAP_EXPORT C3DRotations
{
  std::vector<std::string> Labels;
  std::vector<std::string> Descriptions;
  /** Samples per second (point rate x ratio). */
  double Rate = 0.0;
  /** Samples per point frame. */
  std::size_t Ratio = 1;
  /** Samples of each rotation (point frames x Ratio). */
  std::size_t Samples = 0;
  /** Row-major 4x4 matrices: Matrices[(s * count() + r) * 16 + 4 * i + j] = M_ij. */
  std::vector<float> Matrices;
  /** Samples x rotations: the reliability (negative = invalid). */
  std::vector<float> Reliability;

  std::size_t count() const { return this->Labels.size(); }
  bool empty() const { return this->Labels.empty(); }
  const float* matrix(std::size_t sample, std::size_t rotation) const
  {
    return &this->Matrices[(sample * this->count() + rotation) * 16];
  }
  bool valid(std::size_t sample, std::size_t rotation) const
  {
    return this->Reliability[sample * this->count() + rotation] >= 0.0f;
  }
};

/**
 * A whole C3D file: the markers (as a MarkerTrial, with the camera masks beside), the analog
 * channels, events and every parameter group. Produced by readC3D() and written by
 * writeC3D().
 */
struct PARALLAXMOCAP_EXPORT C3DFile
{
  /** "intel", "dec" or "mips". */
  std::string Processor = "intel";
  /** true: float storage; false: scaled int16. */
  bool FloatStorage = true;
  /** |POINT:SCALE|: the int16 scale and the unit of the residual byte. */
  double PointScale = 1.0;
  int MaxInterpolationGap = 0;

  /** Markers; Points.Rate is the point rate, Points.FirstFrame the first frame number. */
  MarkerTrial Points;
  /** Frames x points: the camera mask (high byte of the residual word); 0 where invalid. */
  std::vector<std::uint8_t> CameraMasks;

  std::vector<std::string> AnalogLabels;
  std::vector<std::string> AnalogDescriptions;
  std::vector<std::string> AnalogUnits;
  /** Per channel, as in ANALOG:SCALE and ANALOG:OFFSET; value = (raw - offset) * scale * gen. */
  std::vector<double> AnalogScales;
  std::vector<double> AnalogOffsets;
  double AnalogGeneralScale = 1.0;
  double AnalogRate = 0.0;
  /** Analog samples of each channel per point frame. */
  std::size_t AnalogSamplesPerFrame = 1;
  /** Scaled analog values, sample-major: Analog[s * channels + c], s < frames * per frame. */
  std::vector<float> Analog;

  /** The ROTATION group's samples (empty when the file has none). */
  C3DRotations Rotations;

  std::vector<C3DEvent> Events;
  std::vector<C3DGroup> Groups;
  /** Named quirks found while reading ("quirk-name: what and what was trusted"). */
  std::vector<std::string> Warnings;

  std::size_t analogChannelCount() const { return this->AnalogLabels.size(); }
  std::size_t analogSampleCount() const
  {
    return this->analogChannelCount() ? this->Analog.size() / this->analogChannelCount() : 0;
  }
  long long lastFrame() const
  {
    return this->Points.FirstFrame + static_cast<long long>(this->Points.Frames) - 1;
  }
  const C3DGroup* group(const std::string& name) const;
  C3DGroup* group(const std::string& name);
  const C3DParameter* parameter(const std::string& group, const std::string& name) const;
  /** The group (created at the end when missing). */
  C3DGroup& ensureGroup(const std::string& name);
};

/** Options of readC3D(). */
struct PARALLAXMOCAP_EXPORT C3DReadOptions
{
  /** Decode the analog channels (off: only the points; faster for marker-only use). */
  bool ReadAnalog = true;
  /** Read only the header and parameters (for `info`): no point or analog samples. */
  bool ParametersOnly = false;
};

/**
 * Read a C3D file (Intel, DEC/VAX or MIPS; int16 or float; parameter section at any block).
 * Invalid samples (negative residual word) are NaN. Quirks are handled by trusting what the
 * data proves and are listed in Warnings. Throws parallax::Error naming the file and the reason.
 */
PARALLAXMOCAP_EXPORT C3DFile readC3D(const std::string& path, const C3DReadOptions& options = {});

/** Options of writeC3D(). */
struct PARALLAXMOCAP_EXPORT C3DWriteOptions
{
  /** "intel" (little-endian IEEE), "dec" (VAX F floats, little-endian words) or "mips". */
  std::string Processor = "intel";
  /** true: float storage; false: scaled int16 (coordinates as round(x / scale)). */
  bool FloatStorage = true;
  /**
   * int16 storage: |POINT:SCALE|, the length per count. 0: the file's PointScale when every
   * coordinate fits in 16 bits, else max |coordinate| / 32767.
   */
  double Scale = 0.0;
};

/**
 * Write file as a C3D (atomically; Intel float unless options say otherwise). POINT, ANALOG,
 * TRIAL, EVENT and ROTATION parameters are brought in line with the data (USED, FRAMES, RATE,
 * SCALE, LABELS, DESCRIPTIONS, UNITS, DATA_START, ACTUAL_START_FIELD/END_FIELD, ...); every
 * other parameter and group is written as it is. int16 storage: camera masks keep 7 bits
 * (the 8th would make the residual word negative, i.e. invalid); an analog channel whose raw
 * values would overflow 16 bits gets a larger ANALOG:SCALE (offset 0). Rotations are written
 * after the point data (floats in the chosen processor format). Throws parallax::Error
 * naming path.
 */
PARALLAXMOCAP_EXPORT void writeC3D(const std::string& path,
  const C3DFile& file,
  const C3DWriteOptions& options = {});

/** A C3DFile holding trial's markers only (no analog), ready for writeC3D(). */
PARALLAXMOCAP_EXPORT C3DFile makeC3DFile(const MarkerTrial& trial);
} // namespace parallax

#endif
