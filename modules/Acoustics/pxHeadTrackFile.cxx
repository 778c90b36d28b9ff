// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxHeadTrackFile.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

std::string trim(const std::string& s)
{
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos)
  {
    return "";
  }
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line)
{
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ','))
  {
    cells.push_back(trim(cell));
  }
  if (!line.empty() && line.back() == ',')
  {
    cells.emplace_back();
  }
  return cells;
}

struct Parser
{
  std::string Source;
  int Line = 0;
  [[noreturn]] void fail(const std::string& why) const
  {
    throw Error(Source, "line " + std::to_string(this->Line) + ": " + why);
  }
  double number(const std::string& cell, const std::string& what) const
  {
    try
    {
      std::size_t used = 0;
      const double v = std::stod(cell, &used);
      if (used == cell.size() && std::isfinite(v))
      {
        return v;
      }
    }
    catch (const std::exception&)
    {
    }
    this->fail(what + ": '" + cell + "' is not a finite number");
  }
};

// Row-major 3x3 products.
using M3 = std::array<double, 9>;
M3 mul(const M3& a, const M3& b)
{
  M3 r{};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      for (int k = 0; k < 3; ++k)
      {
        r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
      }
    }
  }
  return r;
}
M3 transpose(const M3& a)
{
  return { a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8] };
}
}

Transform HeadKeyframe::pose() const
{
  return Transform::translation(this->Position) * Transform::rotation(this->Yaw, { 0, 1, 0 }) *
         Transform::rotation(this->Pitch, { 1, 0, 0 }) *
         Transform::rotation(this->Roll, { 0, 0, 1 });
}

void HeadKeyframe::angles(const Transform& r, double& yaw, double& pitch, double& roll)
{
  // R = Ry Rx Rz: R(1,2) = -sin(pitch), R(0,2) / R(2,2) = tan(yaw), R(1,0) / R(1,1) = tan(roll).
  pitch = std::asin(std::clamp(-r(1, 2), -1.0, 1.0)) * 180 / Pi;
  yaw = std::atan2(r(0, 2), r(2, 2)) * 180 / Pi;
  roll = std::atan2(r(1, 0), r(1, 1)) * 180 / Pi;
}

std::vector<HeadKeyframe> HeadTrackFile::read(const std::string& path, const Options& options)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw Error(path, "cannot open the head trajectory");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path, options);
}

