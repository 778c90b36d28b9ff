// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxImageComparison.h"

#include "pxHeadlessRenderer.h"

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

namespace parallax
{
double ImageComparison::difference(vtkImageData* a, vtkImageData* b)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1] ||
      a->GetNumberOfScalarComponents() != b->GetNumberOfScalarComponents())
  {
    return std::numeric_limits<double>::infinity();
  }
  vtkNew<vtkImageDifference> diff;
  diff->SetInputData(a);
  diff->SetImageData(b);
  diff->Update();
  return diff->GetThresholdedError();
}

ImageComparison ImageComparison::compare(vtkImageData* image, const std::string& name)
{
  namespace fs = std::filesystem;
  ImageComparison result;
  const fs::path dir(PARALLAX_BASELINE_DIR);
  const bool update = std::getenv("PARALLAX_UPDATE_BASELINES") != nullptr;
  result.Error = std::numeric_limits<double>::infinity();
  fs::path best;
  for (int alt = 0; alt < 3; ++alt)
  {
    const fs::path p = dir / (alt == 0 ? name + ".png" : name + "_" + std::to_string(alt) + ".png");
    if (!fs::exists(p))
    {
      continue;
    }
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(p.c_str());
    reader->Update();
    const double e = difference(image, reader->GetOutput());
    if (e < result.Error)
    {
      result.Error = e;
      best = p;
    }
  }
  result.Passed = result.Error <= Threshold;
  std::ostringstream msg;
  if (best.empty())
  {
    msg << "no baseline " << (dir / (name + ".png")).string();
  }
  else
  {
    msg << "thresholded error " << result.Error << " against " << best.string() << " (limit "
        << Threshold << ")";
  }
  if (!result.Passed)
  {
    if (update)
    {
      fs::create_directories(dir);
      HeadlessRenderer::writePng(image, (dir / (name + ".png")).string());
      msg << "; baseline written because PARALLAX_UPDATE_BASELINES is set";
      result.Passed = true;
    }
    else
    {
      const fs::path out(PARALLAX_TEST_OUTPUT_DIR);
      fs::create_directories(out);
      HeadlessRenderer::writePng(image, (out / (name + ".actual.png")).string());
      if (!best.empty())
      {
        vtkNew<vtkPNGReader> reader;
        reader->SetFileName(best.c_str());
        vtkNew<vtkImageDifference> diff;
        diff->SetInputData(image);
        diff->SetImageConnection(reader->GetOutputPort());
        diff->Update();
        HeadlessRenderer::writePng(diff->GetOutput(), (out / (name + ".diff.png")).string());
      }
      msg << "; wrote " << (out / (name + ".actual.png")).string();
    }
  }
  result.Message = msg.str();
  return result;
}
} // namespace parallax
