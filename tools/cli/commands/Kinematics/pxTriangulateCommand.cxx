// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax triangulate`: 3-D marker positions from calibrated cameras and 2-D observations
// (DLT with SVD over any number of views), and `parallax calibrate`: cameras from chessboard
// images (OpenCV).
#include "pxAtomicFile.h"
#include "pxCamera.h"
#include "pxCameraCalibration.h"
#include "pxCliCommand.h"
#include "pxDltCalibration.h"
#include "pxError.h"
#include "pxReporter.h"
#include "pxTriangulation.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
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

class TriangulateCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* cmd = app.add_subcommand("triangulate",
      "3-D marker positions from two or more calibrated cameras (DLT) with reprojection errors");
    cmd->add_option("--cameras", this->Cameras, "Cameras (OpenCV FileStorage .yml/.json/.xml)")
      ->required();
    cmd
      ->add_option(
        "--observations", this->Observations, "Observation CSV: frame,point,camera,u,v (pixels)")
      ->required();
    cmd
      ->add_option("-o,--output",
        this->Output,
        "Point CSV: frame,point,x,y,z,views,reprojection_rms,reprojection_max")
      ->required();
    cmd->add_option("--max-reprojection",
      this->MaxReprojection,
      "Report points whose RMS reprojection error exceeds this many pixels as invalid "
      "(default: no limit)");
    cmd->add_flag("--json", this->Json, "Print a JSON summary on stdout");
    return cmd;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    using namespace parallax;
    const std::vector<Camera> cameras = readCameras(this->Cameras);
    const std::vector<MarkerObservations> groups = readObservations(this->Observations, cameras);
    std::ostringstream csv;
    csv << "frame,point,x,y,z,views,reprojection_rms,reprojection_max\n";
    std::size_t valid = 0;
    double sum = 0.0;
    double worst = 0.0;
    for (const MarkerObservations& g : groups)
    {
      TriangulatedPoint p = triangulateDlt(cameras, g.Views);
      if (p.Valid && this->MaxReprojection > 0.0 && p.ReprojectionRms > this->MaxReprojection)
      {
        p.Valid = false;
      }
      csv << g.Frame << "," << g.Point;
      for (int k = 0; k < 3; ++k)
      {
        csv << "," << (p.Valid ? number(p.X[k]) : "");
      }
      csv << "," << p.Views << "," << (p.Valid ? number(p.ReprojectionRms) : "") << ","
          << (p.Valid ? number(p.ReprojectionMax) : "") << "\n";
      if (p.Valid)
      {
        ++valid;
        sum += p.ReprojectionRms * p.ReprojectionRms;
        worst = std::max(worst, p.ReprojectionMax);
      }
    }
    writeTextAtomically(this->Output, csv.str());
    if (valid < groups.size())
    {
      reporter.warning(
        std::to_string(groups.size() - valid) +
        " points could not be triangulated (fewer than 2 views, behind a camera, or above "
        "--max-reprojection); their coordinates are empty");
    }
    if (this->Json)
    {
      json summary;
      summary["cameras"] = cameras.size();
      summary["points"] = groups.size();
      summary["valid"] = valid;
      summary["reprojection_rms"] =
        valid ? json(std::sqrt(sum / static_cast<double>(valid))) : json(nullptr);
      summary["reprojection_max"] = valid ? json(worst) : json(nullptr);
      summary["output"] = this->Output;
      out << summary.dump(2) << "\n";
    }
    return 0;
  }

private:
  std::string Cameras;
  std::string Observations;
  std::string Output;
  double MaxReprojection = 0.0;
  bool Json = false;
};

