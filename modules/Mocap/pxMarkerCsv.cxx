// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMarkerCsv.h"

#include "pxAtomicFile.h"
#include "pxError.h"
#include "pxMappedFile.h"
#include "pxMocapText.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace parallax
{
namespace
{
using namespace mocaptext;

/** Split one CSV row; fields may be quoted ("a,b" with "" for a quote). */
std::vector<std::string> csvFields(std::string_view line)
{
  std::vector<std::string> out;
  std::string current;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i)
  {
    const char c = line[i];
    if (quoted)
    {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
      {
        current += '"';
        ++i;
      }
      else if (c == '"')
      {
        quoted = false;
      }
      else
      {
        current += c;
      }
    }
    else if (c == '"')
    {
      quoted = true;
    }
    else if (c == ',')
    {
      out.push_back(current);
      current.clear();
    }
    else
    {
      current += c;
    }
  }
  out.push_back(current);
  return out;
}

std::string csvQuote(const std::string& s)
{
  if (s.find_first_of(",\"\n") == std::string::npos)
  {
    return s;
  }
  std::string out = "\"";
  for (char c : s)
  {
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return out + "\"";
}

bool endsWith(const std::string& s, const char* suffix)
{
  const std::string t(suffix);
  return s.size() > t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}
} // namespace

bool isMarkerCsv(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line))
  {
    return false;
  }
  if (line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
  {
    line.erase(0, 3);
  }
  if (!line.empty() && line.back() == '\r')
  {
    line.pop_back();
  }
  if (line.rfind("# parallax-markers", 0) == 0)
  {
    return true;
  }
  const std::vector<std::string> fields = csvFields(line);
  if (fields.size() < 5 || (fields.size() - 2) % 3 != 0 || fields[0] != "frame" ||
      fields[1] != "time")
  {
    return false;
  }
  for (std::size_t i = 2; i < fields.size(); i += 3)
  {
    const char* axes[3] = { "_x", "_y", "_z" };
    std::string label;
    for (std::size_t k = 0; k < 3; ++k)
    {
      const std::string& f = fields[i + k];
      if (f.size() < 3 || f.compare(f.size() - 2, 2, axes[k]) != 0)
      {
        return false;
      }
      const std::string name = f.substr(0, f.size() - 2);
      if (k == 0)
      {
        label = name;
      }
      else if (name != label)
      {
        return false;
      }
    }
  }
  return true;
}

