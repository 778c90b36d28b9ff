// SPDX-License-Identifier: GPL-3.0-or-later
// Real-time crosstalk cancellation: with TrackedCrosstalk in asynchronous mode the audio
// callback path (setHead + process per block) must neither allocate nor design filters while
// the head moves; a worker designs them and the callback swaps them in, so after the head
// stops the filters are the ones designed for where it is (>= 40 dB separation there).
// Allocations are counted by interposing the C allocator (malloc, aligned_alloc, ... and so
// operator new and FFTW's allocations) on the calling thread only; this executable holds only
// these tests.
#include "pxAcousticsTestUtilities.h"

#include "pxCrosstalkCanceller.h"
#include "pxHrtfLookup.h"
#include "pxTrackedCrosstalk.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <thread>

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define PX_COUNT_ALLOCATIONS 1
extern "C"
{
  void* __libc_malloc(std::size_t);
  void* __libc_calloc(std::size_t, std::size_t);
  void* __libc_realloc(void*, std::size_t);
  void* __libc_memalign(std::size_t, std::size_t);
  void __libc_free(void*);
}
namespace
{
thread_local bool counting = false;
std::atomic<long> calls{ 0 };
inline void count()
{
  if (counting)
  {
    calls.fetch_add(1, std::memory_order_relaxed);
  }
}
}
extern "C"
{
  void* malloc(std::size_t n)
  {
    count();
    return __libc_malloc(n);
  }
  void* calloc(std::size_t n, std::size_t m)
  {
    count();
    return __libc_calloc(n, m);
  }
  void* realloc(void* p, std::size_t n)
  {
    count();
    return __libc_realloc(p, n);
  }
  void* aligned_alloc(std::size_t a, std::size_t n)
  {
    count();
    return __libc_memalign(a, n);
  }
  void* memalign(std::size_t a, std::size_t n)
  {
    count();
    return __libc_memalign(a, n);
  }
  int posix_memalign(void** p, std::size_t a, std::size_t n)
  {
    count();
    *p = __libc_memalign(a, n);
    return *p ? 0 : 12; // ENOMEM
  }
  void free(void* p)
  {
    if (p)
    {
      count();
    }
    __libc_free(p);
  }
}
#endif

using parallax::CrosstalkCanceller;
using parallax::TrackedCrosstalk;
using parallax::Transform;

namespace
{
const Transform calibrated = Transform::translation({ 0, 1.6, 0 });

// Over 0.5 s the head turns 15 degrees left, looks 8 degrees up and moves 4 cm left, 3 cm
// forward and 2 cm up, then stays.
Transform headAt(double t)
{
  const double w = std::clamp(t / 0.5, 0.0, 1.0);
  return calibrated * Transform::translation({ -0.04 * w, 0.02 * w, -0.03 * w }) *
         Transform::rotation(15 * w, { 0, 1, 0 }) * Transform::rotation(8 * w, { 1, 0, 0 });
}

CrosstalkCanceller::Geometry standard()
{
  CrosstalkCanceller::Geometry g;
  g.LeftAzimuth = 30;
  g.RightAzimuth = -30;
  g.Distance = 2.0;
  return g;
}

/** Allocator calls on this thread while f runs. */
template<typename F>
long allocationsIn(F&& f)
{
#ifdef PX_COUNT_ALLOCATIONS
  const long before = calls.load();
  counting = true;
  f();
  counting = false;
  return calls.load() - before;
#else
  f();
  return -1;
#endif
}
}

TEST(RealtimeCrosstalk, CounterSeesAllocations)
{
#ifndef PX_COUNT_ALLOCATIONS
  GTEST_SKIP() << "allocation counting is off under sanitizers";
#else
  // The counter itself: a vector and an aligned buffer are seen.
  EXPECT_GE(allocationsIn([] { std::vector<double> v(1000, 1.0); }), 2);
  EXPECT_GE(allocationsIn([] { std::free(std::aligned_alloc(64, 4096)); }), 2);
#endif
}

