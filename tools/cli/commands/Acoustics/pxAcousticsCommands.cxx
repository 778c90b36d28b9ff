// SPDX-License-Identifier: GPL-3.0-or-later
// 3-D acoustics on the command line: `parallax hrtf` (SOFA facts, ITD/ILD analysis, plots),
// `parallax binaural` (a sound file rendered from a direction), `parallax ctc` (crosstalk-
// cancellation design and its channel separation), `parallax auralize` (a scene's sounds to a
// file or, through PortAudio, to the sound card), and `parallax info` for .sofa files.
#include "pxAtomicFile.h"
#include "pxAudioOutput.h"
#include "pxCliCommand.h"
#include "pxCrosstalkCanceller.h"
#include "pxError.h"
#include "pxHeadTrial.h"
#include "pxHrtfAnalysis.h"
#include "pxHrtfLookup.h"
#include "pxHrtfSet.h"
#include "pxLineChart.h"
#include "pxOfflineRenderer.h"
#include "pxReporter.h"
#include "pxScene.h"
#include "pxSceneFile.h"
#include "pxSoundFile.h"
#include "pxSoundScene.h"
#include "pxStreamingRenderer.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <tuple>

namespace
{
using nlohmann::json;
constexpr double Pi = 3.14159265358979323846;

void checkSoundOutput(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(),
    ext.end(),
    ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".wav" && ext != ".flac")
  {
    throw parallax::Error(path, "unsupported sound file type '" + ext + "' (write .wav or .flac)");
  }
}

void checkOutputFolder(const std::string& path)
{
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
  {
    throw parallax::Error(path, "the output folder does not exist");
  }
}

std::string bandName(double f)
{
  std::ostringstream s;
  s << static_cast<int>(std::lround(f));
  return s.str();
}

std::string siblingPath(const std::string& path, const std::string& suffix)
{
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
}

json hrtfFacts(const std::string& path, double rate, bool analysis)
{
  const parallax::HrtfSet set = parallax::HrtfSet::load(path, rate);
  json j;
  j["file"] = path;
  j["title"] = set.title() == "(missing)" ? std::string() : set.title();
  j["directions"] = set.size();
  j["taps"] = set.taps();
  j["sample_rate"] = set.sampleRate();
  j["file_sample_rate"] = set.fileSampleRate();
  double minEl = 1e9, maxEl = -1e9, minR = 1e9, maxR = -1e9;
  for (const auto& d : set.directions())
  {
    minEl = std::min(minEl, d.Elevation);
    maxEl = std::max(maxEl, d.Elevation);
    minR = std::min(minR, d.Distance);
    maxR = std::max(maxR, d.Distance);
  }
  j["elevation_range_deg"] = { minEl, maxEl };
  j["distance_range_m"] = { minR, maxR };
  if (!analysis)
  {
    return j;
  }
  const auto a = parallax::HrtfAnalysis::analyze(set);
  j["itd_max_ms"] = a.maxAbsItdCrossCorrelation() * 1e3;
  j["itd_max_onset_ms"] = a.maxAbsItdOnset() * 1e3;
  j["itd_method"] = "cross-correlation after a 750 Hz low-pass (onset: -20 dB threshold)";
  const auto maxIld = a.maxAbsIld();
  json ild = json::object(), ildH = json::object();
  std::vector<int> horizontal;
  for (int i = 0; i < set.size(); ++i)
  {
    if (std::abs(set.directions()[i].Elevation) < 1e-3)
    {
      horizontal.push_back(i);
    }
  }
  for (std::size_t b = 0; b < a.Centres.size(); ++b)
  {
    ild[bandName(a.Centres[b])] = maxIld[b];
    double m = 0;
    for (int i : horizontal)
    {
      m = std::max(m, std::abs(a.Ild[i][b]));
    }
    ildH[bandName(a.Centres[b])] = m;
  }
  j["ild_max_db"] = ild;
  j["ild_max_horizontal_db"] = ildH;
  // Horizontal plane, sorted by azimuth, with Woodworth's model (a = 8.75 cm).
  std::sort(horizontal.begin(),
    horizontal.end(),
    [&](int x, int y) { return set.directions()[x].Azimuth < set.directions()[y].Azimuth; });
  json rows = json::array();
  double sum = 0;
  int count = 0;
  for (int i : horizontal)
  {
    const double az = set.directions()[i].Azimuth;
    const double w = parallax::HrtfAnalysis::woodworthItd(az, 0);
    json row;
    row["azimuth"] = az;
    row["itd_ms"] = a.ItdCrossCorrelation[i] * 1e3;
    row["itd_onset_ms"] = a.ItdOnset[i] * 1e3;
    row["woodworth_ms"] = w * 1e3;
    json bands = json::object();
    for (std::size_t b = 0; b < a.Centres.size(); ++b)
    {
      bands[bandName(a.Centres[b])] = a.Ild[i][b];
    }
    row["ild_db"] = bands;
    rows.push_back(row);
    if (az <= 180 + 1e-9)
    {
      sum += std::pow(a.ItdOnset[i] - w, 2);
      ++count;
    }
  }
  j["horizontal"] = rows;
  if (count)
  {
    j["itd_onset_rms_to_woodworth_ms"] = std::sqrt(sum / count) * 1e3;
  }
  return j;
}