MarkerTrial readMarkerCsv(const std::string& path, std::vector<std::string>* warnings)
{
  MappedFile map(path);
  if (map.size() == 0)
  {
    throw Error(path, "file is empty");
  }
  const std::string_view text(reinterpret_cast<const char*>(map.data()), map.size());
  const auto rows = lines(text);
  MarkerTrial trial;
  double rate = 0.0;
  std::size_t r = 0;
  for (; r < rows.size() && !trim(rows[r]).empty() && trim(rows[r]).front() == '#'; ++r)
  {
    for (auto w : words(rows[r]))
    {
      const std::size_t eq = w.find('=');
      if (eq == std::string_view::npos)
      {
        continue;
      }
      const std::string_view key = w.substr(0, eq);
      const std::string_view value = w.substr(eq + 1);
      if (key == "units")
      {
        trial.Units = std::string(value);
      }
      else if (key == "rate")
      {
        parse(value, rate);
      }
      else if (key == "first_frame")
      {
        parse(value, trial.FirstFrame);
      }
    }
  }
  if (r >= rows.size())
  {
    throw Error(path, "marker CSV without a header row");
  }
  const auto head = csvFields(rows[r]);
  if (head.size() < 2 || trim(head[0]) != "frame" || trim(head[1]) != "time" ||
      (head.size() - 2) % 3 != 0)
  {
    throw Error(path,
      "not a marker CSV: the header must be frame,time,<label>_x,<label>_y,"
      "<label>_z,...");
  }
  for (std::size_t c = 2; c + 2 < head.size(); c += 3)
  {
    if (!endsWith(head[c], "_x") || !endsWith(head[c + 1], "_y") || !endsWith(head[c + 2], "_z") ||
        head[c].substr(0, head[c].size() - 2) != head[c + 1].substr(0, head[c + 1].size() - 2) ||
        head[c].substr(0, head[c].size() - 2) != head[c + 2].substr(0, head[c + 2].size() - 2))
    {
      throw Error(path,
        "marker CSV header: columns " + std::to_string(c + 1) + "-" + std::to_string(c + 3) +
          " are not <label>_x,<label>_y,<label>_z");
    }
    trial.Labels.push_back(head[c].substr(0, head[c].size() - 2));
  }
  std::vector<std::size_t> data;
  for (std::size_t i = r + 1; i < rows.size(); ++i)
  {
    if (!trim(rows[i]).empty())
    {
      data.push_back(i);
    }
  }
  const std::size_t markers = trial.Labels.size();
  trial.resize(data.size(), markers);
  trial.Descriptions.assign(markers, std::string());
  trial.Residuals.assign(data.size() * markers, 0.0f);
  std::vector<double> times(data.size(), 0.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t f = 0; f < data.size(); ++f)
  {
    const auto cells = csvFields(rows[data[f]]);
    const std::string where = "line " + std::to_string(data[f] + 1);
    if (cells.size() != head.size())
    {
      throw Error(path,
        where + ": " + std::to_string(cells.size()) + " cells, the header has " +
          std::to_string(head.size()));
    }
    long long frame = 0;
    if (!parse(cells[0], frame) || !parse(cells[1], times[f]))
    {
      throw Error(path, where + ": frame or time is not a number");
    }
    if (f == 0)
    {
      trial.FirstFrame = frame;
    }
    for (std::size_t m = 0; m < markers; ++m)
    {
      float* p = trial.position(f, m);
      int present = 0;
      for (std::size_t k = 0; k < 3; ++k)
      {
        const std::string& cell = cells[2 + 3 * m + k];
        if (!trim(cell).empty())
        {
          if (!parse(cell, p[k]))
          {
            throw Error(path,
              where + ", column " + std::to_string(3 + 3 * m + k) + ": '" + cell +
                "' is not a number");
          }
          ++present;
        }
      }
      if (present != 3)
      {
        if (present != 0 && warnings)
        {
          warnings->push_back("csv-partial-sample: " + where + ": marker '" + trial.Labels[m] +
                              "' has only some coordinates; treated as missing");
        }
        p[0] = p[1] = p[2] = nan;
        trial.Residuals[f * markers + m] = -1.0f;
      }
    }
  }
  if (rate == 0.0 && data.size() >= 2 && times.back() > times.front())
  {
    rate = static_cast<double>(data.size() - 1) / (times.back() - times.front());
  }
  trial.Rate = rate;
  return trial;
}

void writeMarkerCsv(const std::string& path, const MarkerTrial& trial)
{
  writeFileAtomically(path,
    [&](const std::string& temp)
    {
      std::ofstream out(temp, std::ios::binary);
      out << "# parallax-markers units=" << trial.Units << " rate=" << trial.Rate
          << " first_frame=" << trial.FirstFrame << "\n";
      out << "frame,time";
      for (const auto& l : trial.Labels)
      {
        out << "," << csvQuote(l + "_x") << "," << csvQuote(l + "_y") << "," << csvQuote(l + "_z");
      }
      out << "\n";
      char buffer[96];
      for (std::size_t f = 0; f < trial.Frames; ++f)
      {
        std::snprintf(buffer,
          sizeof buffer,
          "%lld,%.6f",
          trial.FirstFrame + static_cast<long long>(f),
          trial.time(f));
        out << buffer;
        for (std::size_t m = 0; m < trial.markerCount(); ++m)
        {
          if (trial.valid(f, m))
          {
            const float* p = trial.position(f, m);
            std::snprintf(buffer,
              sizeof buffer,
              ",%.9g,%.9g,%.9g",
              static_cast<double>(p[0]),
              static_cast<double>(p[1]),
              static_cast<double>(p[2]));
            out << buffer;
          }
          else
          {
            out << ",,,";
          }
        }
        out << "\n";
      }
      out.flush();
      if (!out)
      {
        throw Error(path, "write failed");
      }
    });
}
} // namespace parallax