TEST(RealtimeCrosstalk, CallbackPathNeitherAllocatesNorDesigns)
{
  PX_REQUIRE_KEMAR(0);
#ifndef PX_COUNT_ALLOCATIONS
  GTEST_SKIP() << "allocation counting is off under sanitizers";
#else
  const parallax::HrtfLookup lookup(*kemarSet);
  const double fs = lookup.sampleRate();
  CrosstalkCanceller::Settings design;
  std::vector<float> in(128, 0.01f), sl(128), sr(128);

  // The synchronous mode designs inside setHead(): the counter sees it (the test can fail).
  {
    TrackedCrosstalk::Settings sync;
    TrackedCrosstalk ctc(lookup, standard(), calibrated, design, sync, 128);
    const long a = allocationsIn([&] { ctc.setHead(headAt(0.25)); });
    EXPECT_GT(a, 10) << "a synchronous redesign allocates (plant, FFTs, filters)";
    EXPECT_EQ(ctc.designs(), 2);
  }

  TrackedCrosstalk::Settings rt;
  rt.Asynchronous = true;
  TrackedCrosstalk ctc(lookup, standard(), calibrated, design, rt, 128);
  ASSERT_TRUE(ctc.asynchronous());
  const auto initial = ctc.filters(); // designed for the calibrated head
  const int blocks = static_cast<int>(0.5 * fs / 128) + 1;
  long allocations = 0;
  int maxSwapsPerBlock = 0;
  // The head moves at the pace of real time (one block each 2.9 ms at 44.1 kHz).
  const auto period = std::chrono::microseconds(static_cast<long>(128 / fs * 1e6));
  for (int b = 1; b <= blocks; ++b)
  {
    const Transform head = headAt(b * 128 / fs);
    const int swapsBefore = ctc.swaps();
    allocations += allocationsIn(
      [&]
      {
        ctc.setHead(head);
        ctc.process(in.data(), in.data(), sl.data(), sr.data());
      });
    maxSwapsPerBlock = std::max(maxSwapsPerBlock, ctc.swaps() - swapsBefore);
    std::this_thread::sleep_for(period);
  }
  // Head at rest: blocks go on until the worker's last design is in (a hang guard only).
  const auto end = TrackedCrosstalk::geometryFor(standard(), calibrated, headAt(1.0));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  int settle = 0;
  while (ctc.moved(ctc.designedFor(), end) && std::chrono::steady_clock::now() < deadline)
  {
    allocations += allocationsIn(
      [&]
      {
        ctc.setHead(headAt(1.0));
        ctc.process(in.data(), in.data(), sl.data(), sr.data());
      });
    ++settle;
    std::this_thread::sleep_for(period);
  }
  EXPECT_EQ(allocations, 0) << "the audio callback path allocated or freed memory";
  EXPECT_FALSE(ctc.moved(ctc.designedFor(), end)) << "the filters never caught up";
  EXPECT_GT(ctc.designs(), 3) << "the worker designed along the movement";
  EXPECT_GE(ctc.swaps(), 3);
  EXPECT_LE(ctc.swaps(), ctc.designs() - 1); // a design superseded before it was taken is skipped
  EXPECT_LE(maxSwapsPerBlock, 1);
  EXPECT_EQ(ctc.failures(), 0);
  const auto truth = CrosstalkCanceller::plant(lookup, end, kemarSet->taps() + 32);
  const double tracked = CrosstalkCanceller::separation(truth, ctc.filters()).MeanDb;
  const double untracked = CrosstalkCanceller::separation(truth, initial).MeanDb;
  std::cout << "asynchronous CTC: " << ctc.designs() << " designs (worker), " << ctc.swaps()
            << " swapped in over " << blocks << " + " << settle
            << " blocks, 0 allocations in the callback path; separation at the end pose " << tracked
            << " dB (calibrated filters " << untracked << " dB)\n";
  EXPECT_GE(tracked, 40.0);
  EXPECT_LT(untracked, 25.0);
#endif
}