std::string hrtfText(const json& j)
{
  std::ostringstream s;
  s << std::setprecision(4);
  const std::string title = j.value("title", std::string());
  s << "HRTF (SOFA, SimpleFreeFieldHRIR)" << (title.empty() ? "" : ": " + title) << "\n"
    << "Directions: " << j["directions"].get<int>() << ", " << j["taps"].get<int>() << " taps at "
    << std::setprecision(8) << j["sample_rate"].get<double>() << " Hz\n"
    << std::setprecision(4) << "Elevation: " << j["elevation_range_deg"][0].get<double>() << " to "
    << j["elevation_range_deg"][1].get<double>() << " deg\n";
  if (j.contains("itd_max_ms"))
  {
    s << "ITD max: " << j["itd_max_ms"].get<double>() << " ms (cross-correlation, 750 Hz), "
      << j["itd_max_onset_ms"].get<double>() << " ms (onset)\n";
    s << "ILD max (horizontal plane / all directions), dB:";
    for (double f : parallax::HrtfAnalysis::octaveCentres())
    {
      const std::string key = bandName(f);
      s << "\n  " << std::setw(5) << key << " Hz " << std::setw(6)
        << j["ild_max_horizontal_db"][key].get<double>() << " / " << std::setw(6)
        << j["ild_max_db"][key].get<double>();
    }
    s << "\n";
  }
  return s.str();
}

class HrtfCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* cmd = app.add_subcommand(
      "hrtf", "Facts and ITD/ILD analysis of a SOFA HRTF file (default: the MIT KEMAR set)");
    cmd->add_option("file", this->File, "SOFA file")->required();
    cmd->add_flag("--json", this->Json, "Print the facts as JSON");
    cmd->add_option("--plot",
      this->Plot,
      "Write ITD over azimuth to this PNG, and ILD per octave band to NAME-ild.png");
    cmd->add_option("--rate", this->Rate, "Resample to this rate first (Hz)");
    this->App = cmd;
    return cmd;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter&) override
  {
    if (!this->App || !this->App->parsed())
    {
      return 0;
    }
    if (!this->Plot.empty())
    {
      checkOutputFolder(this->Plot);
    }
    const json j = hrtfFacts(this->File, this->Rate, true);
    if (!this->Plot.empty())
    {
      parallax::LineChart itd;
      itd.Title = "Interaural time difference, horizontal plane";
      itd.XLabel = "azimuth (deg, SOFA: 90 = left)";
      itd.YLabel = "ITD (ms, right - left arrival)";
      parallax::LineChart::Series x{ "cross-correlation (750 Hz low-pass)", {} },
        o{ "onset (-20 dB)", {} }, w{ "Woodworth, a = 8.75 cm", {} };
      parallax::LineChart ild;
      ild.Title = "Interaural level difference per octave band, horizontal plane";
      ild.XLabel = itd.XLabel;
      ild.YLabel = "ILD (dB, left - right)";
      std::vector<parallax::LineChart::Series> bands;
      for (const char* b : { "500", "1000", "2000", "4000", "8000", "16000" })
      {
        bands.push_back({ std::string(b) + " Hz", {} });
      }
      for (const auto& row : j["horizontal"])
      {
        double az = row["azimuth"].get<double>();
        az = az > 180 ? az - 360 : az;
        itd.X.push_back(az);
        x.Y.push_back(row["itd_ms"].get<double>());
        o.Y.push_back(row["itd_onset_ms"].get<double>());
        w.Y.push_back(row["woodworth_ms"].get<double>());
        for (auto& s : bands)
        {
          s.Y.push_back(row["ild_db"][s.Name.substr(0, s.Name.size() - 3)].get<double>());
        }
      }
      // Sorted by signed azimuth so the lines do not jump at 180 degrees.
      std::vector<std::size_t> order(itd.X.size());
      for (std::size_t i = 0; i < order.size(); ++i)
      {
        order[i] = i;
      }
      std::sort(order.begin(),
        order.end(),
        [&](std::size_t a, std::size_t b) { return itd.X[a] < itd.X[b]; });
      auto permute = [&](std::vector<double>& v)
      {
        std::vector<double> r;
        for (std::size_t i : order)
        {
          r.push_back(v[i]);
        }
        v = r;
      };
      permute(itd.X);
      permute(x.Y);
      permute(o.Y);
      permute(w.Y);
      for (auto& s : bands)
      {
        permute(s.Y);
      }
      ild.X = itd.X;
      itd.Lines = { x, o, w };
      ild.Lines = bands;
      itd.writePng(this->Plot);
      ild.writePng(siblingPath(this->Plot, "-ild"));
    }
    if (this->Json)
    {
      out << j.dump(2) << "\n";
    }
    else
    {
      out << hrtfText(j);
    }
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string File;
  std::string Plot;
  double Rate = 0;
  bool Json = false;
};

std::string hrtfOrDefault(const std::string& path)
{
  return path.empty() ? parallax::HrtfSet::defaultPath() : path;
}

class BinauralCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* cmd = app.add_subcommand("binaural",
      "Render a sound file from a direction for headphones (two channels, left ear first)");
    cmd->add_option("--hrtf", this->Hrtf, "SOFA file (default: the MIT KEMAR set)");
    cmd->add_option("--source", this->Source, "Input sound file (mono; several channels are mixed)")
      ->required();
    cmd->add_option("--azimuth", this->Azimuth, "Degrees, SOFA convention: 90 = left, -90 = right")
      ->required();
    cmd->add_option("--elevation", this->Elevation, "Degrees, 90 = up")
      ->check(CLI::Range(-90.0, 90.0));
    cmd
      ->add_option(
        "--distance", this->Distance, "Metres (gain 1 at 1 m, 1/r beyond; propagation delay r/c)")
      ->check(CLI::Range(0.01, 10000.0));
    cmd->add_option("--gain", this->GainDb, "Extra gain in dB");
    cmd->add_option("-o,--output", this->Output, "Output .wav (32-bit float) or .flac")->required();
    this->App = cmd;
    return cmd;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    if (!this->App || !this->App->parsed())
    {
      return 0;
    }
    if (!std::isfinite(this->Azimuth))
    {
      throw parallax::Error("--azimuth", "must be a finite number of degrees");
    }
    checkOutputFolder(this->Output);
    checkSoundOutput(this->Output);
    const parallax::SoundBuffer input = parallax::SoundFile::read(this->Source);
    if (input.Channels.size() > 1)
    {
      reporter.warning(this->Source + ": " + std::to_string(input.Channels.size()) +
                       " channels mixed down to mono");
    }
    if (input.SampleRate < 8000)
    {
      throw parallax::Error(this->Source,
        "sample rate " + std::to_string(input.SampleRate) +
          " Hz is below the 8000 Hz this renderer supports");
    }
    const parallax::HrtfSet set =
      parallax::HrtfSet::load(hrtfOrDefault(this->Hrtf), input.SampleRate);
    const parallax::HrtfLookup lookup(set);
    parallax::OfflineRenderer::Source src;
    src.Signal = input.mono();
    src.Gain = std::pow(10.0, this->GainDb / 20.0);
    const double a = this->Azimuth * Pi / 180, e = this->Elevation * Pi / 180, r = this->Distance;
    const parallax::Vec3 p{
      -r * std::cos(e) * std::sin(a), r * std::sin(e), -r * std::cos(e) * std::cos(a)
    };
    src.Position = [p](double) { return p; };
    parallax::BinauralRenderer::Settings settings;
    const parallax::SoundBuffer result =
      parallax::OfflineRenderer::renderBinaural(lookup, { src }, {}, 0.0, settings, &reporter);
    std::size_t clipped = 0;
    parallax::SoundFile::write(this->Output, result, &clipped);
    if (clipped)
    {
      reporter.warning(this->Output + ": " + std::to_string(clipped) + " samples clipped");
    }
    float peak = 0;
    for (const auto& c : result.Channels)
    {
      for (float v : c)
      {
        peak = std::max(peak, std::abs(v));
      }
    }
    out << "Wrote " << this->Output << ": " << result.frames() << " frames, 2 channels at "
        << result.SampleRate << " Hz, peak " << std::setprecision(3)
        << 20 * std::log10(std::max(peak, 1e-12f)) << " dBFS\n";
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string Hrtf, Source, Output;
  double Azimuth = 0, Elevation = 0, Distance = 1.0, GainDb = 0;
};

