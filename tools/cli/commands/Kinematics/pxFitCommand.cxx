// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax fit`: least-squares segment poses (seed VI) from a static and a dynamic trial.
#include "pxAtomicFile.h"
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxGapFilling.h"
#include "pxMarkerTrial.h"
#include "pxReporter.h"
#include "pxSegmentDefinition.h"
#include "pxSegmentFitter.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace
{
using nlohmann::json;

std::string number(double v)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.10g", v);
  return buffer;
}

json finiteOrNull(double v)
{
  return std::isfinite(v) ? json(v) : json(nullptr);
}

class FitCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* cmd = app.add_subcommand("fit",
      "Fit rigid segments to marker trajectories (least squares, seed VI) and write their poses");
    cmd->add_option("--static", this->Static, "Static (reference) trial: C3D, TRC or marker CSV")
      ->required();
    cmd->add_option("--dynamic", this->Dynamic, "Dynamic trial to fit")->required();
    cmd->add_option("--segments", this->Segments, "Segment definitions (JSON)")->required();
    cmd
      ->add_option("-o,--output",
        this->Output,
        "Pose CSV: frame,time,segment,valid,degenerate,n_markers,r00..r22,px,py,pz,rms")
      ->required();
    cmd->add_flag("--json", this->Json, "Print a JSON summary on stdout");
    this->ReferenceOption = cmd->add_option("--reference-frame",
      this->ReferenceFrame,
      "Use this frame of the static trial (file frame number) instead of the mean");
    cmd->add_option("--reference-pose",
      this->ReferencePose,
      "R_ref and p_ref of the static trial, 12 numbers r00,r01,r02,r10,...,r22,px,py,pz: local "
      "coordinates x = R_ref^T (y_ref - p_ref) (default identity and 0)");
    cmd->add_option("--degeneracy-ratio",
      this->DegeneracyRatio,
      "Flag frames whose singular value ratio s2/s1 is below this (default 0.01)");
    cmd->add_option("--spline-gap",
      this->SplineGap,
      "Before fitting, fill gaps of at most this many frames in the dynamic trial by cubic "
      "splines (0: no filling)");
    cmd->add_option("--joints-output",
      this->JointsOutput,
      "Joint-angle CSV (frame,time,joint,sequence,angle1,angle2,angle3; degrees) for the "
      "joints of the segment file");
    return cmd;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    using namespace parallax;
    const SegmentSet set = SegmentSet::read(this->Segments);
    std::vector<std::string> warnings;
    const MarkerTrial still = readMarkerTrial(this->Static, &warnings);
    MarkerTrial trial = readMarkerTrial(this->Dynamic, &warnings);
    for (const std::string& w : warnings)
    {
      reporter.warning(w);
    }
    if (still.Frames == 0)
    {
      throw Error(this->Static, "the static trial has no frames");
    }
    if (!(this->DegeneracyRatio >= 0.0 && this->DegeneracyRatio < 1.0))
    {
      throw Error("--degeneracy-ratio", "expected a number in [0, 1)");
    }
    ReferenceOptions reference;
    if (this->ReferenceOption->count() > 0)
    {
      const long long f = this->ReferenceFrame - still.FirstFrame;
      if (f < 0 || f >= static_cast<long long>(still.Frames))
      {
        throw Error(this->Static,
          "--reference-frame " + std::to_string(this->ReferenceFrame) +
            " is outside the trial's frames " + std::to_string(still.FirstFrame) + ".." +
            std::to_string(still.FirstFrame + static_cast<long long>(still.Frames) - 1));
      }
      reference.Frame = static_cast<std::size_t>(f);
    }
    if (!this->ReferencePose.empty())
    {
      std::vector<double> v;
      std::stringstream list(this->ReferencePose);
      std::string cell;
      while (std::getline(list, cell, ','))
      {
        try
        {
          std::size_t used = 0;
          v.push_back(std::stod(cell, &used));
          if (used != cell.size() || !std::isfinite(v.back()))
          {
            throw std::invalid_argument(cell);
          }
        }
        catch (const std::exception&)
        {
          throw Error("--reference-pose", "'" + cell + "' is not a number");
        }
      }
      if (v.size() != 12)
      {
        throw Error("--reference-pose", "expected 12 comma-separated numbers (R row by row, p)");
      }
      for (int i = 0; i < 9; ++i)
      {
        reference.R[i] = v[i];
      }
      reference.p = { v[9], v[10], v[11] };
    }
    std::size_t filled = 0;
    if (this->SplineGap > 0)
    {
      filled = fillGapsSpline(trial, static_cast<std::size_t>(this->SplineGap), {}, this->Dynamic);
    }
    RigidFitOptions options;
    options.DegeneracyRatio = this->DegeneracyRatio;

    std::vector<SegmentModel> models;
    std::vector<SegmentTrajectory> fits;
    for (const SegmentDefinition& def : set.Segments)
    {
      models.push_back(SegmentModel::fromStatic(still, def, reference, this->Static));
      fits.push_back(fitSegment(trial, models.back(), options, this->Dynamic));
    }

    std::ostringstream csv;
    csv << "frame,time,segment,valid,degenerate,n_markers,r00,r01,r02,r10,r11,r12,r20,r21,r22,"
           "px,py,pz,rms\n";
    for (std::size_t f = 0; f < trial.Frames; ++f)
    {
      const std::string prefix = std::to_string(trial.FirstFrame + static_cast<long long>(f)) +
                                 "," + number(trial.time(f)) + ",";
      for (const SegmentTrajectory& s : fits)
      {
        const RigidFit& fit = s.Frames[f];
        csv << prefix << s.Segment << "," << (fit.Valid ? 1 : 0) << ","
            << (fit.Valid && fit.Degenerate ? 1 : 0) << "," << fit.MarkersUsed;
        for (int i = 0; i < 9; ++i)
        {
          csv << "," << (fit.Valid ? number(fit.R[i]) : "");
        }
        for (int i = 0; i < 3; ++i)
        {
          csv << "," << (fit.Valid ? number(fit.p[i]) : "");
        }
        csv << "," << (fit.Valid ? number(fit.Rms) : "") << "\n";
      }
    }
    writeTextAtomically(this->Output, csv.str());

    json joints = json::array();
    if (!this->JointsOutput.empty())
    {
      std::ostringstream jcsv;
      jcsv << "frame,time,joint,sequence,angle1,angle2,angle3\n";
      std::vector<std::vector<std::array<double, 3>>> angles;
      for (const JointDefinition& j : set.Joints)
      {
        std::size_t a = 0;
        std::size_t b = 0;
        for (std::size_t s = 0; s < set.Segments.size(); ++s)
        {
          a = set.Segments[s].Name == j.Proximal ? s : a;
          b = set.Segments[s].Name == j.Distal ? s : b;
        }
        angles.push_back(jointAngles(fits[a], fits[b], CardanSequence::parse(j.Sequence)));
      }
      for (std::size_t f = 0; f < trial.Frames; ++f)
      {
        for (std::size_t j = 0; j < set.Joints.size(); ++j)
        {
          jcsv << trial.FirstFrame + static_cast<long long>(f) << "," << number(trial.time(f))
               << "," << set.Joints[j].Name << "," << set.Joints[j].Sequence;
          for (double v : angles[j][f])
          {
            jcsv << "," << (std::isfinite(v) ? number(v) : "");
          }
          jcsv << "\n";
        }
      }
      writeTextAtomically(this->JointsOutput, jcsv.str());
      for (std::size_t j = 0; j < set.Joints.size(); ++j)
      {
        joints.push_back({ { "name", set.Joints[j].Name },
          { "sequence", set.Joints[j].Sequence },
          { "proximal", set.Joints[j].Proximal },
          { "distal", set.Joints[j].Distal } });
      }
    }

    std::size_t invalid = 0;
    for (const SegmentTrajectory& s : fits)
    {
      invalid += s.Frames.size() - s.validFrames();
    }
    if (invalid > 0)
    {
      reporter.warning(std::to_string(invalid) +
                       " segment-frames had fewer than 3 usable markers and were left empty");
    }
    if (this->Json)
    {
      json summary;
      summary["static"] = this->Static;
      summary["dynamic"] = this->Dynamic;
      summary["output"] = this->Output;
      summary["frames"] = trial.Frames;
      summary["units"] = trial.Units;
      summary["spline_filled_samples"] = filled;
      summary["residual_convention"] =
        "rms = sqrt(sum w |R x + p - y|^2 / sum w) over the markers used in the frame";
      json segments = json::array();
      for (std::size_t s = 0; s < fits.size(); ++s)
      {
        const SegmentTrajectory& t = fits[s];
        std::size_t degenerate = 0;
        double sum = 0.0;
        for (const RigidFit& fit : t.Frames)
        {
          degenerate += fit.Valid && fit.Degenerate ? 1 : 0;
          sum += fit.Valid ? fit.Rms * fit.Rms : 0.0;
        }
        json markerRms = json::object();
        const auto rms = t.markerRms();
        json local = json::array();
        for (std::size_t m = 0; m < rms.size(); ++m)
        {
          markerRms[models[s].Definition.Markers[m]] = finiteOrNull(rms[m]);
          local.push_back(models[s].Local[m]);
        }
        const std::size_t valid = t.validFrames();
        segments.push_back({ { "name", t.Segment },
          { "markers", models[s].Definition.Markers },
          { "local", local },
          { "valid_frames", valid },
          { "degenerate_frames", degenerate },
          { "rms", finiteOrNull(valid ? std::sqrt(sum / static_cast<double>(valid)) : NAN) },
          { "marker_rms", markerRms } });
      }
      summary["segments"] = segments;
      summary["joints"] = joints;
      out << summary.dump(2) << "\n";
    }
    return 0;
  }

private:
  std::string Static;
  std::string Dynamic;
  std::string Segments;
  std::string Output;
  std::string JointsOutput;
  std::string ReferencePose;
  bool Json = false;
  long long ReferenceFrame = 0;
  CLI::Option* ReferenceOption = nullptr;
  double DegeneracyRatio = 1e-2;
  int SplineGap = 0;
};

const bool registered = parallax::registerCliCommand([] { return std::make_unique<FitCommand>(); });
} // namespace
