// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the Collision unit tests and px-bench-collision (tests/benchmarks/Collision).
#ifndef pxCollisionTestUtilities_h
#define pxCollisionTestUtilities_h

#include "pxPose.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <random>
#include <string>
#include <vector>

namespace parallax
{
namespace test
{
inline std::string collisionData(const std::string& name)
{
  return std::string(PARALLAX_TEST_DATA_DIR) + "/Collision/" + name;
}

/** The median (the mean of the middle two for an even count; 0 for none). */
inline double median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/** CPU time of the calling thread in ms (CLOCK_THREAD_CPUTIME_ID: other processes do not count). */
inline double threadCpuMs()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

/**
 * FCL's generateRandomTransforms (test/test_fcl_utility.h): translation uniform in the
 * extents, rotation from three uniform Euler angles in [0, 2 pi) through FCL's eulerToMatrix.
 */
inline std::vector<Pose> fclRandomPoses(const std::array<double, 6>& extents,
  std::size_t count,
  unsigned seed)
{
  std::mt19937 random(seed);
  auto uniform = [&random](double lo, double hi)
  { return std::uniform_real_distribution<double>(lo, hi)(random); };
  const double pi = 3.14159265358979323846;
  std::vector<Pose> poses;
  for (std::size_t i = 0; i < count; ++i)
  {
    const double x = uniform(extents[0], extents[3]);
    const double y = uniform(extents[1], extents[4]);
    const double z = uniform(extents[2], extents[5]);
    const double a = uniform(0, 2 * pi);
    const double b = uniform(0, 2 * pi);
    const double c = uniform(0, 2 * pi);
    const double c1 = std::cos(a), c2 = std::cos(b), c3 = std::cos(c);
    const double s1 = std::sin(a), s2 = std::sin(b), s3 = std::sin(c);
    Pose p;
    p.R = { c1 * c2,
      -c2 * s1,
      s2,
      c3 * s1 + c1 * s2 * s3,
      c1 * c3 - s1 * s2 * s3,
      -c2 * s3,
      s1 * s3 - c1 * c3 * s2,
      c3 * s1 * s2 + c1 * s3,
      c2 * c3 };
    p.T = { x, y, z };
    poses.push_back(p);
  }
  return poses;
}
} // namespace test
} // namespace parallax

#endif
