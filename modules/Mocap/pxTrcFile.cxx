// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTrcFile.h"

#include "pxAtomicFile.h"
#include "pxError.h"
#include "pxMappedFile.h"
#include "pxMocapText.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace parallax
{
namespace
{
using namespace mocaptext;

std::vector<std::string_view> fields(std::string_view line)
{
  return line.find('\t') != std::string_view::npos ? split(line, '\t') : words(line);
}
} // namespace

MarkerTrial readTrc(const std::string& path, std::vector<std::string>* warnings, TrcHeader* header)
{
  MappedFile map(path);
  if (map.size() == 0)
  {
    throw Error(path, "file is empty");
  }
  const std::string_view text(reinterpret_cast<const char*>(map.data()), map.size());
  const std::vector<std::string_view> rows = lines(text);
  auto warn = [&](const std::string& w)
  {
    if (warnings)
    {
      warnings->push_back(w);
    }
  };
  if (rows.empty() || trim(rows[0]).substr(0, 12) != "PathFileType")
  {
    throw Error(path, "not a TRC file: the first line does not start with PathFileType");
  }
  if (rows.size() < 5)
  {
    throw Error(path,
      "truncated TRC header: " + std::to_string(rows.size()) +
        " lines, expected the key line, the value line and two label lines");
  }
  TrcHeader h;
  {
    const auto first = words(rows[0]);
    h.PathFileType = first.size() > 1 ? std::string(first[1]) : std::string();
    const auto keys = fields(rows[1]);
    const auto values = fields(rows[2]);
    for (std::size_t i = 0; i < keys.size(); ++i)
    {
      const std::string_view key = trim(keys[i]);
      if (!key.empty())
      {
        h.Fields[std::string(key)] = i < values.size() ? std::string(trim(values[i])) : "";
      }
    }
  }
  auto field = [&](const char* key) -> std::string
  {
    const auto it = h.Fields.find(key);
    return it == h.Fields.end() ? std::string() : it->second;
  };
  double rate = 0.0;
  if (!parse(field("DataRate"), rate) || !(rate > 0.0))
  {
    throw Error(path, "TRC header: DataRate '" + field("DataRate") + "' is not a positive number");
  }
  parse(field("NumFrames"), h.DeclaredFrames);
  parse(field("NumMarkers"), h.DeclaredMarkers);

  MarkerTrial trial;
  trial.Rate = rate;
  trial.Units = field("Units").empty() ? "mm" : field("Units");
  const auto labelFields = fields(rows[3]);
  for (std::size_t i = 2; i < labelFields.size(); ++i)
  {
    const std::string_view l = trim(labelFields[i]);
    if (!l.empty())
    {
      trial.Labels.emplace_back(l);
    }
  }
  const std::size_t coordinateColumns = words(rows[4]).size();
  if (trial.Labels.empty() && coordinateColumns >= 3)
  {
    for (std::size_t i = 0; i < coordinateColumns / 3; ++i)
    {
      trial.Labels.push_back("M" + std::to_string(i + 1));
    }
  }
  // Data rows: everything after the two label lines that is not blank.
  std::vector<std::size_t> dataRows;
  std::size_t widest = 0; // markers the widest row carries data for
  for (std::size_t r = 5; r < rows.size(); ++r)
  {
    if (trim(rows[r]).empty())
    {
      continue;
    }
    dataRows.push_back(r);
    const auto cells = fields(rows[r]);
    std::size_t last = cells.size();
    while (last > 0 && trim(cells[last - 1]).empty())
    {
      --last;
    }
    if (last > 2)
    {
      widest = std::max(widest, (last - 3) / 3 + 1);
    }
  }
  const std::size_t labelled = trial.Labels.size();
  const std::size_t declared =
    h.DeclaredMarkers > 0 ? static_cast<std::size_t>(h.DeclaredMarkers) : 0;
  const std::size_t markers = std::max({ labelled, declared, widest });
  if (declared != markers || labelled != markers)
  {
    warn("trc-marker-count: NumMarkers is " + std::to_string(declared) + ", the label line names " +
         std::to_string(labelled) + ", the rows hold data for " + std::to_string(widest) +
         " markers; reading " + std::to_string(markers) + " (unlabelled ones are M<n>)");
  }
  for (std::size_t m = labelled; m < markers; ++m)
  {
    trial.Labels.push_back("M" + std::to_string(m + 1));
  }
  trial.Descriptions.assign(markers, std::string());

  trial.resize(dataRows.size(), markers);
  trial.Residuals.assign(dataRows.size() * markers, 0.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t f = 0; f < dataRows.size(); ++f)
  {
    const std::size_t lineNumber = dataRows[f] + 1;
    const auto cells = fields(rows[dataRows[f]]);
    long long frameNumber = 0;
    if (cells.empty() || !parse(cells[0], frameNumber))
    {
      throw Error(path,
        "line " + std::to_string(lineNumber) + ": frame number '" +
          std::string(cells.empty() ? std::string_view() : trim(cells[0])) + "' is not an integer");
    }
    if (f == 0)
    {
      trial.FirstFrame = frameNumber;
    }
    for (std::size_t m = 0; m < markers; ++m)
    {
      float xyz[3];
      int present = 0;
      for (int k = 0; k < 3; ++k)
      {
        const std::size_t c = 2 + 3 * m + static_cast<std::size_t>(k);
        if (c < cells.size() && !trim(cells[c]).empty())
        {
          if (!parse(cells[c], xyz[k]))
          {
            throw Error(path,
              "line " + std::to_string(lineNumber) + ", column " + std::to_string(c + 1) + ": '" +
                std::string(trim(cells[c])) + "' is not a number");
          }
          ++present;
        }
      }
      float* p = trial.position(f, m);
      if (present == 3)
      {
        p[0] = xyz[0];
        p[1] = xyz[1];
        p[2] = xyz[2];
      }
      else
      {
        p[0] = p[1] = p[2] = nan;
        trial.Residuals[f * markers + m] = -1.0f;
      }
    }
  }
  if (h.DeclaredFrames > 0 && static_cast<std::size_t>(h.DeclaredFrames) != dataRows.size())
  {
    warn(
      std::string(static_cast<std::size_t>(h.DeclaredFrames) > dataRows.size() ? "trc-fewer-rows"
                                                                               : "trc-more-rows") +
      ": NumFrames is " + std::to_string(h.DeclaredFrames) + " but the file holds " +
      std::to_string(dataRows.size()) + " rows; reading the rows");
  }
  if (header)
  {
    *header = std::move(h);
  }
  return trial;
}

void writeTrc(const std::string& path, const MarkerTrial& trial)
{
  writeFileAtomically(path,
    [&](const std::string& temp)
    {
      std::ofstream out(temp, std::ios::binary);
      const std::size_t n = trial.markerCount();
      auto name =
        path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
      out << "PathFileType\t4\t(X/Y/Z)\t" << name << "\n";
      out << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\t"
             "OrigDataStartFrame\tOrigNumFrames\n";
      out << trial.Rate << "\t" << trial.Rate << "\t" << trial.Frames << "\t" << n << "\t"
          << trial.Units << "\t" << trial.Rate << "\t" << trial.FirstFrame << "\t" << trial.Frames
          << "\n";
      out << "Frame#\tTime";
      for (const auto& l : trial.Labels)
      {
        out << "\t" << l << "\t\t";
      }
      out << "\n\t";
      for (std::size_t m = 0; m < n; ++m)
      {
        out << "\tX" << m + 1 << "\tY" << m + 1 << "\tZ" << m + 1;
      }
      out << "\n\n";
      char buffer[64];
      for (std::size_t f = 0; f < trial.Frames; ++f)
      {
        out << trial.FirstFrame + static_cast<long long>(f);
        std::snprintf(buffer, sizeof buffer, "\t%.6f", trial.time(f));
        out << buffer;
        for (std::size_t m = 0; m < n; ++m)
        {
          const float* p = trial.position(f, m);
          if (trial.valid(f, m))
          {
            std::snprintf(buffer,
              sizeof buffer,
              "\t%.9g\t%.9g\t%.9g",
              static_cast<double>(p[0]),
              static_cast<double>(p[1]),
              static_cast<double>(p[2]));
            out << buffer;
          }
          else
          {
            out << "\t\t\t";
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
