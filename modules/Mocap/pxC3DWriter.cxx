// SPDX-License-Identifier: GPL-3.0-or-later
// The C3D writer: Intel, DEC (VAX floats) or MIPS (big-endian) processor formats, float or
// scaled int16 storage; header + parameter section + data, written atomically.
#include "pxAtomicFile.h"
#include "pxC3DFile.h"
#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

namespace parallax
{
namespace
{
constexpr std::size_t BlockSize = 512;

enum class Proc
{
  Intel,
  Dec,
  Mips
};

/** 16-bit word in the processor's byte order (MIPS big-endian, Intel and DEC little). */
void storeU16(unsigned char* at, long long v, Proc proc)
{
  const auto u = static_cast<std::uint16_t>(v & 0xffff);
  const auto lo = static_cast<unsigned char>(u & 0xff);
  const auto hi = static_cast<unsigned char>(u >> 8);
  at[0] = proc == Proc::Mips ? hi : lo;
  at[1] = proc == Proc::Mips ? lo : hi;
}

/**
 * 32-bit float in the processor's format. DEC: VAX F_floating, the IEEE bit pattern with the
 * exponent 2 higher (the same value) and the 16-bit halves swapped; NaN becomes the VAX
 * reserved operand (sign set, exponent 0), IEEE denormals become 0.
 */
void storeF32(unsigned char* at, double value, Proc proc)
{
  const auto f = static_cast<float>(value);
  std::uint32_t v;
  std::memcpy(&v, &f, 4);
  if (proc == Proc::Intel)
  {
    std::memcpy(at, &v, 4);
    return;
  }
  if (proc == Proc::Mips)
  {
    v = __builtin_bswap32(v);
    std::memcpy(at, &v, 4);
    return;
  }
  const std::uint32_t exponent = (v >> 23) & 0xffu;
  if (std::isnan(f))
  {
    v = 0x80000000u;
  }
  else if (exponent == 0)
  {
    v = 0; // zero and IEEE denormals
  }
  else if (exponent >= 254)
  {
    // |f| >= 2^127 (and infinity) has no VAX F value: the largest one of that sign.
    v = (v & 0x80000000u) | 0x7fffffffu;
  }
  else
  {
    v += 2u << 23;
  }
  at[0] = static_cast<unsigned char>((v >> 16) & 0xff);
  at[1] = static_cast<unsigned char>(v >> 24);
  at[2] = static_cast<unsigned char>(v & 0xff);
  at[3] = static_cast<unsigned char>((v >> 8) & 0xff);
}

void putU16(std::vector<unsigned char>& b, std::size_t at, long long v, Proc proc)
{
  storeU16(&b[at], v, proc);
}

void putF32(std::vector<unsigned char>& b, std::size_t at, double v, Proc proc)
{
  storeF32(&b[at], v, proc);
}

C3DParameter& set(C3DGroup& g, const std::string& name, int type, const std::string& description)
{
  C3DParameter* p = g.find(name);
  if (!p)
  {
    C3DParameter fresh;
    fresh.Name = name;
    fresh.Description = description;
    g.Parameters.push_back(std::move(fresh));
    p = &g.Parameters.back();
  }
  p->Type = type;
  p->Strings.clear();
  p->Values.clear();
  p->Dimensions.clear();
  return *p;
}

void setNumber(C3DGroup& g, const std::string& name, int type, double v, const std::string& d)
{
  C3DParameter& p = set(g, name, type, d);
  p.Values = { v };
}

void setNumbers(C3DGroup& g,
  const std::string& name,
  int type,
  const std::vector<double>& v,
  const std::string& d)
{
  C3DParameter& p = set(g, name, type, d);
  p.Values = v;
  p.Dimensions = { static_cast<int>(v.size()) };
}

void setStrings(C3DGroup& g,
  const std::string& name,
  const std::vector<std::string>& v,
  const std::string& d)
{
  C3DParameter& p = set(g, name, -1, d);
  std::size_t length = 1;
  for (const auto& s : v)
  {
    length = std::max(length, s.size());
  }
  p.Strings = v;
  p.Dimensions = { static_cast<int>(std::min<std::size_t>(length, 255)),
    static_cast<int>(v.size()) };
}

/** LABELS, LABELS2, ... (255 per parameter); stale higher-numbered ones are removed. */
void setNumberedStrings(C3DGroup& g,
  const std::string& name,
  const std::vector<std::string>& v,
  const std::string& d)
{
  std::size_t part = 0;
  for (std::size_t begin = 0; begin < v.size() || part == 0; begin += 255, ++part)
  {
    const std::size_t end = std::min(v.size(), begin + 255);
    const std::string n = part == 0 ? name : name + std::to_string(part + 1);
    setStrings(g,
      n,
      std::vector<std::string>(
        v.begin() + static_cast<long>(begin), v.begin() + static_cast<long>(end)),
      d);
  }
  for (std::size_t i = part + 1;; ++i)
  {
    const std::string n = name + std::to_string(i);
    auto it = std::find_if(
      g.Parameters.begin(), g.Parameters.end(), [&](const C3DParameter& p) { return p.Name == n; });
    if (it == g.Parameters.end())
    {
      break;
    }
    g.Parameters.erase(it);
  }
}

/** The existing LABELS, LABELS2, ... of g, concatenated. */
std::vector<std::string> existingStrings(const C3DGroup& g, const std::string& name)
{
  std::vector<std::string> all;
  if (const C3DParameter* p = g.find(name))
  {
    all = p->Strings;
  }
  for (int i = 2;; ++i)
  {
    const C3DParameter* p = g.find(name + std::to_string(i));
    if (!p)
    {
      break;
    }
    all.insert(all.end(), p->Strings.begin(), p->Strings.end());
  }
  return all;
}

/**
 * Files often list more entries than are used (LABELS for 32 channels, 16 used): the writer
 * replaces the used ones and keeps the unused tail, so no parameter content is lost.
 */
template<typename T>
std::vector<T> withTail(std::vector<T> fresh, const std::vector<T>& existing)
{
  for (std::size_t i = fresh.size(); i < existing.size(); ++i)
  {
    fresh.push_back(existing[i]);
  }
  return fresh;
}

void setNumberedStringsKeepingTail(C3DGroup& g,
  const std::string& name,
  std::vector<std::string> v,
  const std::string& d,
  bool dropEmptyTail = false)
{
  // Descriptions and units: trailing empty entries are padding of the reader, not content.
  while (dropEmptyTail && !v.empty() && v.back().empty())
  {
    v.pop_back();
  }
  setNumberedStrings(g, name, withTail(v, existingStrings(g, name)), d);
}

void setNumbersKeepingTail(C3DGroup& g,
  const std::string& name,
  int type,
  const std::vector<double>& v,
  const std::string& d)
{
  const C3DParameter* p = g.find(name);
  setNumbers(g, name, type, p ? withTail(v, p->Values) : v, d);
}

void appendRecordHead(std::vector<unsigned char>& out,
  const std::string& path,
  const std::string& name,
  bool locked,
  int id)
{
  if (name.empty() || name.size() > 127)
  {
    throw Error(
      path, "cannot write the C3D parameter or group name '" + name + "' (1 to 127 characters)");
  }
  const auto n = static_cast<signed char>(
    locked ? -static_cast<int>(name.size()) : static_cast<int>(name.size()));
  out.push_back(static_cast<unsigned char>(n));
  out.push_back(static_cast<unsigned char>(static_cast<signed char>(id)));
  out.insert(out.end(), name.begin(), name.end());
  out.push_back(0); // offset, patched later
  out.push_back(0);
}

void appendDescription(std::vector<unsigned char>& out, const std::string& d)
{
  const std::size_t n = std::min<std::size_t>(d.size(), 255);
  out.push_back(static_cast<unsigned char>(n));
  out.insert(out.end(), d.begin(), d.begin() + static_cast<long>(n));
}

std::vector<unsigned char> parameterSection(const std::string& path,
  const C3DFile& file,
  std::size_t& blocks,
  Proc proc)
{
  // The 4th byte names the processor: 84 Intel, 85 DEC, 86 MIPS.
  std::vector<unsigned char> out = {
    1, 0x50, 0, static_cast<unsigned char>(84 + static_cast<int>(proc))
  };
  std::size_t lastOffset = 0;
  auto finish = [&](std::size_t offsetAt)
  {
    lastOffset = offsetAt;
    const std::size_t distance = out.size() - offsetAt;
    if (distance > 32767)
    {
      throw Error(path, "a C3D parameter record is larger than 32 KB");
    }
    putU16(out, offsetAt, static_cast<long long>(distance), proc);
  };
  if (file.Groups.size() > 127)
  {
    throw Error(path, "too many parameter groups for C3D (at most 127)");
  }
  for (std::size_t gi = 0; gi < file.Groups.size(); ++gi)
  {
    const C3DGroup& g = file.Groups[gi];
    const int id = static_cast<int>(gi + 1);
    appendRecordHead(
      out, path, g.Name.empty() ? "GROUP" + std::to_string(id) : g.Name, g.Locked, -id);
    const std::size_t at = out.size() - 2;
    appendDescription(out, g.Description);
    finish(at);
    for (const C3DParameter& p : g.Parameters)
    {
      appendRecordHead(out, path, p.Name, p.Locked, id);
      const std::size_t pat = out.size() - 2;
      out.push_back(static_cast<unsigned char>(static_cast<signed char>(p.Type)));
      std::vector<int> dims = p.Dimensions;
      if (p.Type == -1)
      {
        std::size_t length = 0;
        for (const auto& s : p.Strings)
        {
          length = std::max(length, s.size());
        }
        if (!dims.empty())
        {
          length = std::max(length, static_cast<std::size_t>(dims[0]));
        }
        length = std::min<std::size_t>(length, 255);
        if (dims.size() <= 1 && p.Strings.size() <= 1)
        {
          dims = { static_cast<int>(length) };
        }
        else
        {
          std::size_t rest = 1;
          for (std::size_t d = 1; d < dims.size(); ++d)
          {
            rest *= static_cast<std::size_t>(dims[d]);
          }
          if (dims.size() < 2 || rest != p.Strings.size())
          {
            dims = { static_cast<int>(length), static_cast<int>(p.Strings.size()) };
          }
          dims[0] = static_cast<int>(length);
        }
      }
      else if (p.elementCount() != p.Values.size())
      {
        dims = p.Values.size() == 1 ? std::vector<int>{}
                                    : std::vector<int>{ static_cast<int>(p.Values.size()) };
      }
      for (int d : dims)
      {
        if (d < 0 || d > 255)
        {
          throw Error(path,
            "C3D parameter " + g.Name + ":" + p.Name + " has a dimension of " + std::to_string(d) +
              " (at most 255)");
        }
      }
      out.push_back(static_cast<unsigned char>(dims.size()));
      for (int d : dims)
      {
        out.push_back(static_cast<unsigned char>(d));
      }
      if (p.Type == -1)
      {
        const std::size_t length = dims.empty() ? 1 : static_cast<std::size_t>(dims[0]);
        std::size_t rows = 1;
        for (std::size_t d = 1; d < dims.size(); ++d)
        {
          rows *= static_cast<std::size_t>(dims[d]);
        }
        for (std::size_t r = 0; r < rows; ++r)
        {
          std::string s = r < p.Strings.size() ? p.Strings[r] : std::string();
          s.resize(length, ' ');
          out.insert(out.end(), s.begin(), s.end());
        }
      }
      else
      {
        for (double v : p.Values)
        {
          if (p.Type == 1)
          {
            out.push_back(
              static_cast<unsigned char>(static_cast<long long>(std::llround(v)) & 0xff));
          }
          else if (p.Type == 2)
          {
            out.push_back(0);
            out.push_back(0);
            putU16(out, out.size() - 2, std::llround(v), proc);
          }
          else
          {
            out.resize(out.size() + 4);
            putF32(out, out.size() - 4, v, proc);
          }
        }
      }
      appendDescription(out, p.Description);
      finish(pat);
    }
  }
  if (lastOffset)
  {
    putU16(out, lastOffset, 0, proc);
  }
  out.push_back(0);
  out.push_back(0);
  blocks = (out.size() + BlockSize - 1) / BlockSize;
  if (blocks > 255)
  {
    throw Error(path, "the C3D parameter section would exceed 255 blocks");
  }
  out.resize(blocks * BlockSize, 0);
  out[2] = static_cast<unsigned char>(blocks);
  return out;
}
} // namespace

void writeC3D(const std::string& path, const C3DFile& input, const C3DWriteOptions& options)
{
  Proc proc = Proc::Intel;
  if (options.Processor == "dec")
  {
    proc = Proc::Dec;
  }
  else if (options.Processor == "mips")
  {
    proc = Proc::Mips;
  }
  else if (options.Processor != "intel")
  {
    throw Error(path,
      "cannot write C3D: unknown processor type '" + options.Processor + "' (intel, dec or mips)");
  }
  const bool floats = options.FloatStorage;
  C3DFile file = input; // parameters are brought in line with the data on a copy
  const MarkerTrial& trial = file.Points;
  const std::size_t points = trial.markerCount();
  const std::size_t frames = trial.Frames;
  const std::size_t channels = file.analogChannelCount();
  const std::size_t perFrame = channels ? std::max<std::size_t>(file.AnalogSamplesPerFrame, 1) : 1;
  if (trial.Positions.size() != frames * points * 3)
  {
    throw Error(path, "cannot write C3D: the marker array does not match frames x markers");
  }
  if (file.Analog.size() != frames * perFrame * channels)
  {
    throw Error(path,
      "cannot write C3D: the analog array does not match frames x samples x "
      "channels");
  }
  if (points > 65535 || channels * perFrame > 65535)
  {
    throw Error(path, "cannot write C3D: more than 65535 points or analog words per frame");
  }
  double scale = file.PointScale > 0.0 ? file.PointScale : 1.0;
  if (!floats)
  {
    // int16: every coordinate must be a count in [-32767, 32767].
    double largest = 0.0;
    for (float v : trial.Positions)
    {
      if (std::isfinite(v))
      {
        largest = std::max(largest, std::abs(static_cast<double>(v)));
      }
    }
    if (options.Scale > 0.0)
    {
      scale = options.Scale;
      if (largest / scale > 32767.0)
      {
        throw Error(path,
          "cannot write C3D as int16: a coordinate of " + std::to_string(largest) +
            " does not fit 16 bits with the scale " + std::to_string(scale));
      }
    }
    else if (!(file.PointScale > 0.0) || largest / file.PointScale > 32767.0)
    {
      scale = largest > 0.0 ? largest / 32767.0 : 1.0;
    }
  }

  const long long first = std::max<long long>(trial.FirstFrame, 1);
  const long long last = first + static_cast<long long>(frames) - 1;

  std::vector<const C3DEvent*> headerEvents;
  std::vector<const C3DEvent*> groupEvents;
  for (const auto& e : file.Events)
  {
    (e.FromHeader ? headerEvents : groupEvents).push_back(&e);
  }
  // Create every group first: later ensureGroup calls would move the groups in memory.
  for (const char* name : { "POINT", "ANALOG", "TRIAL" })
  {
    file.ensureGroup(name);
  }
  const C3DRotations& rotations = file.Rotations;
  const std::size_t rotationCount = rotations.count();
  const std::size_t ratio = std::max<std::size_t>(1, rotations.Ratio);
  if (rotationCount > 0)
  {
    if (rotations.Matrices.size() != frames * ratio * rotationCount * 16 ||
        rotations.Reliability.size() != frames * ratio * rotationCount)
    {
      throw Error(
        path, "cannot write C3D: the rotation arrays do not match frames x ratio x rotations");
    }
    file.ensureGroup("ROTATION");
  }
  const bool writeEventGroup = !groupEvents.empty() || file.group("EVENT");
  if (writeEventGroup)
  {
    file.ensureGroup("EVENT");
  }
  C3DGroup& point = *file.group("POINT");
  setNumber(point, "USED", 2, static_cast<double>(points), "Number of 3D points");
  setNumber(point, "SCALE", 4, floats ? -scale : scale, "3D scale factor (negative: float)");
  setNumber(point, "RATE", 4, trial.Rate, "3D frame rate (Hz)");
  setNumber(point,
    "FRAMES",
    2,
    static_cast<double>(std::min<std::size_t>(frames, 65535)),
    "Number of frames");
  setNumberedStringsKeepingTail(point, "LABELS", trial.Labels, "Point labels");
  std::vector<std::string> descriptions = trial.Descriptions;
  descriptions.resize(points);
  setNumberedStringsKeepingTail(point, "DESCRIPTIONS", descriptions, "Point descriptions", true);
  setStrings(point, "UNITS", { trial.Units.empty() ? std::string("mm") : trial.Units }, "3D units");
  point.find("UNITS")->Dimensions = { static_cast<int>(
    std::max<std::size_t>(trial.Units.size(), 1)) };

  C3DGroup& analog = *file.group("ANALOG");
  setNumber(analog, "USED", 2, static_cast<double>(channels), "Number of analog channels");
  setNumber(analog, "RATE", 4, trial.Rate * static_cast<double>(perFrame), "Analog rate (Hz)");
  setNumber(analog, "GEN_SCALE", 4, file.AnalogGeneralScale, "General scale factor");
  std::vector<double> scales(channels, 1.0);
  std::vector<double> offsets(channels, 0.0);
  for (std::size_t c = 0; c < channels; ++c)
  {
    if (c < file.AnalogScales.size())
    {
      scales[c] = file.AnalogScales[c];
    }
    if (c < file.AnalogOffsets.size())
    {
      offsets[c] = std::round(file.AnalogOffsets[c]);
    }
  }
  if (!floats && channels > 0)
  {
    // int16: a channel whose raw counts would leave [-32767, 32767] gets a larger scale.
    const double gen = file.AnalogGeneralScale != 0.0 ? file.AnalogGeneralScale : 1.0;
    for (std::size_t c = 0; c < channels; ++c)
    {
      double largestRaw = 0.0;
      double largest = 0.0;
      const double factor = scales[c] * gen;
      for (std::size_t i = c; i < file.Analog.size(); i += channels)
      {
        const double v = file.Analog[i];
        if (std::isfinite(v))
        {
          largest = std::max(largest, std::abs(v));
          largestRaw =
            std::max(largestRaw, std::abs(factor != 0.0 ? v / factor + offsets[c] : offsets[c]));
        }
      }
      if (largestRaw > 32767.0 || factor == 0.0)
      {
        scales[c] = largest > 0.0 ? largest / (32767.0 * gen) : 1.0;
        offsets[c] = 0.0;
      }
    }
  }
  setNumbersKeepingTail(analog, "SCALE", 4, scales, "Channel scale factors");
  setNumbersKeepingTail(analog, "OFFSET", 2, offsets, "Channel offsets");
  setNumberedStringsKeepingTail(analog, "LABELS", file.AnalogLabels, "Channel labels");
  std::vector<std::string> ad = file.AnalogDescriptions;
  ad.resize(channels);
  setNumberedStringsKeepingTail(analog, "DESCRIPTIONS", ad, "Channel descriptions", true);
  std::vector<std::string> au = file.AnalogUnits;
  au.resize(channels);
  setNumberedStringsKeepingTail(analog, "UNITS", au, "Channel units", true);
  if (C3DParameter* format = analog.find("FORMAT"))
  {
    format->Strings = { "SIGNED" };
    format->Dimensions = { 6 };
  }

  C3DGroup& trialGroup = *file.group("TRIAL");
  setNumbers(trialGroup,
    "ACTUAL_START_FIELD",
    2,
    { static_cast<double>(first & 0xffff), static_cast<double>(first >> 16) },
    "First frame (low word, high word)");
  setNumbers(trialGroup,
    "ACTUAL_END_FIELD",
    2,
    { static_cast<double>(last & 0xffff), static_cast<double>(last >> 16) },
    "Last frame (low word, high word)");

  if (headerEvents.size() > 18)
  {
    throw Error(path, "cannot write C3D: more than 18 header events");
  }
  if (writeEventGroup)
  {
    C3DGroup& event = *file.group("EVENT");
    setNumber(event, "USED", 2, static_cast<double>(groupEvents.size()), "Number of events");
    std::vector<double> times;
    std::vector<std::string> labels;
    std::vector<std::string> contexts;
    std::vector<std::string> descs;
    for (const C3DEvent* e : groupEvents)
    {
      const double minutes = std::floor(e->Time / 60.0);
      times.push_back(minutes);
      times.push_back(e->Time - minutes * 60.0);
      labels.push_back(e->Label);
      contexts.push_back(e->Context);
      descs.push_back(e->Description);
    }
    C3DParameter& t = set(event, "TIMES", 4, "Event times (minutes, seconds)");
    t.Values = times;
    t.Dimensions = { 2, static_cast<int>(groupEvents.size()) };
    setStrings(event, "LABELS", labels, "Event labels");
    setStrings(event, "CONTEXTS", contexts, "Event contexts");
    setStrings(event, "DESCRIPTIONS", descs, "Event descriptions");
  }

  C3DGroup* rotationGroup = file.group("ROTATION");
  if (rotationGroup && rotationCount == 0)
  {
    // Parameters without samples (nothing to write): no rotations in the new file.
    setNumber(*rotationGroup, "USED", 2, 0.0, "Number of rotations");
  }
  else if (rotationGroup)
  {
    setNumber(*rotationGroup, "USED", 2, static_cast<double>(rotationCount), "Number of rotations");
    setNumber(*rotationGroup, "RATIO", 2, static_cast<double>(ratio), "Rotation samples per frame");
    setNumber(
      *rotationGroup, "RATE", 4, trial.Rate * static_cast<double>(ratio), "Rotation rate (Hz)");
    setNumberedStringsKeepingTail(*rotationGroup, "LABELS", rotations.Labels, "Rotation labels");
    std::vector<std::string> rd = rotations.Descriptions;
    rd.resize(rotationCount);
    setNumberedStringsKeepingTail(
      *rotationGroup, "DESCRIPTIONS", rd, "Rotation descriptions", true);
    setNumber(*rotationGroup, "DATA_START", 2, 0.0, "First block of the rotation data");
  }

  // The data start is known only once the parameter section is laid out; it does not change
  // the section's size (a fixed-size int16).
  setNumber(point, "DATA_START", 2, 0.0, "First block of the 3D data");
  std::size_t blocks = 0;
  parameterSection(path, file, blocks, proc);
  const std::size_t dataStart = 2 + blocks;
  if (dataStart > 65535)
  {
    throw Error(path, "cannot write C3D: the data start block exceeds 65535");
  }
  setNumber(*file.group("POINT"),
    "DATA_START",
    2,
    static_cast<double>(dataStart),
    "First block of the 3D data");
  const std::size_t word = floats ? 4 : 2;
  const std::size_t frameWords = 4 * points + channels * perFrame;
  const std::size_t pointBlocks = (frames * frameWords * word + BlockSize - 1) / BlockSize;
  if (rotationCount > 0)
  {
    const std::size_t rotationStart = dataStart + pointBlocks;
    if (rotationStart > 65535)
    {
      throw Error(path, "cannot write C3D: the rotation data would start beyond block 65535");
    }
    setNumber(*file.group("ROTATION"),
      "DATA_START",
      2,
      static_cast<double>(rotationStart),
      "First block of the rotation data");
  }
  const std::vector<unsigned char> params = parameterSection(path, file, blocks, proc);

  std::vector<unsigned char> header(BlockSize, 0);
  header[0] = 2;
  header[1] = 0x50;
  putU16(header, 2, static_cast<long long>(points), proc);
  putU16(header, 4, static_cast<long long>(channels * perFrame), proc);
  putU16(header, 6, std::min<long long>(first, 65535), proc);
  putU16(header, 8, std::min<long long>(last, 65535), proc);
  putU16(header, 10, file.MaxInterpolationGap, proc);
  putF32(header, 12, floats ? -scale : scale, proc);
  putU16(header, 16, static_cast<long long>(dataStart), proc);
  putU16(header, 18, static_cast<long long>(perFrame), proc);
  putF32(header, 20, trial.Rate, proc);
  if (!headerEvents.empty())
  {
    putU16(header, 298, 12345, proc);
    putU16(header, 300, static_cast<long long>(headerEvents.size()), proc);
    for (std::size_t i = 0; i < headerEvents.size(); ++i)
    {
      putF32(header, 304 + 4 * i, headerEvents[i]->Time, proc);
      header[376 + i] = headerEvents[i]->Displayed ? 0 : 1;
      std::string label = headerEvents[i]->Label;
      label.resize(4, ' ');
      std::memcpy(&header[396 + 4 * i], label.data(), 4);
    }
  }

  writeFileAtomically(path,
    [&](const std::string& temp)
    {
      std::unique_ptr<FILE, int (*)(FILE*)> out(std::fopen(temp.c_str(), "wb"), &std::fclose);
      if (!out)
      {
        throw Error(path, "cannot create the temporary file");
      }
      bool ok = std::fwrite(header.data(), 1, header.size(), out.get()) == header.size() &&
                std::fwrite(params.data(), 1, params.size(), out.get()) == params.size();
      std::vector<unsigned char> frame(frameWords * word);
      std::vector<double> factor(channels);
      for (std::size_t c = 0; c < channels; ++c)
      {
        factor[c] = scales[c] * file.AnalogGeneralScale;
      }
      auto put = [&](unsigned char* at, double v)
      {
        if (floats)
        {
          storeF32(at, v, proc);
        }
        else
        {
          storeU16(at, std::clamp<long long>(std::llround(v), -32768, 32767), proc);
        }
      };
      const bool masks = file.CameraMasks.size() == frames * points;
      std::size_t written = 0;
      for (std::size_t f = 0; ok && f < frames; ++f)
      {
        unsigned char* w = frame.data();
        for (std::size_t m = 0; m < points; ++m, w += 4 * word)
        {
          const float* p = trial.position(f, m);
          const bool valid = !std::isnan(p[0]) && !std::isnan(p[1]) && !std::isnan(p[2]);
          const float r = trial.Residuals.empty() ? 0.0f : trial.Residuals[f * points + m];
          if (!valid || r < 0.0f)
          {
            put(w, 0.0);
            put(w + word, 0.0);
            put(w + 2 * word, 0.0);
            put(w + 3 * word, -1.0);
            continue;
          }
          const long residual = std::clamp(std::lround(r / scale), 0L, 255L);
          // int16: the 8th camera bit would make the word negative (invalid).
          const long mask =
            masks ? static_cast<long>(file.CameraMasks[f * points + m]) & (floats ? 0xff : 0x7f)
                  : 0L;
          const double factorPoint = floats ? 1.0 : 1.0 / scale;
          for (int k = 0; k < 3; ++k)
          {
            put(w + static_cast<std::size_t>(k) * word, static_cast<double>(p[k]) * factorPoint);
          }
          put(w + 3 * word, static_cast<double>((mask << 8) | residual));
        }
        const float* a = file.Analog.data() + f * perFrame * channels;
        for (std::size_t i = 0; i < perFrame * channels; ++i, w += word)
        {
          const std::size_t c = i % channels;
          const double v = a[i];
          put(w, factor[c] != 0.0 ? v / factor[c] + offsets[c] : offsets[c]);
        }
        ok = std::fwrite(frame.data(), 1, frame.size(), out.get()) == frame.size();
        written += frame.size();
      }
      if (rotationCount > 0)
      {
        // The point data is padded to its blocks; the rotations follow at ROTATION:DATA_START.
        const std::size_t pad = (BlockSize - written % BlockSize) % BlockSize;
        const std::vector<unsigned char> zeros(pad, 0);
        ok = ok && std::fwrite(zeros.data(), 1, pad, out.get()) == pad;
        written = 0;
        std::vector<unsigned char> sample(rotationCount * 17 * 4);
        for (std::size_t s = 0; ok && s < frames * ratio; ++s)
        {
          unsigned char* w = sample.data();
          for (std::size_t r = 0; r < rotationCount; ++r, w += 17 * 4)
          {
            const float* m = rotations.matrix(s, r);
            const float reliability = rotations.Reliability[s * rotationCount + r];
            for (std::size_t column = 0; column < 4; ++column)
            {
              for (std::size_t row = 0; row < 4; ++row)
              {
                // Invalid samples: NaN as ezc3d writes them; VAX floats have no NaN (the
                // reserved operand is no number to other readers), so DEC gets 0.
                storeF32(w + 4 * (4 * column + row),
                  reliability >= 0.0f ? static_cast<double>(m[4 * row + column])
                  : proc == Proc::Dec ? 0.0
                                      : std::numeric_limits<double>::quiet_NaN(),
                  proc);
              }
            }
            storeF32(w + 64, reliability >= 0.0f ? reliability : -1.0f, proc);
          }
          ok = std::fwrite(sample.data(), 1, sample.size(), out.get()) == sample.size();
          written += sample.size();
        }
      }
      const std::size_t pad = (BlockSize - written % BlockSize) % BlockSize;
      const std::vector<unsigned char> zeros(pad, 0);
      ok = ok && std::fwrite(zeros.data(), 1, pad, out.get()) == pad;
      if (!ok || std::fflush(out.get()) != 0)
      {
        throw Error(path, "write failed (disk full?)");
      }
    });
}
} // namespace parallax
