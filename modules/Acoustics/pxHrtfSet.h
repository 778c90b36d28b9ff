// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxHrtfSet_h
#define pxHrtfSet_h

#include "ParallaxAcousticsModule.h"

#include <string>
#include <vector>

namespace parallax
{
/**
 * One measurement direction in the SOFA spherical convention: azimuth in degrees counter-
 * clockwise seen from above (0 = front, 90 = left), elevation in degrees (90 = up),
 * distance in metres, all relative to the listener's head.
 */
struct PARALLAXACOUSTICS_EXPORT HrtfDirection
{
  double Azimuth = 0;
  double Elevation = 0;
  double Distance = 1;
};

/**
 * A set of head-related impulse responses (AES69 SOFA, SimpleFreeFieldHRIR, two receivers)
 * loaded through libmysofa, optionally resampled to an output rate. Ear 0 is the left ear,
 * ear 1 the right (ordered by the receivers' positions, not by their index in the file).
 * Delays stored in Data.Delay are put into the responses (rounded to whole samples), so every
 * IR holds its full propagation delay as the MIT KEMAR set does.
 *
 * Default data: Debian's MIT KEMAR set (Gardner & Martin, MIT Media Lab 1994), 710
 * directions, 512 taps at 44.1 kHz.
 */
class PARALLAXACOUSTICS_EXPORT HrtfSet
{
public:
  HrtfSet() = default;
  /** From memory: irs holds directions.size() x 2 x taps floats (direction, ear, tap). */
  HrtfSet(double sampleRate,
    int taps,
    std::vector<HrtfDirection> directions,
    std::vector<float> irs);

  /**
   * Load a SOFA file; sampleRate > 0 resamples to that rate (libmysofa's resampler).
   * Throws parallax::Error naming the file and why it does not load (not HDF5, convention,
   * missing variables or wrong dimensions, sample rate, receivers, non-finite data).
   */
  static HrtfSet load(const std::string& path, double sampleRate = 0);
  /** The default HRTF: $PARALLAX_HRTF if set, else Debian's MIT KEMAR file. */
  static std::string defaultPath();

  const std::string& path() const { return this->Path; }
  const std::string& title() const { return this->Title; }
  double sampleRate() const { return this->SampleRate; }
  /** The file's own rate (before resampling). */
  double fileSampleRate() const { return this->FileSampleRate; }
  int taps() const { return this->Taps; }
  int size() const { return static_cast<int>(this->Directions.size()); }
  const std::vector<HrtfDirection>& directions() const { return this->Directions; }
  /** The impulse response of direction index for ear 0 (left) or 1 (right), taps() floats. */
  const float* ir(int index, int ear) const;
  /** Index of the measured direction closest (great-circle) to azimuth/elevation in degrees. */
  int nearest(double azimuth, double elevation) const;

private:
  std::string Path;
  std::string Title;
  double SampleRate = 0;
  double FileSampleRate = 0;
  int Taps = 0;
  std::vector<HrtfDirection> Directions;
  std::vector<float> Irs;
};

/** Unit vector (x front, y left, z up) of a SOFA azimuth/elevation in degrees. */
PARALLAXACOUSTICS_EXPORT void sofaDirectionVector(double azimuth, double elevation, double v[3]);
} // namespace parallax

#endif
