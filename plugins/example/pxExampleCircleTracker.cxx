// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxExampleCircleTracker.h"

#include "pxError.h"

#include <cmath>
#include <cstdlib>

namespace
{
double positive(const parallax::TrackerSpec& spec, const std::string& key, double fallback)
{
  if (!spec.Options.count(key))
  {
    return fallback;
  }
  const std::string text = spec.option(key);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v > 0) || !std::isfinite(v))
  {
    throw parallax::Error(
      "tracker '" + spec.Text + "'", key + " must be a positive number (is '" + text + "')");
  }
  return v;
}
} // namespace

void ExampleCircleTracker::open(const parallax::TrackerSpec& spec)
{
  for (const auto& [key, value] : spec.Options)
  {
    if (key != "radius" && key != "period" && key != "rate" && key != "count")
    {
      throw parallax::Error("tracker '" + spec.Text + "'",
        "unknown option '" + key + "' (radius, period, rate, count)");
    }
  }
  this->Radius = positive(spec, "radius", 0.2);
  this->Period = positive(spec, "period", 4.0);
  this->Rate = positive(spec, "rate", 60.0);
  this->Count = static_cast<long long>(positive(spec, "count", 1e18));
  this->Next = 0;
  this->Open = true;
}

std::optional<parallax::TrackerSample> ExampleCircleTracker::poll(double)
{
  if (!this->Open || this->finished())
  {
    return std::nullopt;
  }
  const double t = static_cast<double>(this->Next++) / this->Rate;
  const double a = 2.0 * 3.14159265358979323846 * t / this->Period;
  parallax::TrackerSample s;
  s.Time = t;
  s.Pose.Position = { this->Radius * std::sin(a), 1.6, 0.6 + this->Radius * std::cos(a) };
  s.Pose.Yaw = a * 180.0 / 3.14159265358979323846;
  return s;
}
