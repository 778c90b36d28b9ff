// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxStreamingRenderer.h"

#include "pxError.h"
#include "pxHrtfLookup.h"
#include "pxReporter.h"
#include "pxTrackedCrosstalk.h"

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace
{
const HrtfLookup& checked(const std::shared_ptr<const HrtfLookup>& lookup)
{
  if (!lookup)
  {
    throw Error("binaural rendering", "no HRTF lookup");
  }
  return *lookup;
}
}

StreamingRenderer::StreamingRenderer(std::shared_ptr<const HrtfLookup> lookup,
  std::vector<Source> sources,
  std::function<Transform(double t)> head,
  double duration,
  const BinauralRenderer::Settings& settings)
  : Lookup(std::move(lookup))
  , Renderer(checked(this->Lookup), settings)
  , Sources(std::move(sources))
  , Head(std::move(head))
{
  if (this->Sources.empty())
  {
    throw Error("binaural rendering", "no sound sources");
  }
  const double fs = this->Lookup->sampleRate();
  const int block = this->Renderer.blockSize();
  this->Current = this->Head ? this->Head(0) : Transform();
  const Vec3 h = this->Current.applyPoint({ 0, 0, 0 });
  std::size_t frames = 0;
  double farthest = 0;
  for (const auto& s : this->Sources)
  {
    if (s.Signal.empty())
    {
      throw Error("binaural rendering", "a sound source has an empty signal");
    }
    if (!s.Position)
    {
      throw Error("binaural rendering", "a sound source has no position");
    }
    if (!s.Loop)
    {
      frames = std::max(frames, s.Signal.size());
    }
    const Vec3 p = s.Position(0);
    farthest = std::max(farthest,
      std::sqrt((p[0] - h[0]) * (p[0] - h[0]) + (p[1] - h[1]) * (p[1] - h[1]) +
                (p[2] - h[2]) * (p[2] - h[2])));
    const int id = this->Renderer.addSource(p, s.Gain);
    this->Renderer.setSourceDirectivity(id, s.Pattern);
  }
  if (duration > 0)
  {
    frames = static_cast<std::size_t>(std::ceil(duration * fs));
  }
  else
  {
    if (frames == 0)
    {
      throw Error("binaural rendering", "all sources loop: give a duration");
    }
    frames += static_cast<std::size_t>(this->Lookup->alignedTaps()) +
              static_cast<std::size_t>(std::ceil(farthest / settings.SpeedOfSound * fs)) + 64;
  }
  if (frames > static_cast<std::size_t>(fs * 3600))
  {
    throw Error("binaural rendering", "more than an hour of output");
  }
  this->Frames = frames;
  this->In.assign(this->Sources.size(), std::vector<float>(static_cast<std::size_t>(block), 0.0f));
  this->Pointers.resize(this->Sources.size());
  for (std::size_t s = 0; s < this->Sources.size(); ++s)
  {
    this->Pointers[s] = this->In[s].data();
  }
  this->Left.assign(static_cast<std::size_t>(block), 0.0f);
  this->Right.assign(static_cast<std::size_t>(block), 0.0f);
}

StreamingRenderer::~StreamingRenderer() = default;

void StreamingRenderer::setCrosstalk(std::unique_ptr<TrackedCrosstalk> ctc)
{
  this->Ctc = std::move(ctc);
}

double StreamingRenderer::sampleRate() const
{
  return this->Lookup->sampleRate();
}

int StreamingRenderer::latency() const
{
  return this->Ctc ? this->Ctc->modellingDelay() : 0;
}

void StreamingRenderer::setLiveHead(const Transform& headToWorld)
{
  std::lock_guard<std::mutex> lock(this->LiveMutex);
  this->Live = headToWorld;
}

void StreamingRenderer::clearLiveHead()
{
  std::lock_guard<std::mutex> lock(this->LiveMutex);
  this->Live.reset();
}

Transform StreamingRenderer::lastHead() const
{
  std::lock_guard<std::mutex> lock(this->LiveMutex);
  return this->Current;
}

void StreamingRenderer::next(float* left, float* right)
{
  const int block = this->Renderer.blockSize();
  const std::size_t start = this->Position;
  // Positions and the head pose as of the end of the block.
  const double t =
    static_cast<double>(start + static_cast<std::size_t>(block)) / this->sampleRate();
  {
    // The audio thread never waits: when the GUI thread holds the lock, the last pose stays.
    std::unique_lock<std::mutex> lock(this->LiveMutex, std::try_to_lock);
    if (lock.owns_lock())
    {
      if (this->Live)
      {
        this->Current = *this->Live;
      }
      else if (this->Head)
      {
        this->Current = this->Head(t);
      }
    }
  }
  this->Renderer.setListener(this->Current);
  if (this->Ctc)
  {
    this->Ctc->setHead(this->Current);
  }
  for (std::size_t s = 0; s < this->Sources.size(); ++s)
  {
    const Source& src = this->Sources[s];
    this->Renderer.setSourcePosition(static_cast<int>(s), src.Position(t));
    const std::size_t n = src.Signal.size();
    float* in = this->In[s].data();
    for (int i = 0; i < block; ++i)
    {
      const std::size_t k = start + static_cast<std::size_t>(i);
      in[i] = src.Loop ? src.Signal[k % n] : (k < n ? src.Signal[k] : 0.0f);
    }
  }
  if (this->Ctc)
  {
    this->Renderer.process(this->Pointers.data(), this->Left.data(), this->Right.data());
    this->Ctc->process(this->Left.data(), this->Right.data(), left, right);
  }
  else
  {
    this->Renderer.process(this->Pointers.data(), left, right);
  }
  this->Position += static_cast<std::size_t>(block);
}

SoundBuffer StreamingRenderer::renderAll(Reporter* reporter)
{
  if (this->Position != 0)
  {
    throw Error("binaural rendering", "renderAll() needs a renderer that has not started");
  }
  const std::size_t block = static_cast<std::size_t>(this->blockSize());
  const std::size_t skip = static_cast<std::size_t>(this->latency());
  SoundBuffer out;
  out.SampleRate = this->sampleRate();
  out.Channels.assign(2, std::vector<float>(this->Frames, 0.0f));
  std::vector<float> l(block), r(block);
  const std::size_t total = this->Frames + skip;
  const std::size_t blocks = (total + block - 1) / block;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    const std::size_t start = this->Position;
    this->next(l.data(), r.data());
    for (std::size_t i = 0; i < block; ++i)
    {
      const std::size_t k = start + i;
      if (k >= skip && k - skip < this->Frames)
      {
        out.Channels[0][k - skip] = l[i];
        out.Channels[1][k - skip] = r[i];
      }
    }
    if (reporter && b % 64 == 0)
    {
      reporter->progress(static_cast<double>(b) / static_cast<double>(blocks),
        this->Ctc ? "Rendering loudspeaker feeds" : "Rendering binaural audio");
      if (reporter->cancelled())
      {
        throw Error("binaural rendering", "cancelled");
      }
    }
  }
  if (reporter)
  {
    reporter->progress(1.0, this->Ctc ? "Rendering loudspeaker feeds" : "Rendering binaural audio");
  }
  return out;
}
} // namespace parallax
