// SPDX-License-Identifier: GPL-3.0-or-later
// The C3D reader: header, parameter section and the point/analog data, for the three
// processor types, straight from a memory mapping of the file (no intermediate copy).
#include "pxC3DFile.h"
#include "pxError.h"
#include "pxMappedFile.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

namespace parallax
{
namespace
{
constexpr std::size_t BlockSize = 512;
constexpr float NaN = std::numeric_limits<float>::quiet_NaN();

enum class Processor
{
  Intel,
  Dec,
  Mips
};

inline std::uint16_t loadU16(const unsigned char* p, Processor proc)
{
  return proc == Processor::Mips ? static_cast<std::uint16_t>((p[0] << 8) | p[1])
                                 : static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

inline std::int16_t loadI16(const unsigned char* p, Processor proc)
{
  return static_cast<std::int16_t>(loadU16(p, proc));
}

inline float decFloat(const unsigned char* p)
{
  // VAX F_floating: 16-bit words in little-endian order with the high word first; the
  // layout is IEEE-like (sign, 8-bit exponent, 23-bit fraction) with the value 4x smaller.
  std::uint32_t v = (static_cast<std::uint32_t>(p[1]) << 24) |
                    (static_cast<std::uint32_t>(p[0]) << 16) |
                    (static_cast<std::uint32_t>(p[3]) << 8) | p[2];
  const std::uint32_t exponent = (v >> 23) & 0xffu;
  if (exponent == 0)
  {
    return (v & 0x80000000u) ? NaN : 0.0f; // sign set with exponent 0: VAX reserved operand
  }
  if (exponent > 2)
  {
    v -= 2u << 23;
    float f;
    std::memcpy(&f, &v, 4);
    return f;
  }
  const double mantissa = 1.0 + static_cast<double>(v & 0x7fffffu) / 8388608.0;
  const double value = std::ldexp(mantissa, static_cast<int>(exponent) - 129);
  return static_cast<float>((v & 0x80000000u) ? -value : value);
}

inline float loadF32(const unsigned char* p, Processor proc)
{
  if (proc == Processor::Dec)
  {
    return decFloat(p);
  }
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if (proc == Processor::Mips)
  {
    v = __builtin_bswap32(v);
  }
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}

std::string trimmed(const char* p, std::size_t n)
{
  std::size_t end = n;
  while (end > 0 && (p[end - 1] == ' ' || p[end - 1] == '\0'))
  {
    --end;
  }
  std::size_t begin = 0;
  while (begin < end && p[begin] == ' ')
  {
    ++begin;
  }
  return std::string(p + begin, end - begin);
}

std::string number(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

/** The parser state for one file. */
class Reader
{
public:
  Reader(const MappedFile& map, const C3DReadOptions& options, C3DFile& file)
    : Map(map)
    , Options(options)
    , File(file)
    , Bytes(map.data())
    , Size(map.size())
  {
  }

  void run();

private:
  [[noreturn]] void fail(const std::string& reason) const { throw Error(this->Map.path(), reason); }
  void warn(const std::string& quirk, const std::string& text)
  {
    this->File.Warnings.push_back(quirk + ": " + text);
  }
  void readParameters(std::size_t base);
  std::vector<std::string> strings(const std::string& group, const std::string& name) const;
  std::vector<std::string> numberedStrings(const std::string& group, const std::string& name) const;
  void readHeaderEvents();
  void readEventGroup();
  void layoutAndDecode();
  void readRotations();
  template<Processor P, bool Float>
  void decode(std::size_t dataOffset,
    std::size_t frameBytes,
    std::size_t points,
    std::size_t analogWords,
    std::size_t channels,
    bool unsignedAnalog);

  const MappedFile& Map;
  const C3DReadOptions& Options;
  C3DFile& File;
  const unsigned char* Bytes;
  std::size_t Size;
  Processor Proc = Processor::Intel;
};

void Reader::run()
{
  if (this->Size == 0)
  {
    this->fail("file is empty (a C3D file starts with a 512-byte header)");
  }
  if (this->Size < BlockSize)
  {
    this->fail(
      "not a C3D file: " + std::to_string(this->Size) + " bytes, shorter than the 512-byte header");
  }
  if (this->Bytes[1] != 0x50)
  {
    std::ostringstream s;
    s << "not a C3D file: byte 2 of the header is 0x" << std::hex
      << static_cast<int>(this->Bytes[1]) << ", expected 0x50";
    this->fail(s.str());
  }
  const std::size_t paramBlock = this->Bytes[0];
  if (paramBlock == 0)
  {
    this->fail("the header gives parameter block 0");
  }
  const std::size_t base = (paramBlock - 1) * BlockSize;
  if (base + BlockSize > this->Size)
  {
    this->fail("truncated: the parameter section at block " + std::to_string(paramBlock) +
               " lies beyond the end of the file (" + std::to_string(this->Size) + " bytes)");
  }
  const int processor = this->Bytes[base + 3];
  switch (processor)
  {
    case 84:
      this->Proc = Processor::Intel;
      this->File.Processor = "intel";
      break;
    case 85:
      this->Proc = Processor::Dec;
      this->File.Processor = "dec";
      break;
    case 86:
      this->Proc = Processor::Mips;
      this->File.Processor = "mips";
      break;
    default:
      this->fail("unknown processor type " + std::to_string(processor) +
                 " in the parameter section (expected 84 Intel, 85 DEC or 86 MIPS)");
  }
  this->readParameters(base);
  this->readHeaderEvents();
  this->readEventGroup();
  this->layoutAndDecode();
  this->readRotations();
}

void Reader::readRotations()
{
  C3DFile& file = this->File;
  const C3DGroup* g = file.group("ROTATION");
  if (!g)
  {
    return;
  }
  const C3DParameter* used = g->find("USED");
  const C3DParameter* start = g->find("DATA_START");
  const std::size_t count = used ? static_cast<std::size_t>(used->unsignedValue()) : 0;
  if (count == 0)
  {
    this->warn("rotation-group", "the ROTATION group has no USED rotations; nothing decoded");
    return;
  }
  if (!start || start->unsignedValue() < 1)
  {
    this->warn("rotation-group",
      "the ROTATION group has " + std::to_string(count) +
        " rotations but no DATA_START; its samples are not decoded");
    return;
  }
  C3DRotations& rot = file.Rotations;
  const double pointRate = file.Points.Rate;
  std::size_t ratio = 1;
  if (const C3DParameter* r = g->find("RATIO"); r && r->value() >= 1.0)
  {
    ratio = static_cast<std::size_t>(std::lround(r->value()));
  }
  else if (const C3DParameter* rate = g->find("RATE");
           rate && rate->value() > 0.0 && pointRate > 0.0)
  {
    ratio = std::max<long>(1, std::lround(rate->value() / pointRate));
  }
  rot.Ratio = ratio;
  rot.Rate = pointRate * static_cast<double>(ratio);
  rot.Labels = this->numberedStrings("ROTATION", "LABELS");
  rot.Descriptions = this->numberedStrings("ROTATION", "DESCRIPTIONS");
  if (rot.Labels.size() > count)
  {
    rot.Labels.resize(count);
  }
  for (std::size_t i = rot.Labels.size(); i < count; ++i)
  {
    rot.Labels.push_back("R" + std::to_string(i + 1));
  }
  rot.Descriptions.resize(count);
  std::size_t samples = file.Points.Frames * ratio;
  const std::size_t offset = (static_cast<std::size_t>(start->unsignedValue()) - 1) * BlockSize;
  constexpr std::size_t MatrixBytes = 17 * 4; // 16 floats and the reliability
  const std::size_t available =
    offset < this->Size ? (this->Size - offset) / (count * MatrixBytes) : 0;
  if (available < samples)
  {
    this->warn("rotation-truncated",
      "the ROTATION data at block " + std::to_string(start->unsignedValue()) + " holds " +
        std::to_string(available) + " of " + std::to_string(samples) +
        " samples; the rest are invalid");
  }
  rot.Samples = samples;
  this->warn("rotation-group",
    "the file has a non-standard ROTATION group (6-DoF data): " + std::to_string(count) +
      " 4x4 matrices x " + std::to_string(ratio) + " per frame at " + number(rot.Rate) +
      " Hz, decoded from block " + std::to_string(start->unsignedValue()));
  if (this->Options.ParametersOnly)
  {
    return;
  }
  rot.Matrices.assign(samples * count * 16, NaN);
  rot.Reliability.assign(samples * count, -1.0f);
  samples = std::min(samples, available);
  const unsigned char* p = this->Bytes + offset;
  for (std::size_t s = 0; s < samples; ++s)
  {
    for (std::size_t r = 0; r < count; ++r, p += MatrixBytes)
    {
      const float reliability = loadF32(p + 64, this->Proc);
      const std::size_t i = s * count + r;
      rot.Reliability[i] = std::isnan(reliability) ? -1.0f : reliability;
      if (!(reliability >= 0.0f))
      {
        continue; // invalid: NaN
      }
      float* m = &rot.Matrices[i * 16];
      for (std::size_t column = 0; column < 4; ++column)
      {
        for (std::size_t row = 0; row < 4; ++row)
        {
          m[4 * row + column] = loadF32(p + 4 * (4 * column + row), this->Proc);
        }
      }
    }
  }
}

void Reader::readParameters(std::size_t base)
{
  std::size_t blocks = this->Bytes[base + 2];
  std::size_t end = base + blocks * BlockSize;
  if (blocks == 0 || end > this->Size)
  {
    this->warn("parameter-block-count",
      "the parameter section claims " + std::to_string(blocks) +
        " blocks; reading to the end of the file");
    end = this->Size;
  }
  struct Pending
  {
    int GroupId;
    C3DParameter Parameter;
  };
  std::vector<Pending> parameters;
  std::map<int, C3DGroup> groups;
  std::vector<int> groupOrder;
  std::size_t pos = base + 4;
  while (pos + 2 <= end)
  {
    const auto nameLength = static_cast<signed char>(this->Bytes[pos]);
    const auto id = static_cast<signed char>(this->Bytes[pos + 1]);
    if (nameLength == 0 || id == 0)
    {
      break;
    }
    const std::size_t n = static_cast<std::size_t>(std::abs(static_cast<int>(nameLength)));
    const std::size_t offsetPos = pos + 2 + n;
    if (offsetPos + 2 > end)
    {
      this->fail("parameter record at byte " + std::to_string(pos) +
                 " runs past the end of the parameter section");
    }
    const std::string name = trimmed(reinterpret_cast<const char*>(this->Bytes + pos + 2), n);
    const std::int16_t offset = loadI16(this->Bytes + offsetPos, this->Proc);
    const bool last = offset == 0;
    const std::size_t next = offsetPos + static_cast<std::size_t>(std::max<int>(offset, 0));
    if (offset < 0 || (!last && next > end) || (!last && offset < 2))
    {
      this->fail("bad parameter offset " + std::to_string(offset) + " in record '" + name +
                 "' at byte " + std::to_string(pos) + " (points outside the parameter section)");
    }
    const std::size_t recordEnd = last ? end : next;
    std::size_t p = offsetPos + 2;
    auto description = [&](const std::string& what) -> std::string
    {
      if (p >= recordEnd)
      {
        this->warn("missing-description-length",
          what + " has no description-length byte (the next record starts right after its data)");
        return {};
      }
      const std::size_t length = this->Bytes[p];
      if (p + 1 + length > recordEnd)
      {
        this->warn("bad-description-length", what + ": description runs past its record");
        return {};
      }
      return trimmed(reinterpret_cast<const char*>(this->Bytes + p + 1), length);
    };
    if (id < 0)
    {
      C3DGroup& g = groups[-id];
      if (std::find(groupOrder.begin(), groupOrder.end(), -id) == groupOrder.end())
      {
        groupOrder.push_back(-id);
      }
      g.Name = name;
      g.Id = -id;
      g.Locked = nameLength < 0;
      g.Description = description("group " + name);
    }
    else
    {
      C3DParameter param;
      param.Name = name;
      param.Locked = nameLength < 0;
      if (p + 2 > recordEnd)
      {
        this->fail("parameter '" + name + "' at byte " + std::to_string(pos) +
                   " is cut off before its type and dimensions");
      }
      param.Type = static_cast<signed char>(this->Bytes[p]);
      const std::size_t dims = this->Bytes[p + 1];
      if (param.Type != -1 && param.Type != 1 && param.Type != 2 && param.Type != 4)
      {
        this->fail(
          "parameter '" + name + "' has the unknown data type " + std::to_string(param.Type));
      }
      p += 2;
      if (p + dims > recordEnd)
      {
        this->fail("parameter '" + name + "': its dimensions run past its record");
      }
      for (std::size_t d = 0; d < dims; ++d)
      {
        param.Dimensions.push_back(this->Bytes[p + d]);
      }
      p += dims;
      const std::size_t count = param.elementCount();
      const std::size_t width = static_cast<std::size_t>(std::abs(param.Type));
      if (p + count * width > recordEnd)
      {
        const auto g = groups.find(id);
        const std::string full = (g == groups.end() ? std::string() : g->second.Name + ":") + name;
        this->fail("bad parameter offset in '" + full + "' at byte " + std::to_string(pos) +
                   ": its " + std::to_string(count * width) +
                   " bytes of data run past the next record");
      }
      const unsigned char* data = this->Bytes + p;
      if (param.Type == -1)
      {
        const std::size_t length = dims == 0 ? 1 : static_cast<std::size_t>(param.Dimensions[0]);
        const std::size_t rows = length == 0 ? 0 : count / length;
        for (std::size_t r = 0; r < rows; ++r)
        {
          param.Strings.push_back(
            trimmed(reinterpret_cast<const char*>(data + r * length), length));
        }
      }
      else
      {
        param.Values.resize(count);
        for (std::size_t i = 0; i < count; ++i)
        {
          const unsigned char* v = data + i * width;
          param.Values[i] = param.Type == 1   ? static_cast<double>(v[0])
                            : param.Type == 2 ? static_cast<double>(loadI16(v, this->Proc))
                                              : static_cast<double>(loadF32(v, this->Proc));
        }
      }
      p += count * width;
      {
        const auto g = groups.find(id);
        param.Description = description(
          "parameter " + (g == groups.end() ? std::string() : g->second.Name + ":") + name);
      }
      parameters.push_back({ id, std::move(param) });
    }
    if (last)
    {
      break;
    }
    pos = next;
  }
  for (auto& pending : parameters)
  {
    if (groups.find(pending.GroupId) == groups.end())
    {
      this->warn("orphan-parameter",
        "parameter '" + pending.Parameter.Name + "' belongs to the undefined group " +
          std::to_string(pending.GroupId));
      groups[pending.GroupId].Id = pending.GroupId;
      groupOrder.push_back(pending.GroupId);
    }
    groups[pending.GroupId].Parameters.push_back(std::move(pending.Parameter));
  }
  for (int id : groupOrder)
  {
    this->File.Groups.push_back(std::move(groups[id]));
  }
}

std::vector<std::string> Reader::strings(const std::string& group, const std::string& name) const
{
  const C3DParameter* p = this->File.parameter(group, name);
  return p ? p->Strings : std::vector<std::string>{};
}

std::vector<std::string> Reader::numberedStrings(const std::string& group,
  const std::string& name) const
{
  // LABELS, LABELS2, LABELS3, ... for more than 255 entries.
  std::vector<std::string> all = this->strings(group, name);
  for (int i = 2;; ++i)
  {
    const C3DParameter* p = this->File.parameter(group, name + std::to_string(i));
    if (!p)
    {
      break;
    }
    all.insert(all.end(), p->Strings.begin(), p->Strings.end());
  }
  return all;
}

void Reader::readHeaderEvents()
{
  const unsigned char* h = this->Bytes;
  if (loadU16(h + 298, this->Proc) != 12345)
  {
    return;
  }
  const std::size_t count = std::min<std::size_t>(loadU16(h + 300, this->Proc), 18);
  for (std::size_t i = 0; i < count; ++i)
  {
    C3DEvent e;
    e.Time = loadF32(h + 304 + 4 * i, this->Proc);
    e.Displayed = h[376 + i] == 0;
    e.Label = trimmed(reinterpret_cast<const char*>(h + 396 + 4 * i), 4);
    e.FromHeader = true;
    this->File.Events.push_back(std::move(e));
  }
}

void Reader::readEventGroup()
{
  const C3DGroup* g = this->File.group("EVENT");
  if (!g)
  {
    return;
  }
  const C3DParameter* used = g->find("USED");
  const C3DParameter* times = g->find("TIMES");
  if (!used || !times)
  {
    return;
  }
  const std::size_t n = static_cast<std::size_t>(used->unsignedValue());
  const std::vector<std::string> labels = this->strings("EVENT", "LABELS");
  const std::vector<std::string> contexts = this->strings("EVENT", "CONTEXTS");
  const std::vector<std::string> descriptions = this->strings("EVENT", "DESCRIPTIONS");
  if (times->Values.size() < 2 * n)
  {
    this->warn("event-times",
      "EVENT:USED is " + std::to_string(n) + " but EVENT:TIMES holds " +
        std::to_string(times->Values.size() / 2) + " times; reading those");
  }
  const std::size_t count = std::min(n, times->Values.size() / 2);
  for (std::size_t i = 0; i < count; ++i)
  {
    C3DEvent e;
    e.Time = times->Values[2 * i] * 60.0 + times->Values[2 * i + 1];
    e.Label = i < labels.size() ? labels[i] : std::string();
    e.Context = i < contexts.size() ? contexts[i] : std::string();
    e.Description = i < descriptions.size() ? descriptions[i] : std::string();
    this->File.Events.push_back(std::move(e));
  }
}

struct Layout
{
  std::size_t Points;
  std::size_t AnalogWords;
  bool Float;
  const char* Source;
};

void Reader::layoutAndDecode()
{
  C3DFile& file = this->File;
  const unsigned char* h = this->Bytes;
  const std::size_t headerPoints = loadU16(h + 2, this->Proc);
  const std::size_t headerAnalogWords = loadU16(h + 4, this->Proc);
  const long long headerFirst = loadU16(h + 6, this->Proc);
  const long long headerLast = loadU16(h + 8, this->Proc);
  file.MaxInterpolationGap = loadU16(h + 10, this->Proc);
  const double headerScale = loadF32(h + 12, this->Proc);
  const std::size_t headerDataStart = loadU16(h + 16, this->Proc);
  const std::size_t headerAnalogPerFrame = loadU16(h + 18, this->Proc);
  const double headerRate = loadF32(h + 20, this->Proc);

  const C3DParameter* pUsed = file.parameter("POINT", "USED");
  const C3DParameter* pScale = file.parameter("POINT", "SCALE");
  const C3DParameter* pRate = file.parameter("POINT", "RATE");
  const C3DParameter* pStart = file.parameter("POINT", "DATA_START");
  std::vector<std::string> missing;
  for (const char* name : { "USED", "SCALE", "RATE", "DATA_START" })
  {
    if (!file.parameter("POINT", name))
    {
      missing.push_back(std::string("POINT:") + name);
    }
  }
  if (!missing.empty())
  {
    std::string list;
    for (const auto& m : missing)
    {
      list += (list.empty() ? "" : ", ") + m;
    }
    this->warn("missing-parameter", list + " absent; using the header's values");
  }

  // Rate and scale: the parameters are authoritative, the header is the fallback.
  double rate = pRate ? pRate->value(0, headerRate) : headerRate;
  if (pRate && std::abs(rate - headerRate) > 1e-3 * std::max(1.0, std::abs(rate)))
  {
    this->warn("rate-mismatch",
      "header rate " + number(headerRate) + " Hz differs from POINT:RATE " + number(rate) +
        " Hz; using POINT:RATE");
  }
  if (!(rate > 0.0) || !std::isfinite(rate))
  {
    this->warn("bad-rate", "point rate " + number(rate) + " is not positive; using 1 Hz");
    rate = 1.0;
  }
  const double paramScale = pScale ? pScale->value(0, headerScale) : headerScale;
  if (pScale && std::abs(std::abs(paramScale) - std::abs(headerScale)) >
                  1e-5 * std::max(1e-12, std::abs(paramScale)))
  {
    this->warn("scale-mismatch",
      "header scale " + number(headerScale) + " differs from POINT:SCALE " + number(paramScale) +
        "; using POINT:SCALE");
  }
  file.PointScale = std::abs(paramScale) > 0.0 ? std::abs(paramScale) : 1.0;

  // Frame range: TRIAL:ACTUAL_START_FIELD/END_FIELD (two unsigned 16-bit words each) beats
  // the header's 16-bit first/last frame.
  long long first = headerFirst;
  long long last = headerLast;
  const C3DParameter* aStart = file.parameter("TRIAL", "ACTUAL_START_FIELD");
  const C3DParameter* aEnd = file.parameter("TRIAL", "ACTUAL_END_FIELD");
  if (aStart && aEnd && aStart->Values.size() >= 2 && aEnd->Values.size() >= 2)
  {
    const long long s = aStart->unsignedValue(0) + 65536 * aStart->unsignedValue(1);
    const long long e = aEnd->unsignedValue(0) + 65536 * aEnd->unsignedValue(1);
    if (e >= s && s >= 0)
    {
      first = s;
      last = e;
    }
  }
  std::size_t frames = last >= first ? static_cast<std::size_t>(last - first + 1) : 0;

  // Data start: header word 9, POINT:DATA_START as a check.
  std::size_t dataStart = headerDataStart;
  if (pStart)
  {
    const auto ps = static_cast<std::size_t>(pStart->unsignedValue());
    if (ps != dataStart)
    {
      this->warn("data-start-mismatch",
        "header data block " + std::to_string(dataStart) + " differs from POINT:DATA_START " +
          std::to_string(ps) + "; using the header's");
    }
    if (dataStart == 0)
    {
      dataStart = ps;
    }
  }
  if (dataStart == 0 || (dataStart - 1) * BlockSize > this->Size)
  {
    this->fail("truncated or corrupt: the data section at block " + std::to_string(dataStart) +
               " lies beyond the end of the file (" + std::to_string(this->Size) + " bytes)");
  }
  const std::size_t dataOffset = (dataStart - 1) * BlockSize;
  // Rotation samples (ROTATION:DATA_START) follow the point data: the point data ends there.
  std::size_t dataEnd = this->Size;
  if (const C3DParameter* rStart = file.parameter("ROTATION", "DATA_START"))
  {
    const auto block = static_cast<std::size_t>(rStart->unsignedValue());
    if (block > dataStart && (block - 1) * BlockSize <= this->Size)
    {
      dataEnd = (block - 1) * BlockSize;
    }
  }
  const std::size_t dataBytes = dataEnd - dataOffset;

  // Analog channels from the parameters.
  const C3DParameter* aUsed = file.parameter("ANALOG", "USED");
  const C3DParameter* aRate = file.parameter("ANALOG", "RATE");
  const std::size_t paramChannels = aUsed ? static_cast<std::size_t>(aUsed->unsignedValue()) : 0;
  std::size_t paramPerFrame = headerAnalogPerFrame;
  if (aRate && aRate->value() > 0.0)
  {
    paramPerFrame = static_cast<std::size_t>(std::lround(aRate->value() / rate));
  }
  if (paramPerFrame == 0)
  {
    paramPerFrame = 1;
  }
  const std::size_t paramAnalogWords = paramChannels * paramPerFrame;
  const std::size_t paramPoints =
    pUsed ? static_cast<std::size_t>(pUsed->unsignedValue()) : headerPoints;
  const bool headerFloat = headerScale < 0.0;
  const bool paramFloat = paramScale < 0.0;

  // The frame layout the data proves: the first candidate whose frames fill the data section
  // up to less than one block of padding; else the first that fits; else the header's.
  std::vector<Layout> candidates = {
    { headerPoints, headerAnalogWords, headerFloat, "header" },
    { paramPoints, paramAnalogWords, paramFloat, "parameters" },
    { headerPoints, paramAnalogWords, headerFloat, "header points, parameter analog" },
    { paramPoints, headerAnalogWords, paramFloat, "parameter points, header analog" },
    { headerPoints, headerAnalogWords, !headerFloat, "header, other storage" },
    { paramPoints, paramAnalogWords, !paramFloat, "parameters, other storage" },
  };
  auto frameBytesOf = [](const Layout& l)
  { return (4 * l.Points + l.AnalogWords) * (l.Float ? 4u : 2u); };
  const Layout* chosen = nullptr;
  for (const auto& c : candidates)
  {
    const std::size_t need = frames * frameBytesOf(c);
    if (need <= dataBytes && dataBytes - need < BlockSize)
    {
      chosen = &c;
      break;
    }
  }
  if (!chosen)
  {
    // Trailing bytes after the frames: only the header's or the parameters' own layout.
    for (std::size_t i = 0; i < 2; ++i)
    {
      const Layout& c = candidates[i];
      if (frames * frameBytesOf(c) <= dataBytes)
      {
        chosen = &c;
        break;
      }
    }
  }
  if (!chosen)
  {
    chosen = &candidates[0];
  }
  const Layout layout = *chosen;
  const std::size_t frameBytes = frameBytesOf(layout);
  if (frameBytes == 0 && frames > 65535 && headerLast >= headerFirst &&
      static_cast<std::size_t>(headerLast - headerFirst + 1) != frames)
  {
    // Nothing in the data section can confirm a TRIAL range beyond 16 bits: keep the header's.
    this->warn("frame-range",
      "frames without point or analog data: the TRIAL range of " + std::to_string(frames) +
        " frames is not confirmed by the data; using the header's " +
        std::to_string(headerLast - headerFirst + 1));
    first = headerFirst;
    last = headerLast;
    frames = static_cast<std::size_t>(last - first + 1);
  }
  if (frameBytes > 0 && frames * frameBytes > dataBytes)
  {
    const std::size_t available = dataBytes / frameBytes;
    if (available == 0 && frames > 0)
    {
      this->fail("truncated: the header promises " + std::to_string(frames) +
                 " frames but the data section holds none (" + std::to_string(dataBytes) +
                 " bytes)");
    }
    this->warn("header-frame-count",
      "the header gives " + std::to_string(frames) + " frames but the data holds " +
        std::to_string(available) + "; reading " + std::to_string(available));
    frames = available;
    last = first + static_cast<long long>(frames) - 1;
  }
  if (layout.Points != paramPoints && pUsed)
  {
    this->warn("point-count-mismatch",
      "POINT:USED is " + std::to_string(paramPoints) + ", the data proves " +
        std::to_string(layout.Points) + " points per frame (" + layout.Source + ")");
  }
  else if (layout.Points != headerPoints)
  {
    this->warn("point-count-mismatch",
      "the header gives " + std::to_string(headerPoints) + " points, the data proves " +
        std::to_string(layout.Points));
  }
  if (layout.AnalogWords != headerAnalogWords || layout.AnalogWords != paramAnalogWords)
  {
    this->warn("analog-count-mismatch",
      "the header gives " + std::to_string(headerAnalogWords) +
        " analog words per frame, the ANALOG parameters " + std::to_string(paramAnalogWords) +
        "; the data size proves " + std::to_string(layout.AnalogWords));
  }
  if (layout.Float != paramFloat)
  {
    this->warn("storage-mismatch",
      std::string("the sign of POINT:SCALE says ") + (paramFloat ? "float" : "int16") +
        " storage, the data size proves " + (layout.Float ? "float" : "int16"));
  }
  file.FloatStorage = layout.Float;

  // Analog channel layout.
  std::size_t channels = 0;
  std::size_t perFrame = 1;
  if (layout.AnalogWords > 0)
  {
    if (paramChannels > 0 && layout.AnalogWords % paramChannels == 0)
    {
      channels = paramChannels;
      perFrame = layout.AnalogWords / paramChannels;
    }
    else
    {
      perFrame = headerAnalogPerFrame > 0 && layout.AnalogWords % headerAnalogPerFrame == 0
                   ? headerAnalogPerFrame
                   : 1;
      channels = layout.AnalogWords / perFrame;
    }
  }
  file.AnalogSamplesPerFrame = perFrame;
  file.AnalogRate = rate * static_cast<double>(perFrame);
  if (aRate && channels > 0 && std::abs(aRate->value() - file.AnalogRate) > 1e-3 * file.AnalogRate)
  {
    this->warn("analog-rate-mismatch",
      "ANALOG:RATE " + number(aRate->value()) + " Hz disagrees with the data layout; using " +
        number(file.AnalogRate) + " Hz");
  }

  // Markers: labels, descriptions, units.
  MarkerTrial& trial = file.Points;
  trial.Labels = this->numberedStrings("POINT", "LABELS");
  trial.Descriptions = this->numberedStrings("POINT", "DESCRIPTIONS");
  if (trial.Labels.size() < layout.Points)
  {
    if (layout.Points > 0)
    {
      this->warn("missing-labels",
        "POINT:LABELS names " + std::to_string(trial.Labels.size()) + " of " +
          std::to_string(layout.Points) + " points; the rest are named M<n>");
    }
    for (std::size_t i = trial.Labels.size(); i < layout.Points; ++i)
    {
      trial.Labels.push_back("M" + std::to_string(i + 1));
    }
  }
  trial.Labels.resize(layout.Points);
  trial.Descriptions.resize(layout.Points);
  {
    std::map<std::string, int> seen;
    std::string duplicates;
    for (const auto& l : trial.Labels)
    {
      if (++seen[l] == 2)
      {
        duplicates += (duplicates.empty() ? "'" : ", '") + l + "'";
      }
    }
    if (!duplicates.empty())
    {
      this->warn("duplicate-label",
        "point labels appearing more than once: " + duplicates +
          " (the first of each is found by label)");
    }
  }
  const std::vector<std::string> units = this->strings("POINT", "UNITS");
  trial.Units = units.empty() || units[0].empty() ? "mm" : units[0];
  trial.Rate = rate;
  trial.FirstFrame = first;
  trial.Frames = frames;

  file.AnalogLabels = this->numberedStrings("ANALOG", "LABELS");
  file.AnalogDescriptions = this->numberedStrings("ANALOG", "DESCRIPTIONS");
  file.AnalogUnits = this->numberedStrings("ANALOG", "UNITS");
  if (channels > 0 && file.AnalogLabels.size() < channels)
  {
    this->warn("missing-analog-labels",
      "ANALOG:LABELS names " + std::to_string(file.AnalogLabels.size()) + " of " +
        std::to_string(channels) + " channels; the rest are named A<n>");
  }
  for (std::size_t i = file.AnalogLabels.size(); i < channels; ++i)
  {
    file.AnalogLabels.push_back("A" + std::to_string(i + 1));
  }
  file.AnalogLabels.resize(channels);
  file.AnalogDescriptions.resize(channels);
  file.AnalogUnits.resize(channels);
  const C3DParameter* aScale = file.parameter("ANALOG", "SCALE");
  const C3DParameter* aOffset = file.parameter("ANALOG", "OFFSET");
  const C3DParameter* aGen = file.parameter("ANALOG", "GEN_SCALE");
  file.AnalogGeneralScale = aGen ? aGen->value(0, 1.0) : 1.0;
  file.AnalogScales.assign(channels, 1.0);
  file.AnalogOffsets.assign(channels, 0.0);
  const std::vector<std::string> format = this->strings("ANALOG", "FORMAT");
  const bool unsignedAnalog = !format.empty() && format[0] == "UNSIGNED";
  if (channels > 0 && ((aScale && aScale->Values.size() < channels) ||
                        (aOffset && aOffset->Values.size() < channels) || !aScale || !aOffset))
  {
    this->warn("analog-scale",
      "ANALOG:SCALE/OFFSET do not cover all " + std::to_string(channels) +
        " channels; missing ones use scale 1, offset 0");
  }
  for (std::size_t c = 0; c < channels; ++c)
  {
    if (aScale && c < aScale->Values.size())
    {
      file.AnalogScales[c] = aScale->Values[c];
    }
    if (aOffset && c < aOffset->Values.size())
    {
      double o = aOffset->Values[c];
      if (unsignedAnalog && o < 0.0)
      {
        o += 65536.0;
      }
      file.AnalogOffsets[c] = o;
    }
  }

  if (this->Options.ParametersOnly)
  {
    return;
  }
  trial.Positions.resize(frames * layout.Points * 3);
  trial.Residuals.resize(frames * layout.Points);
  file.CameraMasks.resize(frames * layout.Points);
  trial.Filled.clear();
  if (this->Options.ReadAnalog)
  {
    file.Analog.resize(frames * perFrame * channels);
  }
  else
  {
    file.Analog.clear();
  }
  const std::size_t words = this->Options.ReadAnalog ? layout.AnalogWords : 0;
  switch (this->Proc)
  {
    case Processor::Intel:
      layout.Float ? this->decode<Processor::Intel, true>(
                       dataOffset, frameBytes, layout.Points, words, channels, unsignedAnalog)
                   : this->decode<Processor::Intel, false>(
                       dataOffset, frameBytes, layout.Points, words, channels, unsignedAnalog);
      break;
    case Processor::Dec:
      layout.Float ? this->decode<Processor::Dec, true>(
                       dataOffset, frameBytes, layout.Points, words, channels, unsignedAnalog)
                   : this->decode<Processor::Dec, false>(
                       dataOffset, frameBytes, layout.Points, words, channels, unsignedAnalog);
      break;
    case Processor::Mips:
      layout.Float ? this->decode<Processor::Mips, true>(
                       dataOffset, frameBytes, layout.Points, words, channels, unsignedAnalog)
                   : this->decode<Processor::Mips, false>(
                       dataOffset, frameBytes, layout.Points, words, channels, unsignedAnalog);
      break;
  }
}

template<Processor P, bool Float>
void Reader::decode(std::size_t dataOffset,
  std::size_t frameBytes,
  std::size_t points,
  std::size_t analogWords,
  std::size_t channels,
  bool unsignedAnalog)
{
  C3DFile& file = this->File;
  MarkerTrial& trial = file.Points;
  const std::size_t frames = trial.Frames;
  const float scale = static_cast<float>(file.PointScale);
  const float pointFactor = Float ? 1.0f : scale;
  constexpr std::size_t W = Float ? 4 : 2;
  float* pos = trial.Positions.data();
  float* res = trial.Residuals.data();
  std::uint8_t* cam = file.CameraMasks.data();
  float* analog = file.Analog.data();
  std::vector<float> analogScale(channels);
  std::vector<float> analogOffset(channels);
  for (std::size_t c = 0; c < channels; ++c)
  {
    analogScale[c] = static_cast<float>(file.AnalogScales[c] * file.AnalogGeneralScale);
    analogOffset[c] = static_cast<float>(file.AnalogOffsets[c]);
  }
  const float* scales = analogScale.data();
  const float* offsets = analogOffset.data();
  auto word = [](const unsigned char* p) -> float
  {
    if constexpr (Float)
    {
      return loadF32(p, P);
    }
    else
    {
      return static_cast<float>(loadI16(p, P));
    }
  };
  constexpr std::size_t ReleaseEvery = std::size_t(32) << 20;
  std::size_t released = dataOffset;
  const unsigned char* frame = this->Bytes + dataOffset;
  for (std::size_t f = 0; f < frames; ++f, frame += frameBytes)
  {
    const unsigned char* p = frame;
    for (std::size_t m = 0; m < points; ++m, p += 4 * W, pos += 3, ++res, ++cam)
    {
      int residualWord;
      if constexpr (Float)
      {
        const float r = loadF32(p + 3 * W, P);
        residualWord = r < 0.0f ? -1 : static_cast<int>(std::min(r, 65535.0f));
      }
      else
      {
        residualWord = loadI16(p + 3 * W, P);
      }
      if (residualWord < 0)
      {
        pos[0] = pos[1] = pos[2] = NaN;
        *res = -1.0f;
        *cam = 0;
      }
      else
      {
        pos[0] = word(p) * pointFactor;
        pos[1] = word(p + W) * pointFactor;
        pos[2] = word(p + 2 * W) * pointFactor;
        *res = static_cast<float>(residualWord & 0xff) * scale;
        *cam = static_cast<std::uint8_t>((residualWord >> 8) & 0xff);
      }
    }
    if (analogWords > 0)
    {
      // Samples x channels; the inner loop over channels vectorises.
      const std::size_t samples = analogWords / channels;
      for (std::size_t sIndex = 0; sIndex < samples;
           ++sIndex, p += channels * W, analog += channels)
      {
        for (std::size_t c = 0; c < channels; ++c)
        {
          float raw;
          if constexpr (Float)
          {
            raw = loadF32(p + c * W, P);
          }
          else
          {
            raw = unsignedAnalog ? static_cast<float>(loadU16(p + c * W, P))
                                 : static_cast<float>(loadI16(p + c * W, P));
          }
          analog[c] = (raw - offsets[c]) * scales[c];
        }
      }
    }
    const auto consumed = static_cast<std::size_t>(frame + frameBytes - this->Bytes);
    if (consumed - released >= ReleaseEvery)
    {
      this->Map.release(released, consumed - released);
      released = consumed;
    }
  }
}
} // namespace

C3DFile readC3D(const std::string& path, const C3DReadOptions& options)
{
  MappedFile map(path);
  C3DFile file;
  Reader reader(map, options, file);
  reader.run();
  return file;
}
} // namespace parallax
