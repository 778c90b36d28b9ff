// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTrackedCrosstalk.h"

#include "pxHeadTrackFile.h"
#include "pxHrtfLookup.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace parallax
{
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
  this->Requested = geometry;
  this->design(geometry);
  if (settings.Asynchronous && settings.Track)
  {
    this->SpectrumMaker = std::make_unique<PartitionedConvolver>(blockSize, design.Taps);
    const auto size = static_cast<std::size_t>(this->Processor->spectrumSize());
    for (Redesign& r : this->Results.slots())
    {
      for (auto& row : r.Spectra)
      {
        for (auto& v : row)
        {
          v.assign(size, { 0.0f, 0.0f });
        }
      }
    }
    this->Worker = std::thread([this] { this->work(); });
  }
}

TrackedCrosstalk::~TrackedCrosstalk()
{
  if (this->Worker.joinable())
  {
    {
      std::lock_guard<std::mutex> lock(this->WakeMutex);
      this->Stop = true;
    }
    this->Wake.notify_all();
    this->Worker.join();
  }
}

void TrackedCrosstalk::work()
{
  std::unique_lock<std::mutex> lock(this->WakeMutex);
  while (!this->Stop)
  {
    if (!this->Requests.consume())
    {
      // Polled: the audio thread only stores a request (it never notifies or locks).
      this->Wake.wait_for(lock, std::chrono::microseconds(500));
      continue;
    }
    lock.unlock();
    const CrosstalkCanceller::Geometry g = this->Requests.front();
    try
    {
      Redesign& r = this->Results.back();
      r.Plant = CrosstalkCanceller::plant(this->Lookup, g, this->PlantTaps);
      r.Filters = CrosstalkCanceller::designClosedForm(r.Plant, this->Design);
      for (int sp = 0; sp < 2; ++sp)
      {
        for (int e = 0; e < 2; ++e)
        {
          const auto& c = r.Filters.C[sp][e];
          this->SpectrumMaker->filterSpectrum(
            c.data(), static_cast<int>(c.size()), r.Spectra[sp][e].data());
        }
      }
      r.Geometry = g;
      this->Results.publish();
      ++this->Designs;
    }
    catch (const std::exception&)
    {
      ++this->Failures;
    }
    lock.lock();
  }
}

bool TrackedCrosstalk::moved(const CrosstalkCanceller::Geometry& a,
  const CrosstalkCanceller::Geometry& b) const
{
  auto angle = [](double x, double y)
  {
    const double d = std::fmod(std::fabs(x - y), 360.0);
    return std::min(d, 360.0 - d);
  };
  const double turn = std::max({ angle(a.HeadYaw, b.HeadYaw),
    angle(a.HeadPitch, b.HeadPitch),
    angle(a.HeadRoll, b.HeadRoll) });
  const double df = a.ShiftFront - b.ShiftFront, dl = a.ShiftLeft - b.ShiftLeft,
               du = a.ShiftUp - b.ShiftUp;
  const double shift = std::sqrt(df * df + dl * dl + du * du);
  return turn > this->Config.YawThresholdDeg || shift > this->Config.ShiftThreshold;
}

CrosstalkCanceller::Geometry TrackedCrosstalk::geometryFor(
  const CrosstalkCanceller::Geometry& calibrated,
  const Transform& calibratedHead,
  const Transform& head)
{
  // The head in the calibrated head's frame (x right, y up, -z forward).
  const Transform rel = calibratedHead.inverse() * head;
  const Vec3 p = rel.applyPoint({ 0, 0, 0 });
  CrosstalkCanceller::Geometry g = calibrated;
  g.ShiftFront = -p[2];
  g.ShiftLeft = -p[0];
  g.ShiftUp = p[1];
  HeadKeyframe::angles(rel, g.HeadYaw, g.HeadPitch, g.HeadRoll);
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
  if (this->Worker.joinable())
  {
    // Post the geometry for the worker (lock-free, no allocation); process() swaps the
    // finished filters in.
    if (this->moved(this->Now, this->Requested))
    {
      this->Requests.back() = this->Now;
      this->Requests.publish();
      this->Requested = this->Now;
    }
    return;
  }
  if (this->moved(this->Now, this->Designed))
  {
    this->design(this->Now);
  }
}

void TrackedCrosstalk::process(const float* left,
  const float* right,
  float* speakerLeft,
  float* speakerRight)
{
  if (this->Worker.joinable() && this->Results.consume())
  {
    Redesign& r = this->Results.front();
    this->Processor->swapFilters(r.Spectra);
    // Swaps of vectors: the old filters go back to the worker's slot, nothing is freed here.
    std::swap(this->Current, r.Filters);
    std::swap(this->CurrentPlant, r.Plant);
    this->Designed = r.Geometry;
    ++this->Swaps;
  }
  this->Processor->process(left, right, speakerLeft, speakerRight);
}
} // namespace parallax