std::vector<double> parseSpeakers(const std::string& text)
{
  std::vector<double> v;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ','))
  {
    try
    {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size() || !std::isfinite(v.back()))
      {
        throw std::invalid_argument(item);
      }
    }
    catch (const std::exception&)
    {
      throw parallax::Error("--speakers", "expected two azimuths in degrees, as -30,30");
    }
  }
  if (v.size() != 2 || v[0] == v[1])
  {
    throw parallax::Error("--speakers", "expected two different azimuths in degrees, as -30,30");
  }
  return v;
}

class CtcCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* cmd = app.add_subcommand("ctc",
      "Design crosstalk cancellation for two loudspeakers and report the channel separation");
    cmd->add_option("--hrtf", this->Hrtf, "SOFA file (default: the MIT KEMAR set)");
    cmd
      ->add_option("--speakers",
        this->Speakers,
        "Loudspeaker azimuths in degrees (SOFA: positive = left), as -30,30")
      ->capture_default_str();
    cmd->add_option("--beta", this->Beta, "Regularisation")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
    cmd
      ->add_option(
        "--beta-outside", this->BetaOutside, "Regularisation outside --band (default: --beta)")
      ->check(CLI::NonNegativeNumber);
    cmd->add_option("--band", this->Band, "Band of --beta in Hz, as 100,18000");
    cmd->add_option("--taps", this->Taps, "Filter length (power of two)")->capture_default_str();
    cmd->add_option("--distance", this->Distance, "Loudspeaker distance in metres")
      ->check(CLI::Range(0.5, 100.0))
      ->capture_default_str();
    cmd->add_option("--rate", this->Rate, "Resample the HRTFs to this rate (Hz)");
    cmd->add_option("--report", this->Report, "Write the report as JSON")->required();
    cmd->add_option("--plot", this->Plot, "Write the separation over frequency to this PNG");
    this->App = cmd;
    return cmd;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter&) override
  {
    if (!this->App || !this->App->parsed())
    {
      return 0;
    }
    using parallax::CrosstalkCanceller;
    const std::vector<double> az = parseSpeakers(this->Speakers);
    checkOutputFolder(this->Report);
    if (!this->Plot.empty())
    {
      checkOutputFolder(this->Plot);
    }
    CrosstalkCanceller::Settings s;
    s.Beta = this->Beta;
    s.BetaOutside = this->BetaOutside;
    s.Taps = this->Taps;
    if (!this->Band.empty())
    {
      const std::vector<double> band = parseSpeakers(this->Band);
      s.BandLowHz = std::min(band[0], band[1]);
      s.BandHighHz = std::max(band[0], band[1]);
    }
    const parallax::HrtfSet set = parallax::HrtfSet::load(hrtfOrDefault(this->Hrtf), this->Rate);
    if (set.taps() > s.Taps)
    {
      throw parallax::Error(
        "--taps", "must be at least the HRIR length " + std::to_string(set.taps()));
    }
    const parallax::HrtfLookup lookup(set);
    CrosstalkCanceller::Geometry g;
    g.LeftAzimuth = std::max(az[0], az[1]);
    g.RightAzimuth = std::min(az[0], az[1]);
    g.Distance = this->Distance;
    const int plantTaps = set.taps() + 32;
    const auto plant = CrosstalkCanceller::plant(lookup, g, plantTaps);
    const auto t0 = std::chrono::steady_clock::now();
    const auto filters = CrosstalkCanceller::designClosedForm(plant, s);
    const auto t1 = std::chrono::steady_clock::now();
    const auto sep = CrosstalkCanceller::separation(plant, filters);
    CrosstalkCanceller::Settings exact = s;
    exact.Beta = 0;
    exact.BetaOutside = -1;
    const auto iterative = CrosstalkCanceller::designIterative(plant, exact);

    json j;
    j["hrtf"] = set.path();
    j["sample_rate"] = set.sampleRate();
    j["speakers_deg"] = { g.LeftAzimuth, g.RightAzimuth };
    j["speaker_distance_m"] = g.Distance;
    j["beta"] = s.Beta;
    j["taps"] = filters.Taps;
    j["modelling_delay_samples"] = filters.ModellingDelay;
    j["separation_band_hz"] = { 400, 16000 };
    j["separation_db_mean"] = sep.MeanDb;
    j["separation_db_min"] = sep.MinDb;
    j["filter_gain_db"] = filters.GainDb;
    j["design_time_ms"] = std::chrono::duration<double, std::milli>(t1 - t0).count();
    j["iterative"] = { { "divergent_bins", iterative.DivergentBins },
      { "unconverged_bins", iterative.UnconvergedBins },
      { "bins", iterative.Bins },
      { "divergent_fraction", double(iterative.DivergentBins) / iterative.Bins },
      { "handling", "closed form with beta where |K| >= 1" } };
    // The same filters heard by a head that is not where they were designed for.
    json mismatch = json::array();
    struct Case
    {
      const char* Name;
      double Yaw, Front, Left;
    };
    for (const Case& c : { Case{ "yaw 5 deg", 5, 0, 0 },
           Case{ "yaw 10 deg", 10, 0, 0 },
           Case{ "shift 1 cm left", 0, 0, 0.01 },
           Case{ "shift 2 cm left", 0, 0, 0.02 },
           Case{ "shift 5 cm forward", 0, 0.05, 0 } })
    {
      CrosstalkCanceller::Geometry m = g;
      m.HeadYaw = c.Yaw;
      m.ShiftFront = c.Front;
      m.ShiftLeft = c.Left;
      const auto ms =
        CrosstalkCanceller::separation(CrosstalkCanceller::plant(lookup, m, plantTaps), filters);
      mismatch.push_back({ { "head", c.Name },
        { "yaw_deg", c.Yaw },
        { "shift_front_m", c.Front },
        { "shift_left_m", c.Left },
        { "separation_db_mean", ms.MeanDb },
        { "separation_db_min", ms.MinDb } });
    }
    j["mismatched_head"] = mismatch;
    parallax::writeTextAtomically(this->Report, j.dump(2) + "\n");
    if (!this->Plot.empty())
    {
      parallax::LineChart chart;
      chart.Title = "Channel separation at the ears (mean of both ears)";
      chart.XLabel = "frequency (kHz)";
      chart.YLabel = "separation (dB)";
      std::vector<std::pair<std::string, CrosstalkCanceller::Separation>> curves{ { "matched head",
        sep } };
      for (const auto& [name, yawDeg, left] :
        { std::tuple<const char*, double, double>{ "head turned 5 deg", 5, 0 },
          std::tuple<const char*, double, double>{ "head shifted 1 cm", 0, 0.01 } })
      {
        CrosstalkCanceller::Geometry m = g;
        m.HeadYaw = yawDeg;
        m.ShiftLeft = left;
        curves.emplace_back(name,
          CrosstalkCanceller::separation(CrosstalkCanceller::plant(lookup, m, plantTaps), filters));
      }
      for (std::size_t k = 0; k < sep.Frequency.size(); k += 4)
      {
        if (sep.Frequency[k] >= 100 && sep.Frequency[k] <= 20000)
        {
          chart.X.push_back(sep.Frequency[k] / 1000);
        }
      }
      for (const auto& [name, c] : curves)
      {
        parallax::LineChart::Series line{ name, {} };
        for (std::size_t k = 0; k < c.Frequency.size(); k += 4)
        {
          if (c.Frequency[k] >= 100 && c.Frequency[k] <= 20000)
          {
            line.Y.push_back(std::min(0.5 * (c.LeftDb[k] + c.RightDb[k]), 120.0));
          }
        }
        chart.Lines.push_back(line);
      }
      chart.writePng(this->Plot);
    }
    out << std::setprecision(4) << "Crosstalk cancellation at " << g.LeftAzimuth << "/"
        << g.RightAzimuth << " deg, beta " << s.Beta << ", " << filters.Taps
        << " taps: separation mean " << sep.MeanDb << " dB, min " << sep.MinDb
        << " dB (400 Hz - 16 kHz), filter gain " << filters.GainDb << " dB\n";
    return 0;
  }

