// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax reconstruct`: unlabelled marker positions from the images (or blob lists) of two
// or more calibrated cameras: bright-blob detection, epipolar matching, DLT triangulation.
#include "pxAtomicFile.h"
#include "pxBlobDetection.h"
#include "pxC3DFile.h"
#include "pxCamera.h"
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxMarkerCsv.h"
#include "pxMarkerMatching.h"
#include "pxMarkerTracker.h"
#include "pxMarkerTrial.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"
#include "pxTrcFile.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace
{
using nlohmann::json;

std::string number(double v)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.10g", v);
  return buffer;
}

double parseNumber(const std::string& path, std::size_t line, std::string cell)
{
  while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' '))
  {
    cell.pop_back();
  }
  double v = 0.0;
  const char* end = cell.data() + cell.size();
  const auto r = std::from_chars(cell.data(), end, v);
  if (cell.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
  {
    throw parallax::Error(
      path, "line " + std::to_string(line) + ": '" + cell + "' is not a number");
  }
  return v;
}

/** Blob CSV "frame,camera,u,v": per frame (in first-appearance order), per camera, centres. */
std::vector<std::pair<long long, std::vector<std::vector<std::array<double, 2>>>>> readBlobs(
  const std::string& path,
  const std::vector<parallax::Camera>& cameras)
{
  std::ifstream in(path);
  if (!in)
  {
    throw parallax::Error(path, "cannot be opened for reading");
  }
  std::string line;
  if (!std::getline(in, line))
  {
    throw parallax::Error(path, "the file is empty");
  }
  if (!line.empty() && line.back() == '\r')
  {
    line.pop_back();
  }
  if (line != "frame,camera,u,v")
  {
    throw parallax::Error(
      path, "line 1: expected the header 'frame,camera,u,v', got '" + line + "'");
  }
  std::vector<std::pair<long long, std::vector<std::vector<std::array<double, 2>>>>> frames;
  std::map<long long, std::size_t> index;
  std::size_t number = 1;
  while (std::getline(in, line))
  {
    ++number;
    if (line.empty() || line == "\r")
    {
      continue;
    }
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream row(line);
    while (std::getline(row, cell, ','))
    {
      cells.push_back(cell);
    }
    if (cells.size() != 4)
    {
      throw parallax::Error(path, "line " + std::to_string(number) + ": expected 4 cells");
    }
    const double frame = parseNumber(path, number, cells[0]);
    std::size_t camera = cameras.size();
    for (std::size_t c = 0; c < cameras.size(); ++c)
    {
      if (cameras[c].Name == cells[1])
      {
        camera = c;
      }
    }
    if (camera == cameras.size())
    {
      double i = -1.0;
      try
      {
        i = parseNumber(path, number, cells[1]);
      }
      catch (const parallax::Error&)
      {
      }
      if (i >= 0.0 && i < static_cast<double>(cameras.size()) && i == std::floor(i))
      {
        camera = static_cast<std::size_t>(i);
      }
      else
      {
        throw parallax::Error(
          path, "line " + std::to_string(number) + ": unknown camera '" + cells[1] + "'");
      }
    }
    const auto f = static_cast<long long>(frame);
    auto [it, fresh] = index.emplace(f, frames.size());
    if (fresh)
    {
      frames.emplace_back(f, std::vector<std::vector<std::array<double, 2>>>(cameras.size()));
    }
    frames[it->second].second[camera].push_back(
      { parseNumber(path, number, cells[2]), parseNumber(path, number, cells[3]) });
  }
  return frames;
}

class ReconstructCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* cmd = app.add_subcommand("reconstruct",
      "Unlabelled marker positions from the images of 2 or more calibrated cameras: bright "
      "blobs, epipolar matching, DLT triangulation");
    cmd->add_option("--cameras", this->Cameras, "Cameras (OpenCV FileStorage .yml/.json/.xml)")
      ->required();
    cmd->add_option(
      "--images", this->Images, "One image per camera, in the camera file's order (one frame)");
    cmd->add_option("--blobs", this->Blobs, "Blob CSV frame,camera,u,v instead of images");
    cmd
      ->add_option("-o,--output",
        this->Output,
        "Point CSV: frame,point,x,y,z,views,reprojection_rms,reprojection_max,cameras,"
        "possible_ghost,track")
      ->required();
    cmd->add_option("--trial",
      this->Trial,
      "Track the points over the frames and write the trial (.c3d, .trc or marker .csv)");
    cmd->add_option("--rate", this->Rate, "Frames per second of the trial (default 100)");
    cmd->add_option("--max-distance",
      this->MaxDistance,
      "Tracking: largest distance of a point from its track's prediction (world units, "
      "default 20)");
    cmd->add_option(
      "--max-gap", this->MaxGap, "Tracking: frames a track may be unseen and go on (default 5)");
    cmd->add_option(
      "--min-track", this->MinTrack, "Tracking: tracks with fewer frames are dropped (default 3)");
    cmd->add_option("--labels",
      this->Labels,
      "Tracking: name tracks after the nearest marker of this labelled trial (first valid "
      "sample of each; C3D, TRC, marker CSV)");
    cmd->add_option("--units", this->Units, "Length unit of the cameras' world (default mm)");
    cmd->add_option("--threshold",
      this->Threshold,
      "Blob threshold (grey value; default: Otsu's threshold of each image)");
    cmd->add_option("--min-area", this->MinArea, "Smallest blob in pixels (default 3)");
    cmd->add_option("--max-area", this->MaxArea, "Largest blob in pixels (default 5000)");
    cmd->add_option(
      "--tolerance", this->Tolerance, "Epipolar and reprojection tolerance in pixels (default 2)");
    cmd->add_option("--min-views",
      this->MinViews,
      "Views a point needs (default: 3 with three or more cameras, else 2)");
    cmd->add_option(
      "--blobs-output", this->BlobsOutput, "Write the detected blobs (frame,camera,u,v)");
    cmd->add_flag("--json", this->Json, "Print a JSON summary on stdout");
    return cmd;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    using namespace parallax;
    const std::vector<Camera> cameras = readCameras(this->Cameras);
    if (this->Images.empty() == this->Blobs.empty())
    {
      throw Error("reconstruct", "give either --images (one per camera) or --blobs");
    }
    std::vector<std::pair<long long, std::vector<std::vector<std::array<double, 2>>>>> frames;
    if (!this->Images.empty())
    {
      if (this->Images.size() != cameras.size())
      {
        throw Error("--images",
          std::to_string(this->Images.size()) + " images for " + std::to_string(cameras.size()) +
            " cameras in " + this->Cameras + " (one image per camera, in its order)");
      }
      BlobOptions options;
      options.Threshold = this->Threshold;
      options.MinArea = this->MinArea;
      options.MaxArea = this->MaxArea;
      std::vector<std::vector<std::array<double, 2>>> blobs(cameras.size());
      for (std::size_t c = 0; c < cameras.size(); ++c)
      {
        const GrayImage image = readGrayImage(this->Images[c]);
        if (cameras[c].Width > 0 &&
            (image.Width != cameras[c].Width || image.Height != cameras[c].Height))
        {
          reporter.warning(this->Images[c] + ": " + std::to_string(image.Width) + "x" +
                           std::to_string(image.Height) + " pixels, camera " + cameras[c].Name +
                           " is calibrated for " + std::to_string(cameras[c].Width) + "x" +
                           std::to_string(cameras[c].Height));
        }
        for (const Blob& b : detectBlobs(image, options))
        {
          blobs[c].push_back({ b.x, b.y });
        }
      }
      frames.emplace_back(1, std::move(blobs));
    }
    else
    {
      frames = readBlobs(this->Blobs, cameras);
    }
    const std::string trialExt = ReaderRegistry::extensionOf(this->Trial);
    if (!this->Trial.empty() && trialExt != ".c3d" && trialExt != ".trc" && trialExt != ".csv")
    {
      throw Error(this->Trial, "the trial must be .c3d, .trc or .csv, not '" + trialExt + "'");
    }
    std::vector<ReferenceMarker> reference;
    if (!this->Labels.empty())
    {
      reference = referenceMarkers(readMarkerTrial(this->Labels));
      if (reference.empty())
      {
        throw Error(this->Labels, "the trial has no valid marker sample to label tracks with");
      }
    }
    MatchingOptions mo;
    mo.Tolerance = this->Tolerance;
    mo.MinViews = this->MinViews;
    // Per frame the reconstructed markers; tracked over the frames (--trial) afterwards.
    std::vector<std::vector<ReconstructedMarker>> found(frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i)
    {
      found[i] = reconstructMarkers(cameras, frames[i].second, mo);
    }
    TrackingResult tracked;
    std::size_t ghosts = 0;
    for (const auto& f : found)
    {
      for (const auto& r : f)
      {
        ghosts += r.PossibleGhost ? 1 : 0;
      }
    }
    long long firstFrame = 0;
    long long lastFrame = -1;
    if (!frames.empty())
    {
      firstFrame = frames.front().first;
      lastFrame = frames.front().first;
      for (const auto& f : frames)
      {
        firstFrame = std::min(firstFrame, f.first);
        lastFrame = std::max(lastFrame, f.first);
      }
    }
    if (!this->Trial.empty())
    {
      if (frames.empty())
      {
        throw Error(this->Blobs, "no frames to track");
      }
      // One slot per file frame from the first to the last: frames without blobs are gaps.
      const auto count = static_cast<std::size_t>(lastFrame - firstFrame + 1);
      if (count > 10000000)
      {
        throw Error(this->Blobs,
          "frames " + std::to_string(firstFrame) + " to " + std::to_string(lastFrame) +
            " span too many frames to track");
      }
      std::vector<std::vector<std::array<double, 3>>> points(count);
      for (std::size_t i = 0; i < frames.size(); ++i)
      {
        auto& slot = points[static_cast<std::size_t>(frames[i].first - firstFrame)];
        for (const auto& r : found[i])
        {
          slot.push_back(r.Point.X);
        }
      }
      TrackingOptions to;
      to.MaxDistance = this->MaxDistance;
      to.MaxGap = this->MaxGap;
      to.MinFrames = this->MinTrack;
      to.Rate = this->Rate;
      to.FirstFrame = firstFrame;
      to.Units = this->Units;
      tracked = trackMarkers(points, to, reference);
    }
    std::ostringstream csv;
    csv << "frame,point,x,y,z,views,reprojection_rms,reprojection_max,cameras,possible_ghost,"
           "track\n";
    std::ostringstream blobCsv;
    blobCsv << "frame,camera,u,v\n";
    std::size_t points = 0;
    std::size_t blobCount = 0;
    std::size_t unused = 0;
    double sum = 0.0;
    json perFrame = json::array();
    for (std::size_t fi = 0; fi < frames.size(); ++fi)
    {
      const long long frame = frames[fi].first;
      const auto& blobs = frames[fi].second;
      std::size_t n = 0;
      for (std::size_t c = 0; c < blobs.size(); ++c)
      {
        blobCount += blobs[c].size();
        for (const auto& b : blobs[c])
        {
          blobCsv << frame << "," << cameras[c].Name << "," << number(b[0]) << "," << number(b[1])
                  << "\n";
        }
      }
      std::size_t usedBlobs = 0;
      for (const ReconstructedMarker& r : found[fi])
      {
        ++n;
        std::string names;
        for (std::size_t c = 0; c < r.Blobs.size(); ++c)
        {
          if (r.Blobs[c] >= 0)
          {
            names += (names.empty() ? "" : ";") + cameras[c].Name;
            ++usedBlobs;
          }
        }
        csv << frame << "," << n << "," << number(r.Point.X[0]) << "," << number(r.Point.X[1])
            << "," << number(r.Point.X[2]) << "," << r.Point.Views << ","
            << number(r.Point.ReprojectionRms) << "," << number(r.Point.ReprojectionMax) << ","
            << names << "," << (r.PossibleGhost ? 1 : 0) << ",";
        if (!this->Trial.empty())
        {
          const int track = tracked.Assignment[static_cast<std::size_t>(frame - firstFrame)][n - 1];
          csv << (track >= 0 ? tracked.Trial.Labels[static_cast<std::size_t>(track)] : "");
        }
        csv << "\n";
        sum += r.Point.ReprojectionRms * r.Point.ReprojectionRms;
      }
      std::size_t frameBlobs = 0;
      for (const auto& b : blobs)
      {
        frameBlobs += b.size();
      }
      unused += frameBlobs - usedBlobs;
      points += n;
      perFrame.push_back({ { "frame", frame }, { "points", n }, { "blobs", frameBlobs } });
    }
    writeTextAtomically(this->Output, csv.str());
    if (!this->Trial.empty())
    {
      if (trialExt == ".c3d")
      {
        writeC3D(this->Trial, makeC3DFile(tracked.Trial));
      }
      else if (trialExt == ".trc")
      {
        writeTrc(this->Trial, tracked.Trial);
      }
      else
      {
        writeMarkerCsv(this->Trial, tracked.Trial);
      }
      reporter.info("wrote " + this->Trial + ": " + std::to_string(tracked.Trial.markerCount()) +
                    " tracks over " + std::to_string(tracked.Trial.Frames) + " frames");
    }
    if (ghosts > 0)
    {
      reporter.warning(std::to_string(ghosts) +
                       " points have two views only and a rival pairing of their blobs: "
                       "possible ghosts (column possible_ghost; a third camera or --min-views 3 "
                       "resolves them)");
    }
    if (!this->BlobsOutput.empty())
    {
      writeTextAtomically(this->BlobsOutput, blobCsv.str());
    }
    if (unused > 0)
    {
      reporter.info(std::to_string(unused) + " of " + std::to_string(blobCount) +
                    " blobs belong to no reconstructed point");
    }
    if (this->Json)
    {
      json summary;
      summary["cameras"] = cameras.size();
      summary["frames"] = perFrame;
      summary["points"] = points;
      summary["blobs"] = blobCount;
      summary["unused_blobs"] = unused;
      summary["reprojection_rms"] =
        points ? json(std::sqrt(sum / static_cast<double>(points))) : json(nullptr);
      summary["output"] = this->Output;
      summary["possible_ghosts"] = ghosts;
      if (!this->Trial.empty())
      {
        json tracks = json::array();
        for (std::size_t i = 0; i < tracked.Trial.markerCount(); ++i)
        {
          tracks.push_back({ { "label", tracked.Trial.Labels[i] },
            { "first_frame", firstFrame + static_cast<long long>(tracked.FirstFrames[i]) },
            { "frames", tracked.Lengths[i] } });
        }
        summary["tracking"] = { { "trial", this->Trial },
          { "tracks", tracks },
          { "labelled", tracked.LabelledTracks },
          { "dropped_tracks", tracked.DroppedTracks },
          { "dropped_points", tracked.DroppedPoints } };
      }
      out << summary.dump(2) << "\n";
    }
    return 0;
  }

private:
  std::string Cameras;
  std::vector<std::string> Images;
  std::string Blobs;
  std::string Output;
  std::string BlobsOutput;
  double Threshold = -1.0;
  int MinArea = 3;
  int MaxArea = 5000;
  double Tolerance = 2.0;
  int MinViews = 0;
  bool Json = false;
  std::string Trial;
  std::string Labels;
  std::string Units = "mm";
  double Rate = 100.0;
  double MaxDistance = 20.0;
  int MaxGap = 5;
  int MinTrack = 3;
};

const bool registered =
  parallax::registerCliCommand([] { return std::make_unique<ReconstructCommand>(); });
} // namespace
