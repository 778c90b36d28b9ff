// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTrackedCrosstalk.h"

#include "pxHrtfLookup.h"

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
}

TrackedCrosstalk::TrackedCrosstalk(const HrtfLookup& lookup,
  const CrosstalkCanceller::Geometry& geometry,
  const Transform& calibratedHead,
  const CrosstalkCanceller::Settings& design,
  const Settings& settings,
  int blockSize)
  : Lookup(lookup)
  , Calibrated(geometry)
  , CalibratedHead(calibratedHead)
  , Design(design)
  , Config(settings)
{
  this->PlantTaps = settings.PlantTaps > 0 ? settings.PlantTaps : lookup.set().taps() + 32;
  this->Processor = std::make_unique<CrosstalkProcessor>(blockSize, design.Taps);
  this->Now = geometry;
  this->design(geometry);
}

TrackedCrosstalk::~TrackedCrosstalk() = default;

CrosstalkCanceller::Geometry TrackedCrosstalk::geometryFor(
  const CrosstalkCanceller::Geometry& calibrated,
  const Transform& calibratedHead,
  const Transform& head)
{
  // The head in the calibrated head's frame (x right, y up, -z forward).
  const Transform rel = calibratedHead.inverse() * head;
  const Vec3 p = rel.applyPoint({ 0, 0, 0 });
  const Vec3 f = rel.applyDirection({ 0, 0, -1 });
  CrosstalkCanceller::Geometry g = calibrated;
  g.ShiftFront = -p[2];
  g.ShiftLeft = -p[0];
  g.HeadYaw = std::atan2(-f[0], -f[2]) * 180.0 / Pi;
  return g;
}

void TrackedCrosstalk::design(const CrosstalkCanceller::Geometry& g)
{
  this->CurrentPlant = CrosstalkCanceller::plant(this->Lookup, g, this->PlantTaps);
  this->Current = CrosstalkCanceller::designClosedForm(this->CurrentPlant, this->Design);
  this->Processor->setFilters(this->Current);
  this->Designed = g;
  ++this->Designs;
}

void TrackedCrosstalk::setHead(const Transform& headToWorld)
{
  this->Now = geometryFor(this->Calibrated, this->CalibratedHead, headToWorld);
  if (!this->Config.Track)
  {
    return;
  }
  double dyaw = std::fabs(this->Now.HeadYaw - this->Designed.HeadYaw);
  dyaw = std::min(dyaw, 360.0 - dyaw);
  const double shift = std::hypot(this->Now.ShiftFront - this->Designed.ShiftFront,
    this->Now.ShiftLeft - this->Designed.ShiftLeft);
  if (dyaw > this->Config.YawThresholdDeg || shift > this->Config.ShiftThreshold)
  {
    this->design(this->Now);
  }
}

void TrackedCrosstalk::process(const float* left,
  const float* right,
  float* speakerLeft,
  float* speakerRight)
{
  this->Processor->process(left, right, speakerLeft, speakerRight);
}
} // namespace parallax
