// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTrackerDriverOpenTrack_h
#define pxTrackerDriverOpenTrack_h

#include "ParallaxDisplayModule.h"

#include "pxTrackerDriver.h"

#include <array>
#include <chrono>

namespace parallax
{
/**
 * Receives OpenTrack's "UDP over network" output ("opentrack:[HOST:]PORT[?origin=x,y,z
 * &invert=AXES]"). OpenTrack sends each pose as one datagram of six doubles in the sender's
 * byte order (little-endian on x86 and ARM, which this driver reads): x, y, z in centimetres
 * and yaw, pitch, roll in degrees (opentrack/proto-udp: writeDatagram(headpose,
 * sizeof(double[6]))). The pose becomes Position = origin + (x, y, z) / 100 metres (origin
 * default 0,0,0.6, the default head) and Yaw, Pitch, Roll unchanged (Parallax's convention:
 * R = Ry(yaw) Rx(pitch) Rz(roll)); invert=yaw,x,... flips the sign of those axes first.
 * Datagrams of another size or with non-finite values are dropped, counted and described by
 * problem(). HOST defaults to 0.0.0.0 (all interfaces), PORT to 4242 (OpenTrack's default).
 */
class PARALLAXDISPLAY_EXPORT TrackerDriverOpenTrack : public TrackerDriver
{
public:
  ~TrackerDriverOpenTrack() override;
  void open(const TrackerSpec& spec) override;
  std::optional<TrackerSample> poll(double timeoutSeconds) override;
  void close() override;
  std::string problem() const override { return this->Problem; }

  /** The port bound (useful with PORT 0: the system picks one). */
  int port() const { return this->Port; }
  /** Datagrams dropped because of their size or values. */
  long long rejected() const { return this->Rejected; }
  /** The pose a datagram's six values mean with the given origin and sign flips. */
  static HeadPose poseFromValues(const std::array<double, 6>& values,
    const Vec3& origin,
    const std::array<bool, 6>& invert);

private:
  int Socket = -1;
  int Port = 0;
  Vec3 Origin{ 0.0, 0.0, 0.6 };
  std::array<bool, 6> Invert{ { false, false, false, false, false, false } };
  long long Rejected = 0;
  std::string Problem;
  std::chrono::steady_clock::time_point Start;
};
} // namespace parallax

#endif
