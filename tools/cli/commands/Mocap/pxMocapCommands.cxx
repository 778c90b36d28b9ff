// SPDX-License-Identifier: GPL-3.0-or-later
// Motion capture on the command line: `parallax info` for C3D/TRC/BVH, `parallax export`, and
// the readers in ReaderRegistry (so `parallax render trial.c3d` shows the markers).
#include "pxBvhFile.h"
#include "pxC3DFile.h"
#include "pxCliCommand.h"
#include "pxDatasetInfo.h"
#include "pxError.h"
#include "pxMarkerCsv.h"
#include "pxMarkerTrial.h"
#include "pxMocapReaders.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"
#include "pxTrcFile.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <vtkDataObject.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace
{
using nlohmann::json;

/** Valid UTF-8 as it is; otherwise every byte >= 0x80 read as Latin-1 (old C3D writers). */
std::string utf8(const std::string& s)
{
  bool valid = true;
  for (std::size_t i = 0; i < s.size() && valid;)
  {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80         ? 1
                          : (c >> 5) == 6  ? 2
                          : (c >> 4) == 14 ? 3
                          : (c >> 3) == 30 ? 4
                                           : 0;
    if (n == 0 || i + n > s.size())
    {
      valid = false;
      break;
    }
    for (std::size_t k = 1; k < n; ++k)
    {
      valid = valid && (static_cast<unsigned char>(s[i + k]) >> 6) == 2;
    }
    i += n;
  }
  if (valid)
  {
    return s;
  }
  std::string out;
  for (char ch : s)
  {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x80)
    {
      out += ch;
    }
    else
    {
      out += static_cast<char>(0xc0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3f));
    }
  }
  return out;
}

/** Make every string (keys included) valid UTF-8 so the JSON can be printed. */
json sanitized(const json& j)
{
  if (j.is_string())
  {
    return utf8(j.get<std::string>());
  }
  if (j.is_array())
  {
    json out = json::array();
    for (const auto& e : j)
    {
      out.push_back(sanitized(e));
    }
    return out;
  }
  if (j.is_object())
  {
    json out = json::object();
    for (auto it = j.begin(); it != j.end(); ++it)
    {
      out[utf8(it.key())] = sanitized(it.value());
    }
    return out;
  }
  return j;
}

json parameterValue(const parallax::C3DParameter& p)
{
  if (p.Type == -1)
  {
    if (p.Dimensions.size() <= 1 && p.Strings.size() == 1)
    {
      return p.Strings[0];
    }
    return p.Strings;
  }
  json values = json::array();
  for (double v : p.Values)
  {
    if (std::isfinite(v))
    {
      values.push_back(v);
    }
    else
    {
      values.push_back(nullptr);
    }
  }
  if (p.Dimensions.empty() && values.size() == 1)
  {
    return values[0];
  }
  return values;
}

json describeC3D(const std::string& path)
{
  parallax::C3DReadOptions options;
  options.ReadAnalog = false;
  const parallax::C3DFile f = parallax::readC3D(path, options);
  json facts;
  facts["file"] = path;
  facts["format"] = "c3d";
  facts["processor"] = f.Processor;
  facts["storage"] = f.FloatStorage ? "float" : "int16";
  facts["point_scale"] = f.PointScale;
  facts["points"] = f.Points.markerCount();
  facts["frames"] = f.Points.Frames;
  facts["first_frame"] = f.Points.FirstFrame;
  facts["last_frame"] = f.lastFrame();
  facts["point_rate"] = f.Points.Rate;
  facts["units"] = f.Points.Units;
  facts["analog_channels"] = f.analogChannelCount();
  facts["analog_rate"] = f.analogChannelCount() ? f.AnalogRate : 0.0;
  facts["analog_samples_per_frame"] = f.AnalogSamplesPerFrame;
  facts["analog_labels"] = f.AnalogLabels;
  facts["labels"] = f.Points.Labels;
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < f.Points.Frames * f.Points.markerCount(); ++i)
  {
    invalid += std::isnan(f.Points.Positions[3 * i]) ? 1 : 0;
  }
  facts["invalid_samples"] = invalid;
  json events = json::array();
  for (const auto& e : f.Events)
  {
    events.push_back({ { "label", e.Label },
      { "time", e.Time },
      { "context", e.Context },
      { "description", e.Description },
      { "source", e.FromHeader ? "header" : "EVENT" } });
  }
  facts["events"] = events;
  json groups = json::object();
  for (const auto& g : f.Groups)
  {
    json params = json::object();
    for (const auto& p : g.Parameters)
    {
      params[p.Name] = parameterValue(p);
    }
    groups[g.Name] = { { "description", g.Description }, { "parameters", params } };
  }
  facts["groups"] = groups;
  const parallax::C3DRotations& r = f.Rotations;
  std::size_t invalidRotations = 0;
  for (std::size_t i = 0; i < r.Reliability.size(); ++i)
  {
    invalidRotations += r.Reliability[i] < 0.0f ? 1 : 0;
  }
  json rotations = { { "count", r.count() },
    { "labels", r.Labels },
    { "rate", r.Rate },
    { "ratio", r.Ratio },
    { "samples", r.Samples },
    { "invalid_samples", invalidRotations } };
  if (r.Samples > 0 && r.count() > 0 && !r.Matrices.empty())
  {
    // The first sample of every rotation (row-major 4x4; null where invalid).
    json first = json::array();
    for (std::size_t k = 0; k < r.count(); ++k)
    {
      json m = json::array();
      for (int i = 0; i < 16; ++i)
      {
        const float v = r.matrix(0, k)[i];
        m.push_back(std::isfinite(v) ? json(v) : json(nullptr));
      }
      first.push_back(m);
    }
    rotations["first_sample"] = first;
  }
  facts["rotations"] = rotations;
  facts["warnings"] = f.Warnings;
  return facts;
}

