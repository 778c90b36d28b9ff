// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax reconstruct`: unlabelled marker positions from the images (or blob lists) of two
// or more calibrated cameras: bright-blob detection, epipolar matching, DLT triangulation.
#include "pxAtomicFile.h"
#include "pxBlobDetection.h"
#include "pxCamera.h"
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxMarkerMatching.h"
#include "pxReporter.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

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
        "Point CSV: frame,point,x,y,z,views,reprojection_rms,reprojection_max,cameras")
      ->required();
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
    MatchingOptions mo;
    mo.Tolerance = this->Tolerance;
    mo.MinViews = this->MinViews;
    std::ostringstream csv;
    csv << "frame,point,x,y,z,views,reprojection_rms,reprojection_max,cameras\n";
    std::ostringstream blobCsv;
    blobCsv << "frame,camera,u,v\n";
    std::size_t points = 0;
    std::size_t blobCount = 0;
    std::size_t unused = 0;
    double sum = 0.0;
    json perFrame = json::array();
    for (const auto& [frame, blobs] : frames)
    {
      const std::vector<ReconstructedMarker> found = reconstructMarkers(cameras, blobs, mo);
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
      for (const ReconstructedMarker& r : found)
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
            << names << "\n";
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
};

const bool registered =
  parallax::registerCliCommand([] { return std::make_unique<ReconstructCommand>(); });
} // namespace