private:
  CLI::App* App = nullptr;
  std::string Hrtf, Report, Plot, Band;
  std::string Speakers = "-30,30";
  double Beta = 1e-3, BetaOutside = -1, Distance = 2.0, Rate = 0;
  int Taps = 4096;
};

class AuralizeCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* cmd = app.add_subcommand("auralize",
      "Render the sound sources of a scene's \"sounds\" section for its listener, to a file or "
      "to the sound card");
    cmd->add_option("scene", this->Scene, "Scene file (*.parallax.json)");
    cmd->add_option("-o,--output", this->Output, "Output .wav (32-bit float) or .flac");
    cmd->add_flag("--ctc",
      this->Ctc,
      "Loudspeaker feeds with crosstalk cancellation instead of headphone signals");
    cmd->add_flag("--no-track",
      this->NoTrack,
      "With --ctc: keep the filters of the calibrated head instead of recomputing them from "
      "the tracked head");
    cmd->add_flag("--head-pose",
      this->HeadPose,
      "Listen from the scene's viewer set-up: its \"head_pose\" section (the Display dock's "
      "head pose) instead of the sounds section's listener");
    cmd->add_option("--head-trial",
      this->HeadTrialFile,
      "Listener's head from a motion-capture trial (C3D, TRC or marker CSV): the head segment "
      "fitted in every frame (least squares, as `parallax fit`), its pose the listener's");
    cmd
      ->add_option("--head-segment",
        this->HeadSegment,
        "With --head-trial: \"markers A,B,C[,...]\" (or markers=A,B,C) or a segment-definition "
        "file (FILE or FILE:SEGMENT, as `parallax fit --segments` takes it)")
      ->capture_default_str();
    cmd->add_option("--head-static",
      this->HeadStatic,
      "With --head-trial: static trial for the segment model (default: the trial's first frame "
      "with every head marker)");
    cmd->add_option("--head-up", this->HeadUp, "With --head-trial: the lab's up axis, z or y")
      ->check(CLI::IsMember({ "y", "z" }))
      ->capture_default_str();
    cmd->add_option("--head-facing",
      this->HeadFacing,
      "With --head-trial: scene yaw (degrees) the subject faced at the reference, unless the "
      "segment has the Plug-in Gait head markers LFHD, RFHD, LBHD, RBHD");
    cmd->add_flag("--play", this->Play, "Play in real time through PortAudio (the sound card)");
    cmd->add_option(
      "--device", this->Device, "With --play: output device (name, part of a name, or index)");
    cmd
      ->add_option("--latency",
        this->Latency,
        "With --play: suggested output latency in seconds (default: the device's low latency)")
      ->check(CLI::Range(0.0, 2.0));
    cmd->add_flag("--list-devices", this->List, "List the sound output devices and exit");
    this->App = cmd;
    return cmd;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    if (!this->App || !this->App->parsed())
    {
      return 0;
    }
    if (this->List)
    {
      const auto devices = parallax::AudioOutput::outputDevices();
      out << parallax::AudioOutput::version() << ": " << devices.size() << " output device(s)\n";
      for (const auto& d : devices)
      {
        out << std::setprecision(4) << "  " << d.Index << ": '" << d.Name << "' (" << d.HostApi
            << "), " << d.Channels << " channels, " << std::setprecision(10) << d.DefaultSampleRate
            << std::setprecision(4) << " Hz, latency low " << d.LowLatency * 1e3 << " ms / high "
            << d.HighLatency * 1e3 << " ms" << (d.Default ? ", default" : "") << "\n";
      }
      return 0;
    }
    if (this->Scene.empty())
    {
      throw parallax::Error("auralize", "give a scene file");
    }
    if (this->Output.empty() && !this->Play)
    {
      throw parallax::Error("auralize", "give --output FILE, --play, or both");
    }
    if (!this->Output.empty())
    {
      checkOutputFolder(this->Output);
      checkSoundOutput(this->Output);
    }
    const parallax::Scene scene = parallax::SceneFile::load(this->Scene);
    const auto it = scene.Extensions.find("sounds");
    if (it == scene.Extensions.end())
    {
      throw parallax::Error(this->Scene, "has no \"sounds\" section (see docs/user/acoustics.md)");
    }
    parallax::SoundScene sounds =
      parallax::SoundScene::parse(it->second, this->Scene, scene.BaseDir);
    if (this->NoTrack)
    {
      sounds.TrackHead = false;
    }
    if (this->HeadPose)
    {
      const auto head = scene.Extensions.find("head_pose");
      if (head == scene.Extensions.end())
      {
        throw parallax::Error(this->Scene, "has no \"head_pose\" section for --head-pose");
      }
      // {"position": [x, y, z], "yaw": deg, "pitch": deg, "roll": deg} (pxViewerSetup.h).
      const json j = json::parse(head->second, nullptr, false);
      parallax::SoundScene::Keyframe k;
      auto bad = [this](const std::string& what)
      { return parallax::Error(this->Scene, "head_pose" + what); };
      if (!j.is_object())
      {
        throw bad(": expected an object");
      }
      if (j.contains("position"))
      {
        const json& p = j["position"];
        if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
            !p[2].is_number())
        {
          throw bad(".position: must be [x, y, z] in metres");
        }
        k.Position = { p[0].get<double>(), p[1].get<double>(), p[2].get<double>() };
      }
      for (auto [key, value] : { std::pair<const char*, double*>{ "yaw", &k.Yaw },
             std::pair<const char*, double*>{ "pitch", &k.Pitch },
             std::pair<const char*, double*>{ "roll", &k.Roll } })
      {
        if (j.contains(key))
        {
          if (!j[key].is_number() || !std::isfinite(j[key].get<double>()))
          {
            throw bad(std::string(".") + key + ": must be a number of degrees");
          }
          *value = j[key].get<double>();
        }
      }
      sounds.Listener = { k };
    }
    if (!this->HeadTrialFile.empty())
    {
      if (this->HeadPose)
      {
        throw parallax::Error("auralize", "give --head-pose or --head-trial, not both");
      }
      parallax::HeadTrial::Options h;
      parallax::HeadTrial::parseSegmentArgument(this->HeadSegment, h);
      h.StaticTrial = this->HeadStatic;
      h.Up = this->HeadUp;
      h.FacingYaw = this->HeadFacing;
      const parallax::HeadTrial::Result trial = parallax::HeadTrial::fit(this->HeadTrialFile, h);
      sounds.Listener = trial.Keyframes;
      sounds.Trajectory = this->HeadTrialFile;
      std::ostringstream line;
      line << std::setprecision(4) << "Head from " << this->HeadTrialFile << ": segment of "
           << (h.Markers.empty() ? h.SegmentFile : std::to_string(h.Markers.size()) + " markers")
           << " fitted in " << trial.Fitted << " of " << trial.Frames << " frames, mean RMS "
           << trial.MeanRms << " " << trial.Units << ", orientation at the reference ";
      if (trial.OrientationFromMarkers)
      {
        line << "from LFHD/RFHD/LBHD/RBHD\n";
      }
      else
      {
        line << "upright, facing yaw " << h.FacingYaw << " deg\n";
      }
      out << line.str();
    }
    auto nodePosition = [&scene](const std::string& name) -> std::optional<parallax::Vec3>
    {
      for (parallax::NodeId id : scene.depthFirst())
      {
        if (scene.at(id).Name == name)
        {
          return scene.worldTransform(id).applyPoint({ 0, 0, 0 });
        }
      }
      return std::nullopt;
    };
    const std::string what = this->Ctc ? (std::string("loudspeakers with crosstalk cancellation") +
                                           (sounds.TrackHead ? "" : " (not tracked)"))
                                       : std::string("headphones (binaural)");
    if (!this->Output.empty())
    {
      const parallax::SoundBuffer result = sounds.render(this->Ctc, nodePosition, &reporter);
      std::size_t clipped = 0;
      parallax::SoundFile::write(this->Output, result, &clipped);
      if (clipped)
      {
        reporter.warning(this->Output + ": " + std::to_string(clipped) + " samples clipped");
      }
      out << "Wrote " << this->Output << ": " << result.frames() << " frames, 2 channels at "
          << result.SampleRate << " Hz, " << sounds.Sources.size() << " sources, " << what << "\n";
    }
    if (this->Play)
    {
      this->play(sounds, nodePosition, what, out, reporter);
    }
    return 0;
  }

