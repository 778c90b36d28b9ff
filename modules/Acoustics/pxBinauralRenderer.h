// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxBinauralRenderer_h
#define pxBinauralRenderer_h

#include "ParallaxAcousticsModule.h"

#include "pxAlignedVector.h"
#include "pxDirectivity.h"
#include "pxTransform.h"

#include <memory>
#include <vector>

namespace parallax
{
class HrtfLookup;
class DelayLine;
class PartitionedConvolver;

/** Where a scene position lies for a listener: SOFA azimuth/elevation (degrees), distance. */
struct PARALLAXACOUSTICS_EXPORT SourceDirection
{
  double Azimuth = 0;
  double Elevation = 0;
  double Distance = 1;
  /**
   * Direction of world point p for a head whose frame (x right, y up, -z forward, the
   * Display module's head and camera convention) is headToWorld.
   */
  static SourceDirection of(const Vec3& p, const Transform& worldToHead);
};

/**
 * Block-wise binaural rendering of point sources for one listener (headphones). Per source
 * and block: direction and distance from the listener's head pose; HRTF interpolated in the
 * frequency domain from the time-aligned responses of HrtfLookup (three nearest measured
 * directions); each ear's delay (propagation r/c plus the interpolated HRIR delay) applied by
 * a fractional delay line whose delay ramps linearly over the block; gain 1/r (reference
 * distance, clamped at a minimum distance) times the source's directivity towards the head
 * ramped too; uniformly partitioned overlap-save
 * convolution (PartitionedConvolver's frequency-domain delay lines).
 *
 * Filter changes are crossfaded over one block (cos^2): the spectra of all sources are summed
 * per ear into an "old filter" and a "new filter" accumulator (sources that did not change
 * into a third), so the cost per block is a few inverse FFTs per ear whatever the number of
 * sources.
 */
class PARALLAXACOUSTICS_EXPORT BinauralRenderer
{
public:
  struct Settings
  {
    int BlockSize = 128;
    double SpeedOfSound = 343.0;
    /** Distance at which the gain is 1. */
    double ReferenceDistance = 1.0;
    /** Closer sources are treated as being at this distance (no 1/r blow-up). */
    double MinimumDistance = 0.2;
    /** Longest propagation path the delay lines hold, metres. */
    double MaximumDistance = 200.0;
    bool PropagationDelay = true;
    bool DistanceAttenuation = true;
    /**
     * A source's HRTF is interpolated again (and crossfaded) only when its direction moved by
     * more than this many degrees since its filter was made (0: every block). Distance, gain
     * and delays follow every block. One degree is about the smallest audible change of
     * direction (minimum audible angle) and a fifth of KEMAR's 5-degree grid.
     */
    double FilterUpdateDeg = 1.0;
    /**
     * Whole partitions (BlockSize taps) are dropped from the end of the minimum-phase
     * responses while the energy they hold stays at or below this level relative to the
     * response's total energy, for the worst direction and ear (dB, at most 0). The default
     * keeps KEMAR at 48 kHz at 512 of its 528 taps (4 partitions of 128 instead of 5, the
     * 16 dropped taps hold at most -42.4 dB of a response's energy): 20 % less work per
     * source and block. -infinity keeps the full length.
     */
    double MaximumTailDb = -40.0;
  };

  /** lookup must stay alive; its rate is the output rate. */
  BinauralRenderer(const HrtfLookup& lookup, const Settings& settings);
  ~BinauralRenderer();
  BinauralRenderer(const BinauralRenderer&) = delete;
  BinauralRenderer& operator=(const BinauralRenderer&) = delete;

  double sampleRate() const;
  int blockSize() const { return this->Config.BlockSize; }
  int addSource(const Vec3& position, double gain = 1.0);
  int sourceCount() const { return static_cast<int>(this->Sources.size()); }
  void setSourcePosition(int source, const Vec3& position);
  void setSourceGain(int source, double gain);
  /** The source's directivity (default omnidirectional); its gain is ramped like 1/r. */
  void setSourceDirectivity(int source, const Directivity& directivity);
  /** The head pose: head frame (x right, y up, -z forward) to world. */
  void setListener(const Transform& headToWorld);
  /** Current direction of a source for the listener. */
  SourceDirection direction(int source) const;

  /**
   * Render one block: inputs[s] holds blockSize() samples of source s; left and right
   * receive blockSize() samples. Positions and the head pose set since the last call are
   * reached at the end of this block.
   */
  void process(const float* const* inputs, float* left, float* right);
  /** Length of the (possibly truncated) responses the sources are convolved with. */
  int filterTaps() const { return this->FilterTaps; }
  /** Energy of the dropped tails, worst direction and ear, dB (-infinity: none dropped). */
  double droppedTailDb() const { return this->TailDb; }
  /** Worst-case (directions and ears) energy of lookup's responses beyond taps, in dB. */
  static double tailEnergyDb(const HrtfLookup& lookup, int taps);

  /** Number of blocks whose filters changed (crossfaded) so far, for diagnostics. */
  long long crossfades() const { return this->Crossfades; }

private:
  struct Source;
  void spectraFor(const SourceDirection& d,
    std::complex<float>* left,
    std::complex<float>* right,
    double& delayLeft,
    double& delayRight,
    std::array<int, 3>& index,
    std::array<float, 3>& weight,
    const std::array<int, 3>* unchangedIf = nullptr,
    const std::array<float, 3>* unchangedWeights = nullptr) const;

  const HrtfLookup& Lookup;
  Settings Config;
  std::unique_ptr<PartitionedConvolver> Proto;
  AlignedComplex Bank; // per direction and ear, partitioned spectra of the aligned HRIRs
  std::vector<std::unique_ptr<Source>> Sources;
  Transform WorldToHead;
  Vec3 HeadPosition{ 0, 0, 0 };
  AlignedComplex Acc[3][2];
  AlignedFloats Scratch[3];
  long long Crossfades = 0;
  double UpdateCosine = 2.0;
  int FilterTaps = 0;
  double TailDb = 0;
};
} // namespace parallax

#endif
