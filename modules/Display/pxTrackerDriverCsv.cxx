// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTrackerDriverCsv.h"

#include "pxError.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

namespace parallax
{
namespace
{
std::string trim(const std::string& s)
{
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a])))
  {
    ++a;
  }
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1])))
  {
    --b;
  }
  return s.substr(a, b - a);
}

std::vector<std::string> split(const std::string& line)
{
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string item;
  while (std::getline(in, item, ','))
  {
    out.push_back(trim(item));
  }
  if (!line.empty() && line.back() == ',')
  {
    out.emplace_back();
  }
  return out;
}

double parseNumber(const std::string& text, bool& ok)
{
  ok = false;
  if (text.empty())
  {
    return 0.0;
  }
  std::size_t used = 0;
  double v = 0.0;
  try
  {
    v = std::stod(text, &used);
  }
  catch (const std::exception&)
  {
    return 0.0;
  }
  ok = used == text.size() && std::isfinite(v);
  return v;
}
} // namespace

std::vector<TrackerDriverCsv::Sample> TrackerDriverCsv::parse(const std::string& text,
  const std::string& source)
{
  auto fail = [&source](int line, const std::string& why)
  { throw Error(source, (line > 0 ? "line " + std::to_string(line) + ": " : "") + why); };
  static const std::vector<std::string> names = { "t", "x", "y", "z", "yaw", "pitch", "roll" };
  std::vector<Sample> out;
  std::stringstream in(text);
  std::string raw;
  int lineNo = 0;
  std::size_t columns = 0;
  while (std::getline(in, raw))
  {
    ++lineNo;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    const std::vector<std::string> fields = split(line);
    if (columns == 0)
    {
      std::vector<std::string> lower;
      for (std::string f : fields)
      {
        std::transform(
          f.begin(), f.end(), f.begin(), [](unsigned char c) { return std::tolower(c); });
        lower.push_back(f);
      }
      const bool shortHeader = lower == std::vector<std::string>(names.begin(), names.begin() + 4);
      if (!shortHeader && lower != names)
      {
        fail(
          lineNo, "the header must be 't,x,y,z' or 't,x,y,z,yaw,pitch,roll' (is '" + line + "')");
      }
      columns = lower.size();
      continue;
    }
    if (fields.size() != columns)
    {
      fail(lineNo,
        "expected " + std::to_string(columns) + " values, found " + std::to_string(fields.size()));
    }
    double v[7] = { 0, 0, 0, 0, 0, 0, 0 };
    for (std::size_t k = 0; k < columns; ++k)
    {
      bool ok = false;
      v[k] = parseNumber(fields[k], ok);
      if (!ok)
      {
        fail(lineNo, names[k] + " is not a number ('" + fields[k] + "')");
      }
    }
    if (!out.empty() && !(v[0] > out.back().T))
    {
      std::ostringstream why;
      why << "t must increase from line to line (" << v[0] << " after " << out.back().T << ")";
      fail(lineNo, why.str());
    }
    Sample s;
    s.T = v[0];
    s.Pose.Position = { v[1], v[2], v[3] };
    s.Pose.Yaw = v[4];
    s.Pose.Pitch = v[5];
    s.Pose.Roll = v[6];
    out.push_back(s);
  }
  if (columns == 0)
  {
    fail(0, "empty: expected a header line 't,x,y,z[,yaw,pitch,roll]' and samples");
  }
  if (out.size() < 2)
  {
    fail(0, "a trajectory needs at least two samples (found " + std::to_string(out.size()) + ")");
  }
  return out;
}