/**
 * Gaps of each marker: a gap is a maximal run of invalid frames (leading and trailing runs
 * included); `gaps` is the number of runs, `longest_gap` the longest one in frames.
 */
json gapFacts(const parallax::MarkerTrial& t, std::size_t* totalInvalid, std::size_t* totalGaps)
{
  json markers = json::array();
  *totalInvalid = 0;
  *totalGaps = 0;
  for (std::size_t m = 0; m < t.markerCount(); ++m)
  {
    std::size_t invalid = 0;
    std::size_t gaps = 0;
    std::size_t longest = 0;
    std::size_t run = 0;
    for (std::size_t f = 0; f < t.Frames; ++f)
    {
      if (t.valid(f, m))
      {
        run = 0;
        continue;
      }
      ++invalid;
      gaps += run == 0 ? 1 : 0;
      longest = std::max(longest, ++run);
    }
    markers.push_back({ { "label", t.Labels[m] },
      { "valid_samples", t.Frames - invalid },
      { "invalid_samples", invalid },
      { "gaps", gaps },
      { "longest_gap", longest } });
    *totalInvalid += invalid;
    *totalGaps += gaps;
  }
  return markers;
}

json describeTrc(const std::string& path)
{
  std::vector<std::string> warnings;
  parallax::TrcHeader header;
  const parallax::MarkerTrial t = parallax::readTrc(path, &warnings, &header);
  json facts;
  facts["file"] = path;
  facts["format"] = "trc";
  facts["path_file_type"] = header.PathFileType;
  facts["points"] = t.markerCount();
  facts["frames"] = t.Frames;
  facts["declared_frames"] = header.DeclaredFrames;
  facts["first_frame"] = t.FirstFrame;
  facts["last_frame"] = t.FirstFrame + static_cast<long long>(t.Frames) - 1;
  facts["point_rate"] = t.Rate;
  facts["units"] = t.Units;
  facts["labels"] = t.Labels;
  std::size_t invalid = 0;
  for (std::size_t f = 0; f < t.Frames; ++f)
  {
    for (std::size_t m = 0; m < t.markerCount(); ++m)
    {
      invalid += t.valid(f, m) ? 0 : 1;
    }
  }
  facts["invalid_samples"] = invalid;
  std::size_t gaps = 0;
  facts["markers"] = gapFacts(t, &invalid, &gaps);
  facts["gaps"] = gaps;
  facts["header"] = header.Fields;
  facts["warnings"] = warnings;
  return facts;
}

json describeMarkerCsv(const std::string& path)
{
  std::vector<std::string> warnings;
  const parallax::MarkerTrial t = parallax::readMarkerCsv(path, &warnings);
  json facts;
  facts["file"] = path;
  facts["format"] = "marker-csv";
  facts["points"] = t.markerCount();
  facts["frames"] = t.Frames;
  facts["first_frame"] = t.FirstFrame;
  facts["last_frame"] = t.FirstFrame + static_cast<long long>(t.Frames) - 1;
  facts["point_rate"] = t.Rate;
  facts["units"] = t.Units;
  facts["labels"] = t.Labels;
  std::size_t invalid = 0;
  std::size_t gaps = 0;
  facts["markers"] = gapFacts(t, &invalid, &gaps);
  facts["invalid_samples"] = invalid;
  facts["gaps"] = gaps;
  facts["warnings"] = warnings;
  return facts;
}