std::vector<HeadKeyframe> HeadTrackFile::parse(const std::string& text,
  const std::string& source,
  const Options& options)
{
  if (options.Up != "y" && options.Up != "z")
  {
    throw Error(source, "the lab's up axis must be \"y\" or \"z\", got '" + options.Up + "'");
  }
  if (!(options.Scale > 0) || !std::isfinite(options.Scale))
  {
    throw Error(source, "the unit scale must be positive");
  }
  Parser p{ source };
  std::stringstream lines(text);
  std::string line;
  std::vector<std::string> header;
  std::map<std::string, std::size_t> column;
  std::vector<HeadKeyframe> out;
  std::map<std::string, int> segments;
  bool fit = false;
  bool markers = false;
  double markerScale = 0.001; // a marker CSV without a units comment is in mm
  std::array<std::array<std::size_t, 3>, 4> markerColumn{};
  // Lab to scene, and the head's orientation at the static trial in the scene.
  const M3 labToScene =
    options.Up == "z" ? M3{ 1, 0, 0, 0, 0, 1, 0, -1, 0 } : M3{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const double fy = options.FacingYaw * Pi / 180;
  const M3 facing{ std::cos(fy), 0, std::sin(fy), 0, 1, 0, -std::sin(fy), 0, std::cos(fy) };
  while (std::getline(lines, line))
  {
    ++p.Line;
    line = trim(line);
    if (line.empty() || line[0] == '#')
    {
      if (header.empty() && line.rfind("# parallax-markers", 0) == 0)
      {
        const auto u = line.find("units=");
        if (u != std::string::npos)
        {
          const std::string unit = line.substr(u + 6, line.find(' ', u) - (u + 6));
          markerScale = unit == "m" ? 1.0 : unit == "cm" ? 0.01 : unit == "mm" ? 0.001 : 0.0;
          if (markerScale == 0.0)
          {
            p.fail("unknown marker unit '" + unit + "'");
          }
        }
      }
      continue;
    }
    const std::vector<std::string> cells = split(line);
    if (header.empty())
    {
      header = cells;
      for (std::size_t i = 0; i < cells.size(); ++i)
      {
        std::string key = cells[i];
        std::transform(key.begin(),
          key.end(),
          key.begin(),
          [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        column[key] = i;
      }
      fit = column.count("segment") && column.count("r00") && column.count("px");
      markers = !fit && cells.size() >= 5 && (cells.size() - 2) % 3 == 0 && column.count("frame") &&
                column.count("time") && column["frame"] == 0 && column["time"] == 1;
      if (markers)
      {
        for (std::size_t m = 0; m < 4; ++m)
        {
          for (std::size_t c = 0; c < 3; ++c)
          {
            // Labels keep their case; the axis suffix is lower case.
            const std::string key = options.Markers[m] + "_" + "xyz"[c];
            const auto it = std::find(cells.begin(), cells.end(), key);
            if (it == cells.end())
            {
              p.fail("the marker CSV has no column '" + key +
                     "' (head markers: " + options.Markers[0] + ", " + options.Markers[1] + ", " +
                     options.Markers[2] + ", " + options.Markers[3] + ")");
            }
            markerColumn[m][c] = static_cast<std::size_t>(it - cells.begin());
          }
        }
      }
      else if (fit)
      {
        for (const char* k :
          { "time", "valid", "r01", "r02", "r10", "r11", "r12", "r20", "r21", "r22", "py", "pz" })
        {
          if (!column.count(k))
          {
            p.fail(std::string("a pose CSV of `parallax fit` needs the column '") + k + "'");
          }
        }
      }
      else if (!(cells.size() == 4 || cells.size() == 7) ||
               !(column.count("t") || column.count("time")))
      {
        p.fail("expected the header t,x,y,z[,yaw,pitch,roll] (a head trajectory) or "
               "frame,time,segment,valid,...,r00..r22,px,py,pz (a pose CSV of `parallax fit`)");
      }
      continue;
    }
    if (cells.size() != header.size())
    {
      p.fail("expected " + std::to_string(header.size()) + " values, found " +
             std::to_string(cells.size()));
    }
    HeadKeyframe k;
    if (markers)
    {
      Vec3 m[4];
      bool valid = true;
      for (std::size_t i = 0; i < 4 && valid; ++i)
      {
        for (std::size_t c = 0; c < 3 && valid; ++c)
        {
          const std::string& cell = cells[markerColumn[i][c]];
          valid = !cell.empty();
          m[i][c] = valid ? p.number(cell, options.Markers[i] + "_" + "xyz"[c]) : 0.0;
        }
      }
      if (!valid)
      {
        continue; // a head marker is missing in this frame: interpolated over
      }
      k.Time = p.number(cells[1], "time");
      const double scale = options.ScaleSet ? options.Scale : markerScale;
      Vec3 centre{}, forward{}, right{};
      for (int c = 0; c < 3; ++c)
      {
        centre[c] = 0.25 * (m[0][c] + m[1][c] + m[2][c] + m[3][c]);
        forward[c] = 0.5 * (m[0][c] + m[1][c] - m[2][c] - m[3][c]);
        right[c] = 0.5 * (m[1][c] + m[3][c] - m[0][c] - m[2][c]);
      }
      // To the scene, then the head frame: z back, y = z x right (up), x = y x z.
      auto toScene = [&labToScene](const Vec3& v)
      {
        return Vec3{ labToScene[0] * v[0] + labToScene[1] * v[1] + labToScene[2] * v[2],
          labToScene[3] * v[0] + labToScene[4] * v[1] + labToScene[5] * v[2],
          labToScene[6] * v[0] + labToScene[7] * v[1] + labToScene[8] * v[2] };
      };
      auto cross = [](const Vec3& a, const Vec3& b) {
        return Vec3{
          a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
        };
      };
      auto unit = [&p](Vec3 v)
      {
        const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (!(n > 1e-12))
        {
          p.fail("the head markers do not span a frame (coincident markers)");
        }
        return Vec3{ v[0] / n, v[1] / n, v[2] / n };
      };
      const Vec3 c = toScene(centre);
      const Vec3 z = unit(toScene({ -forward[0], -forward[1], -forward[2] }));
      const Vec3 y = unit(cross(z, toScene(right)));
      const Vec3 x = cross(y, z);
      for (int i = 0; i < 3; ++i)
      {
        k.Position[i] = scale * c[i];
      }
      std::array<double, 16> r{};
      for (int i = 0; i < 3; ++i)
      {
        r[4 * i + 0] = x[i];
        r[4 * i + 1] = y[i];
        r[4 * i + 2] = z[i];
      }
      r[15] = 1;
      HeadKeyframe::angles(Transform(r), k.Yaw, k.Pitch, k.Roll);
    }
    else if (fit)
    {
      const std::string& segment = cells[column["segment"]];
      ++segments[segment];
      if (!options.Segment.empty() && segment != options.Segment)
      {
        continue;
      }
      if (options.Segment.empty() && segments.size() > 1)
      {
        throw Error(source,
          "has several segments ('" + segments.begin()->first + "', '" + segment +
            "', ...): name the head segment");
      }
      if (cells[column["valid"]] != "1")
      {
        continue; // no pose in this frame: interpolated over
      }
      k.Time = p.number(cells[column["time"]], "time");
      M3 r{};
      const char* names[9] = { "r00", "r01", "r02", "r10", "r11", "r12", "r20", "r21", "r22" };
      for (int i = 0; i < 9; ++i)
      {
        r[static_cast<std::size_t>(i)] = p.number(cells[column[names[i]]], names[i]);
      }
      const Vec3 t{ p.number(cells[column["px"]], "px"),
        p.number(cells[column["py"]], "py"),
        p.number(cells[column["pz"]], "pz") };
      // Head centre in the lab: R c + p; to the scene.
      Vec3 c{};
      for (int i = 0; i < 3; ++i)
      {
        c[i] = r[3 * i] * options.Centre[0] + r[3 * i + 1] * options.Centre[1] +
               r[3 * i + 2] * options.Centre[2] + t[i];
      }
      for (int i = 0; i < 3; ++i)
      {
        k.Position[i] = options.Scale * (labToScene[3 * i] * c[0] + labToScene[3 * i + 1] * c[1] +
                                          labToScene[3 * i + 2] * c[2]);
      }
      const M3 scene = mul(mul(mul(labToScene, r), transpose(labToScene)), facing);
      std::array<double, 16> m{};
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          m[4 * i + j] = scene[3 * i + j];
        }
      }
      m[15] = 1;
      HeadKeyframe::angles(Transform(m), k.Yaw, k.Pitch, k.Roll);
    }
    else
    {
      k.Time = p.number(cells[0], "t");
      for (int i = 0; i < 3; ++i)
      {
        k.Position[i] = p.number(cells[static_cast<std::size_t>(i + 1)], header[i + 1]);
      }
      if (cells.size() == 7)
      {
        k.Yaw = p.number(cells[4], "yaw");
        k.Pitch = p.number(cells[5], "pitch");
        k.Roll = p.number(cells[6], "roll");
      }
      k.Yaw += options.FacingYaw;
    }
    for (int i = 0; i < 3; ++i)
    {
      k.Position[i] += options.Offset[i];
    }
    k.Time += options.TimeOffset;
    if (!out.empty() && !(k.Time > out.back().Time))
    {
      p.fail("times must increase");
    }
    // Unwrap the angles so interpolation takes the short way.
    if (!out.empty())
    {
      for (auto [now, last] : { std::pair<double*, double>{ &k.Yaw, out.back().Yaw },
             std::pair<double*, double>{ &k.Roll, out.back().Roll } })
      {
        *now += 360.0 * std::round((last - *now) / 360.0);
      }
    }
    out.push_back(k);
  }
  if (header.empty())
  {
    throw Error(source, "is empty (no header line)");
  }
  if (out.empty())
  {
    throw Error(source,
      options.Segment.empty() || segments.count(options.Segment)
        ? std::string("has no valid head poses")
        : "has no segment '" + options.Segment + "'");
  }
  return out;
}
} // namespace parallax