HeadPose TrackerDriverCsv::interpolate(const std::vector<Sample>& samples, double elapsed)
{
  if (samples.empty())
  {
    return HeadPose();
  }
  const double t = samples.front().T + std::max(0.0, elapsed);
  auto after = std::upper_bound(
    samples.begin(), samples.end(), t, [](double value, const Sample& s) { return value < s.T; });
  if (after == samples.begin())
  {
    return samples.front().Pose;
  }
  if (after == samples.end())
  {
    return samples.back().Pose;
  }
  const Sample& a = *(after - 1);
  const Sample& b = *after;
  const double f = (t - a.T) / (b.T - a.T);
  HeadPose p;
  for (int k = 0; k < 3; ++k)
  {
    p.Position[k] = a.Pose.Position[k] + f * (b.Pose.Position[k] - a.Pose.Position[k]);
  }
  p.Yaw = a.Pose.Yaw + f * (b.Pose.Yaw - a.Pose.Yaw);
  p.Pitch = a.Pose.Pitch + f * (b.Pose.Pitch - a.Pose.Pitch);
  p.Roll = a.Pose.Roll + f * (b.Pose.Roll - a.Pose.Roll);
  return p;
}

void TrackerDriverCsv::open(const TrackerSpec& spec)
{
  this->close();
  const std::string where = "tracker '" + spec.Text + "'";
  if (spec.Argument.empty())
  {
    throw Error(where, "expected csv:FILE");
  }
  const std::string mode = spec.option("mode", "realtime");
  if (mode != "realtime" && mode != "samples")
  {
    throw Error(where, "mode must be realtime or samples (is '" + mode + "')");
  }
  const std::string loop = spec.option("loop", "0");
  if (loop != "0" && loop != "1")
  {
    throw Error(where, "loop must be 0 or 1 (is '" + loop + "')");
  }
  bool ok = true;
  const double rate = spec.Options.count("rate") ? parseNumber(spec.option("rate"), ok) : 60.0;
  if (!ok || !(rate > 0.0 && rate <= 10000.0))
  {
    throw Error(
      where, "rate must be a number of Hz in (0, 10000] (is '" + spec.option("rate") + "')");
  }
  std::ifstream file(spec.Argument, std::ios::binary);
  if (!file)
  {
    throw Error(spec.Argument, "cannot open the head trajectory (no such file or not readable)");
  }
  std::stringstream text;
  text << file.rdbuf();
  this->Samples = parse(text.str(), spec.Argument);
  this->Realtime = mode == "realtime";
  this->Loop = loop == "1";
  this->Period = 1.0 / rate;
  this->Next = 0;
  this->Ticks = 0;
  this->Done = false;
  this->Start = std::chrono::steady_clock::now();
  this->Open = true;
}

std::optional<TrackerSample> TrackerDriverCsv::poll(double timeoutSeconds)
{
  if (!this->Open || this->finished())
  {
    return std::nullopt;
  }
  const double duration = this->Samples.back().T - this->Samples.front().T;
  if (!this->Realtime)
  {
    if (this->Next >= this->Samples.size())
    {
      this->Next = 0; // loop (finished() said no)
    }
    const Sample& s = this->Samples[this->Next++];
    return TrackerSample{ s.Pose, s.T };
  }
  // Paced: the next tick's pose, if it comes within the timeout.
  using seconds = std::chrono::duration<double>;
  const double due = static_cast<double>(this->Ticks) * this->Period;
  const double now = seconds(std::chrono::steady_clock::now() - this->Start).count();
  if (due > now)
  {
    if (due - now > timeoutSeconds)
    {
      return std::nullopt;
    }
    std::this_thread::sleep_for(seconds(due - now));
  }
  ++this->Ticks;
  double elapsed = std::max(due, now);
  if (this->Loop && duration > 0)
  {
    elapsed = std::fmod(elapsed, duration);
  }
  else if (elapsed >= duration)
  {
    elapsed = duration;
    this->Done = true; // the last pose goes out once
  }
  return TrackerSample{ interpolate(this->Samples, elapsed), this->Samples.front().T + elapsed };
}

void TrackerDriverCsv::close()
{
  this->Open = false;
  this->Done = false;
  this->Samples.clear();
  this->Next = 0;
}

bool TrackerDriverCsv::finished() const
{
  if (!this->Open || this->Loop)
  {
    return false;
  }
  if (!this->Realtime)
  {
    return this->Next >= this->Samples.size();
  }
  return this->Done;
}
} // namespace parallax
