// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxExampleCircleTracker_h
#define pxExampleCircleTracker_h

#include "pxTrackerDriver.h"

/**
 * A synthetic head tracker ("example_circle:[?radius=R&period=P&rate=HZ&count=N]"): the head
 * at (R sin a, 1.6, 0.6 + R cos a) metres with a = 2 pi t / P, looking along -z, yaw following
 * the angle in degrees. Sample k has t = k / rate (no waiting: it is a simulation); after N
 * samples (default: unlimited) the source is finished.
 */
class ExampleCircleTracker : public parallax::TrackerDriver
{
public:
  void open(const parallax::TrackerSpec& spec) override;
  std::optional<parallax::TrackerSample> poll(double timeoutSeconds) override;
  void close() override { this->Open = false; }
  bool finished() const override { return this->Count > 0 && this->Next >= this->Count; }

private:
  double Radius = 0.2;
  double Period = 4.0;
  double Rate = 60.0;
  long long Count = 0;
  long long Next = 0;
  bool Open = false;
};

#endif