json describeBvh(const std::string& path)
{
  const parallax::BvhFile b = parallax::readBvh(path);
  json facts;
  facts["file"] = path;
  facts["format"] = "bvh";
  std::size_t joints = 0;
  std::size_t ends = 0;
  json labels = json::array();
  json roots = json::array();
  for (const auto& j : b.Joints)
  {
    (j.EndSite ? ends : joints) += 1;
    labels.push_back(j.Name);
    if (j.Parent < 0)
    {
      roots.push_back(j.Name);
    }
  }
  facts["joints"] = joints;
  facts["end_sites"] = ends;
  facts["points"] = b.Joints.size();
  facts["channels"] = b.ChannelCount;
  facts["frames"] = b.Frames;
  facts["frame_time"] = b.FrameTime;
  facts["point_rate"] = 1.0 / b.FrameTime;
  facts["first_frame"] = 1;
  facts["last_frame"] = b.Frames;
  facts["roots"] = roots;
  facts["labels"] = labels;
  facts["warnings"] = json::array();
  return facts;
}

std::string lowerExtension(const std::string& path)
{
  std::string ext = parallax::ReaderRegistry::extensionOf(path);
  return ext;
}

std::string textOf(const json& facts)
{
  std::ostringstream out;
  const std::string format = facts.value("format", "");
  out << "File: " << facts.value("file", "") << "\n";
  if (format == "c3d")
  {
    out << "Format: C3D (" << facts["processor"].get<std::string>() << ", "
        << facts["storage"].get<std::string>() << ")\n";
  }
  else
  {
    out << "Format: "
        << (format == "trc"           ? "TRC"
             : format == "marker-csv" ? "marker CSV"
                                      : "BVH")
        << "\n";
  }
  out << "Points: " << facts["points"] << "\n";
  out << "Frames: " << facts["frames"] << " (" << facts["first_frame"] << ".."
      << facts["last_frame"] << ") at " << facts["point_rate"] << " Hz\n";
  if (facts.contains("analog_channels"))
  {
    out << "Analog: " << facts["analog_channels"] << " channels at " << facts["analog_rate"]
        << " Hz\n";
  }
  if (facts.contains("rotations") && facts["rotations"].value("count", 0) > 0)
  {
    out << "Rotations: " << facts["rotations"]["count"] << " (4x4) at "
        << facts["rotations"]["rate"] << " Hz, " << facts["rotations"]["invalid_samples"]
        << " invalid samples\n";
  }
  if (facts.contains("events"))
  {
    out << "Events: " << facts["events"].size() << "\n";
  }
  if (facts.contains("groups"))
  {
    out << "Groups:";
    for (auto it = facts["groups"].begin(); it != facts["groups"].end(); ++it)
    {
      out << " " << (it.key().empty() ? "(unnamed)" : it.key());
    }
    out << "\n";
  }
  std::string labels;
  for (const auto& l : facts["labels"])
  {
    labels += (labels.empty() ? "" : ", ") + l.get<std::string>();
  }
  out << "Labels: " << labels << "\n";
  if (facts.contains("gaps"))
  {
    out << "Units: " << facts.value("units", "") << "\n";
    out << "Gaps: " << facts["gaps"] << " (" << facts["invalid_samples"] << " invalid samples)\n";
    for (const auto& m : facts["markers"])
    {
      if (m["gaps"].get<std::size_t>() > 0)
      {
        out << "  " << m["label"].get<std::string>() << ": " << m["gaps"] << " gaps, "
            << m["invalid_samples"] << " invalid samples, longest " << m["longest_gap"]
            << " frames\n";
      }
    }
  }
  for (const auto& w : facts["warnings"])
  {
    out << "Warning: " << w.get<std::string>() << "\n";
  }
  return out.str();
}