private:
  void play(const parallax::SoundScene& sounds,
    const parallax::SoundScene::NodeLookup& nodePosition,
    const std::string& what,
    std::ostream& out,
    parallax::Reporter& reporter)
  {
    std::shared_ptr<parallax::StreamingRenderer> renderer =
      sounds.stream(this->Ctc, nodePosition, true);
    parallax::AudioOutput::Options o;
    o.Device = this->Device;
    o.SampleRate = renderer->sampleRate();
    o.BlockSize = renderer->blockSize();
    o.Latency = this->Latency;
    const std::size_t total = renderer->frames() + static_cast<std::size_t>(renderer->latency());
    parallax::AudioOutput output(o,
      [renderer, total](float* left, float* right, int)
      {
        renderer->next(left, right);
        return renderer->position() < total;
      });
    const auto& info = output.info();
    out << "Playing " << sounds.Sources.size() << " sources (" << what << ") on " << info.text()
        << std::endl;
    const auto t0 = std::chrono::steady_clock::now();
    output.start();
    const bool complete = output.wait([&reporter] { return reporter.cancelled(); });
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out << std::setprecision(4) << (complete ? "Played " : "Stopped after ") << output.blocks()
        << " blocks (" << output.blocks() * o.BlockSize / o.SampleRate << " s of audio in "
        << seconds << " s), " << output.underflows() << " underflows\n";
  }

  CLI::App* App = nullptr;
  std::string Scene, Output, Device;
  std::string HeadTrialFile, HeadStatic, HeadUp = "z";
  std::string HeadSegment = "markers LFHD,RFHD,LBHD,RBHD";
  double HeadFacing = 0;
  double Latency = -1;
  bool Ctc = false, NoTrack = false, Play = false, List = false, HeadPose = false;
};

const bool registeredAuralize =
  parallax::registerCliCommand([] { return std::make_unique<AuralizeCommand>(); });
const bool registeredHrtf =
  parallax::registerCliCommand([] { return std::make_unique<HrtfCommand>(); });
const bool registeredBinaural =
  parallax::registerCliCommand([] { return std::make_unique<BinauralCommand>(); });
const bool registeredCtc =
  parallax::registerCliCommand([] { return std::make_unique<CtcCommand>(); });
const bool registeredInfo = parallax::registerCliInfoProvider({ { ".sofa" },
  [](const std::string& path, parallax::Reporter&) { return hrtfFacts(path, 0, false); },
  [](const json& facts) { return hrtfText(facts); } });
} // namespace