class CalibrateCommand : public parallax::CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* cmd = app.add_subcommand("calibrate",
      "Calibrate one camera, or a stereo pair, from chessboard images (OpenCV); or a rig of "
      "any number of cameras from a 3-D calibration object by the DLT (--object)");
    cmd->add_option("images", this->Images, "Chessboard images (of the first camera)");
    cmd->add_option("--object",
      this->Object,
      "DLT rig calibration: known points of a 3-D calibration object, CSV point,x,y,z");
    cmd->add_option("--observations",
      this->Observations,
      "DLT rig calibration: the object's pixels, CSV point,camera,u,v (or frame,point,camera,u,v)");
    cmd->add_option(
      "--image-size", this->ImageSize, "DLT rig calibration: WIDTHxHEIGHT of the images");
    cmd->add_flag("--refine",
      this->Refine,
      "DLT rig calibration: refine each camera with OpenCV's calibrateCamera (adds k1 k2 p1 p2 "
      "k3)");
    cmd->add_option("--right",
      this->Right,
      "Images of the second camera, pairwise with the first: stereo calibration");
    cmd->add_option("--board", this->Board, "Inner corners per row x per column (default 9x6)");
    cmd->add_option("--square", this->Square, "Square size in world units (default 1)");
    cmd->add_option("-o,--output", this->Output, "Camera file (.yml, .json or .xml)")->required();
    cmd->add_flag("--json", this->Json, "Print a JSON summary on stdout");
    return cmd;
  }

  int run(std::ostream& out, std::ostream&, parallax::Reporter& reporter) override
  {
    using namespace parallax;
    if (!this->Object.empty() || !this->Observations.empty())
    {
      return this->runDlt(out);
    }
    if (this->Images.empty())
    {
      throw Error("calibrate",
        "give chessboard images, or --object and --observations for a DLT rig calibration");
    }
    ChessboardOptions options;
    int cols = 0;
    int rows = 0;
    char x = 0;
    std::istringstream board(this->Board);
    if (!(board >> cols >> x >> rows) || x != 'x' || cols < 2 || rows < 2 || !board.eof())
    {
      throw Error(
        "--board", "expected COLUMNSxROWS of inner corners, e.g. 9x6, got '" + this->Board + "'");
    }
    if (!(this->Square > 0.0))
    {
      throw Error("--square", "expected a positive size");
    }
    options.Columns = cols;
    options.Rows = rows;
    options.SquareSize = this->Square;
    json summary;
    if (this->Right.empty())
    {
      const CalibrationResult r = calibrateChessboard(this->Images, options);
      for (const std::string& rejected : r.Rejected)
      {
        reporter.warning(rejected + ": chessboard not found, image not used");
      }
      writeCameras(this->Output, { r.Camera });
      summary["rms"] = r.Rms;
      summary["used"] = r.Used.size();
      summary["rejected"] = r.Rejected;
      summary["camera_matrix"] = r.Camera.K;
      summary["distortion"] = r.Camera.Distortion;
    }
    else
    {
      if (this->Right.size() != this->Images.size())
      {
        throw Error("--right",
          "expected as many images as the first camera has (" +
            std::to_string(this->Images.size()) + ")");
      }
      const StereoCalibrationResult r = calibrateStereo(this->Images, this->Right, options);
      if (r.UsedPairs.size() < this->Images.size())
      {
        reporter.warning(std::to_string(this->Images.size() - r.UsedPairs.size()) +
                         " image pairs were not used (chessboard not found in both)");
      }
      writeCameras(this->Output, r.Cameras);
      summary["rms"] = r.Rms;
      summary["used"] = r.UsedPairs.size();
      summary["translation"] = r.Cameras[1].t;
      summary["baseline"] =
        std::sqrt(r.Cameras[1].t[0] * r.Cameras[1].t[0] + r.Cameras[1].t[1] * r.Cameras[1].t[1] +
                  r.Cameras[1].t[2] * r.Cameras[1].t[2]);
    }
    summary["output"] = this->Output;
    if (this->Json)
    {
      out << summary.dump(2) << "\n";
    }
    return 0;
  }

private:
  int runDlt(std::ostream& out)
  {
    using namespace parallax;
    if (this->Object.empty() || this->Observations.empty())
    {
      throw Error("calibrate", "a DLT rig calibration needs both --object and --observations");
    }
    if (!this->Images.empty() || !this->Right.empty())
    {
      throw Error(
        "calibrate", "give either chessboard images or --object/--observations, not both");
    }
    int width = 0;
    int height = 0;
    if (!this->ImageSize.empty())
    {
      char x = 0;
      std::istringstream size(this->ImageSize);
      if (!(size >> width >> x >> height) || x != 'x' || width < 1 || height < 1 || !size.eof())
      {
        throw Error(
          "--image-size", "expected WIDTHxHEIGHT, e.g. 1280x1024, got '" + this->ImageSize + "'");
      }
    }
    else if (this->Refine)
    {
      throw Error("--refine", "needs --image-size (OpenCV's calibration uses the image size)");
    }
    const std::vector<CalibrationView> views =
      readCalibrationViews(this->Object, this->Observations, width, height);
    const std::vector<DltCalibrationResult> rig = calibrateRig(views, this->Refine);
    std::vector<Camera> cameras;
    json perCamera = json::array();
    for (const DltCalibrationResult& r : rig)
    {
      cameras.push_back(r.Camera);
      perCamera.push_back({ { "name", r.Camera.Name },
        { "points", views[cameras.size() - 1].World.size() },
        { "rms", r.Rms },
        { "max", r.Max },
        { "camera_matrix", r.Camera.K },
        { "distortion", r.Camera.Distortion },
        { "centre", r.Camera.centre() } });
    }
    writeCameras(this->Output, cameras);
    if (this->Json)
    {
      json summary;
      summary["method"] = this->Refine ? "dlt+opencv" : "dlt";
      summary["cameras"] = perCamera;
      summary["output"] = this->Output;
      out << summary.dump(2) << "\n";
    }
    return 0;
  }

  std::vector<std::string> Images;
  std::string Object;
  std::string Observations;
  std::string ImageSize;
  bool Refine = false;
  std::vector<std::string> Right;
  std::string Board = "9x6";
  double Square = 1.0;
  std::string Output;
  bool Json = false;
};

const bool registeredTriangulate =
  parallax::registerCliCommand([] { return std::make_unique<TriangulateCommand>(); });
const bool registeredCalibrate =
  parallax::registerCliCommand([] { return std::make_unique<CalibrateCommand>(); });
} // namespace