/** `parallax export FILE --format csv|trc|c3d --output OUT`. */
class ExportCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* cmd = app.add_subcommand("export",
      "Convert a motion-capture trial (C3D, TRC, marker CSV, BVH joints) to CSV, TRC or C3D");
    cmd->add_option("file", this->Input, "Input trial")->required();
    cmd->add_option("-o,--output", this->Output, "Output file (written atomically)")->required();
    cmd
      ->add_option("-f,--format", this->Format, "csv, trc or c3d (default: the output's extension)")
      ->check(CLI::IsMember({ "csv", "trc", "c3d" }));
    cmd
      ->add_option("--processor", this->Processor, "C3D output: intel (default), dec (VAX) or mips")
      ->check(CLI::IsMember({ "intel", "dec", "mips" }));
    cmd->add_option("--storage", this->Storage, "C3D output: float (default) or int16 (scaled)")
      ->check(CLI::IsMember({ "float", "int16" }));
    cmd
      ->add_option("--scale",
        this->Scale,
        "C3D int16 output: length per count (default: the input's POINT:SCALE when every "
        "coordinate fits, else max |coordinate| / 32767)")
      ->check(CLI::PositiveNumber);
    this->App = cmd;
    return cmd;
  }

  int run(std::ostream&, std::ostream&, parallax::Reporter& reporter) override
  {
    if (!this->App || !this->App->parsed())
    {
      return 0;
    }
    std::string format = this->Format;
    if (format.empty())
    {
      const std::string ext = lowerExtension(this->Output);
      format = ext.empty() ? std::string() : ext.substr(1);
      if (format != "csv" && format != "trc" && format != "c3d")
      {
        throw parallax::Error(this->Output,
          "cannot tell the export format from the extension; give --format csv|trc|c3d");
      }
    }
    if (format != "c3d" &&
        (!this->Processor.empty() || !this->Storage.empty() || this->Scale > 0.0))
    {
      throw parallax::Error(
        this->Output, "--processor, --storage and --scale apply to C3D output only");
    }
    parallax::C3DWriteOptions c3dOptions;
    c3dOptions.Processor = this->Processor.empty() ? "intel" : this->Processor;
    c3dOptions.FloatStorage = this->Storage != "int16";
    c3dOptions.Scale = this->Scale;
    const std::string inExt = lowerExtension(this->Input);
    std::vector<std::string> warnings;
    if (format == "c3d" && inExt == ".c3d")
    {
      // Whole-file round trip: markers, analog, events and every parameter.
      const parallax::C3DFile file = parallax::readC3D(this->Input);
      for (const auto& w : file.Warnings)
      {
        reporter.warning(this->Input + ": " + w);
      }
      parallax::writeC3D(this->Output, file, c3dOptions);
    }
    else
    {
      const parallax::MarkerTrial trial = parallax::readMarkerTrial(this->Input, &warnings);
      for (const auto& w : warnings)
      {
        reporter.warning(this->Input + ": " + w);
      }
      if (format == "csv")
      {
        parallax::writeMarkerCsv(this->Output, trial);
      }
      else if (format == "trc")
      {
        parallax::writeTrc(this->Output, trial);
      }
      else
      {
        parallax::writeC3D(this->Output, parallax::makeC3DFile(trial), c3dOptions);
      }
    }
    reporter.info("wrote " + this->Output);
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string Input;
  std::string Output;
  std::string Format;
  std::string Processor;
  std::string Storage;
  double Scale = 0.0;
};

const bool exportRegistered =
  parallax::registerCliCommand([] { return std::make_unique<ExportCommand>(); });

const bool infoRegistered = parallax::registerCliInfoProvider({ { ".c3d", ".trc", ".bvh" },
  [](const std::string& path, parallax::Reporter& reporter) -> json
  {
    const std::string ext = lowerExtension(path);
    json facts = ext == ".c3d"   ? describeC3D(path)
                 : ext == ".trc" ? describeTrc(path)
                                 : describeBvh(path);
    facts = sanitized(facts);
    for (const auto& w : facts["warnings"])
    {
      reporter.info(path + ": " + w.get<std::string>());
    }
    return facts;
  },
  textOf });

// Other CSV files go to the next provider or to the generic dataset facts.
const bool csvInfoRegistered = parallax::registerCliInfoProvider({ { ".csv" },
  [](const std::string& path, parallax::Reporter& reporter) -> json
  {
    json facts = sanitized(describeMarkerCsv(path));
    for (const auto& w : facts["warnings"])
    {
      reporter.info(path + ": " + w.get<std::string>());
    }
    return facts;
  },
  textOf,
  [](const std::string& path) { return parallax::isMarkerCsv(path); } });

const bool readersRegistered = parallax::registerCliStartup(
  [] { parallax::registerMocapReaders(parallax::ReaderRegistry::instance()); });
} // namespace
