// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSoundSourceRegistry.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
}

double SoundSourceRequest::number(const std::string& name) const
{
  auto it = this->Parameters.find(name);
  return it == this->Parameters.end() ? 0.0 : it->second;
}

SoundSourceRegistry& SoundSourceRegistry::instance()
{
  static SoundSourceRegistry registry = []
  {
    SoundSourceRegistry r;
    registerBuiltins(r);
    return r;
  }();
  return registry;
}

void SoundSourceRegistry::registerBuiltins(SoundSourceRegistry& r)
{
  const SoundSourceParameter level{ "level_db", -20, -120, 0, "RMS level in dBFS" };
  // One second of a whole number of periods, so the loop has no seam.
  r.add({ "sine",
    "Sine tone",
    "A sine of the given frequency, looped seamlessly",
    { { "frequency", 440, 1, 20000, "Hz" }, level },
    [](const SoundSourceRequest& q)
    {
      const double rms = std::pow(10.0, q.number("level_db") / 20.0);
      const double frequency = q.number("frequency");
      const double periods = std::max(1.0, std::round(frequency));
      const auto n = static_cast<std::size_t>(std::lround(periods / frequency * q.SampleRate));
      std::vector<float> s(n);
      for (std::size_t i = 0; i < n; ++i)
      {
        s[i] = static_cast<float>(
          std::sqrt(2.0) * rms *
          std::sin(2 * Pi * periods * static_cast<double>(i) / static_cast<double>(n)));
      }
      return s;
    } });
  r.add({ "noise",
    "White noise",
    "Gaussian white noise, one second looped",
    { level },
    [](const SoundSourceRequest& q)
    {
      const double rms = std::pow(10.0, q.number("level_db") / 20.0);
      std::normal_distribution<float> g(0.0f, static_cast<float>(rms));
      std::vector<float> s(static_cast<std::size_t>(q.SampleRate));
      std::mt19937 fallback(12345);
      std::mt19937& rng = q.Random ? *q.Random : fallback;
      for (auto& v : s)
      {
        v = g(rng);
      }
      return s;
    } });
}

void SoundSourceRegistry::add(SoundSourceEntry entry)
{
  auto same = std::find_if(this->Entries.begin(),
    this->Entries.end(),
    [&](const SoundSourceEntry& e) { return e.Name == entry.Name; });
  if (same != this->Entries.end())
  {
    *same = std::move(entry);
  }
  else
  {
    this->Entries.push_back(std::move(entry));
  }
}

const SoundSourceEntry* SoundSourceRegistry::find(const std::string& name) const
{
  for (const auto& e : this->Entries)
  {
    if (e.Name == name)
    {
      return &e;
    }
  }
  return nullptr;
}

std::string SoundSourceRegistry::names() const
{
  std::string out;
  for (const auto& e : this->Entries)
  {
    out += (out.empty() ? "" : ", ") + e.Name;
  }
  return out;
}

std::string SoundSourceRegistry::complete(const std::string& name,
  std::map<std::string, double>& parameters) const
{
  const SoundSourceEntry* entry = this->find(name);
  if (!entry)
  {
    return "unknown signal type '" + name + "' (known: " + this->names() + ")";
  }
  for (const auto& [key, value] : parameters)
  {
    auto p = std::find_if(entry->Parameters.begin(),
      entry->Parameters.end(),
      [&](const SoundSourceParameter& d) { return d.Name == key; });
    if (p == entry->Parameters.end())
    {
      std::string known;
      for (const auto& d : entry->Parameters)
      {
        known += (known.empty() ? "" : ", ") + d.Name;
      }
      return "'" + name + "' has no parameter '" + key + "' (" +
             (known.empty() ? std::string("it has none") : "known: " + known) + ")";
    }
    if (!std::isfinite(value) || value < p->Minimum || value > p->Maximum)
    {
      std::ostringstream why;
      why << key << " must lie in [" << p->Minimum << ", " << p->Maximum << "] (is " << value
          << ")";
      return why.str();
    }
  }
  for (const auto& d : entry->Parameters)
  {
    parameters.emplace(d.Name, d.Default);
  }
  return "";
}

std::vector<float> SoundSourceRegistry::generate(const std::string& name,
  const std::map<std::string, double>& parameters,
  double sampleRate,
  std::mt19937& random) const
{
  std::map<std::string, double> complete = parameters;
  const std::string why = this->complete(name, complete);
  if (!why.empty())
  {
    throw Error("sound source", why);
  }
  const SoundSourceEntry* entry = this->find(name);
  SoundSourceRequest request;
  request.SampleRate = sampleRate;
  request.Parameters = complete;
  request.Random = &random;
  std::vector<float> signal;
  try
  {
    signal = entry->Generate ? entry->Generate(request) : std::vector<float>();
  }
  catch (const Error&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    throw Error("sound source '" + name + "' (" + entry->Provider + ")", e.what());
  }
  if (signal.empty())
  {
    throw Error("sound source '" + name + "' (" + entry->Provider + ")", "generated no samples");
  }
  for (float v : signal)
  {
    if (!std::isfinite(v))
    {
      throw Error("sound source '" + name + "' (" + entry->Provider + ")",
        "generated a sample that is not a finite number");
    }
  }
  return signal;
}
} // namespace parallax
