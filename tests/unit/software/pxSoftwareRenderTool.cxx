// SPDX-License-Identifier: GPL-3.0-or-later
// px-software-render: render a scene with the software pipeline, time it, write a PNG and
// compare it with a reference image (the OpenGL render of `parallax render`).
//
//   px-software-render SCENE [-s WxH] [--shading flat|gouraud|phong|hybrid] [--threads N]
//     [--bands ROWS] [--depth-bits B] [--no-cull] [--repeat N] [-o OUT.png]
//     [--compare REF.png] [--threshold T] [--edge-radius R] [--diff DIFF.png]
#include "pxError.h"
#include "pxSceneFile.h"
#include "pxSoftwareImageComparison.h"
#include "pxSoftwareRenderer.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace parallax;

namespace
{
double loadAverage()
{
  std::ifstream in("/proc/loadavg");
  double l = 0.0;
  in >> l;
  return l;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int usage()
{
  std::cerr << "usage: px-software-render SCENE [-s WxH] [--shading flat|gouraud|phong|hybrid]\n"
               "  [--threads N] [--bands ROWS] [--depth-bits B] [--no-cull] [--repeat N]\n"
               "  [-o OUT.png] [--compare REF.png] [--threshold T] [--edge-radius R]\n"
               "  [--diff DIFF.png]\n";
  return 2;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    return usage();
  }
  std::string scenePath = argv[1], output, reference, diffPath;
  int width = 1280, height = 720, repeat = 1, threshold = 16, edgeRadius = 1;
  SoftwareOptions options;
  for (int i = 2; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "-s" || a == "--size")
    {
      if (std::sscanf(next().c_str(), "%dx%d", &width, &height) != 2)
      {
        return usage();
      }
    }
    else if (a == "--shading")
    {
      if (!parseShadingModel(next(), options.Shading))
      {
        return usage();
      }
    }
    else if (a == "--threads")
    {
      options.Threads = std::atoi(next().c_str());
    }
    else if (a == "--bands")
    {
      options.BandRows = std::atoi(next().c_str());
    }
    else if (a == "--depth-bits")
    {
      options.DepthBits = std::atoi(next().c_str());
    }
    else if (a == "--no-cull")
    {
      options.BackfaceCulling = false;
    }
    else if (a == "--repeat")
    {
      repeat = std::max(1, std::atoi(next().c_str()));
    }
    else if (a == "-o" || a == "--output")
    {
      output = next();
    }
    else if (a == "--compare")
    {
      reference = next();
    }
    else if (a == "--threshold")
    {
      threshold = std::atoi(next().c_str());
    }
    else if (a == "--edge-radius")
    {
      edgeRadius = std::atoi(next().c_str());
    }
    else if (a == "--diff")
    {
      diffPath = next();
    }
    else
    {
      return usage();
    }
  }
  try
  {
    const Scene scene = SceneFile::load(scenePath);
    SoftwareRenderer renderer;
    const SoftwareCamera camera = renderer.camera(scene, width, height);
    renderer.render(scene, camera, options); // warm-up: loads the geometry into the cache
    std::vector<double> total, geometry, raster, cpu, critical;
    SoftwareFrame frame;
    options.TriangleIds = !reference.empty();
    for (int r = 0; r < repeat; ++r)
    {
      frame = renderer.render(scene, camera, options);
      total.push_back(frame.Stats.TotalSeconds);
      geometry.push_back(frame.Stats.GeometrySeconds);
      raster.push_back(frame.Stats.RasterSeconds);
      cpu.push_back(frame.Stats.CpuSeconds);
      critical.push_back(frame.Stats.CriticalCpuSeconds);
    }
    for (const std::string& e : frame.Errors)
    {
      std::cerr << "error: " << e << "\n";
    }
    const SoftwareStatistics& s = frame.Stats;
    const double t = median(total);
    std::printf("size %dx%d shading %s threads %d bands %d depth-bits %d runs %d\n",
      width,
      height,
      shadingModelName(options.Shading),
      s.Threads,
      options.BandRows,
      options.DepthBits,
      repeat);
    std::printf("triangles %zu culled %zu rejected %zu clipped %zu rasterized %zu lines %zu "
                "pixels-written %zu\n",
      s.TrianglesIn,
      s.Culled,
      s.Rejected,
      s.Clipped,
      s.Rasterized,
      s.Lines,
      s.PixelsWritten);
    std::printf("median-ms total %.2f geometry %.2f raster %.2f  Mpixel/s %.2f\n",
      1e3 * t,
      1e3 * median(geometry),
      1e3 * median(raster),
      width * double(height) / t / 1e6);
    // Thread CPU clocks: what the wall clock of a loaded machine cannot show.
    std::printf("median-cpu-ms all-threads %.2f critical-path %.2f  (load %.1f)\n",
      1e3 * median(cpu),
      1e3 * median(critical),
      loadAverage());
    if (!output.empty())
    {
      vtkNew<vtkPNGWriter> writer;
      writer->SetFileName(output.c_str());
      writer->SetInputData(frame.Image);
      writer->Write();
    }
    if (!reference.empty())
    {
      vtkNew<vtkPNGReader> reader;
      reader->SetFileName(reference.c_str());
      reader->Update();
      // --edge-radius -1: compare every pixel (no edges left out).
      const auto ids = edgeRadius >= 0 ? SoftwareImageComparison::objectIds(frame)
                                       : std::vector<int>(frame.TriangleIds.size(), 0);
      const auto c = SoftwareImageComparison::compare(
        frame.Image, reader->GetOutput(), ids, threshold, std::max(edgeRadius, 0));
      std::printf("compare: %zu of %zu pixels compared (%zu near edges/lines excluded); "
                  "%.3f %% differ by > %d; mean %.2f, max %d\n",
        c.Compared,
        c.Pixels,
        c.Excluded,
        100.0 * c.Fraction,
        threshold,
        c.MeanDifference,
        c.MaxDifference);
      if (!diffPath.empty())
      {
        // |difference| x 4, excluded pixels blue.
        vtkImageData* ref = reader->GetOutput();
        vtkNew<vtkImageData> diff;
        diff->SetDimensions(width, height, 1);
        vtkNew<vtkUnsignedCharArray> rgb;
        rgb->SetNumberOfComponents(3);
        rgb->SetNumberOfTuples(vtkIdType(width) * height);
        vtkDataArray* a = frame.Image->GetPointData()->GetScalars();
        vtkDataArray* b = ref->GetPointData()->GetScalars();
        // Recompute the exclusion as compare() does, for display.
        for (vtkIdType i = 0; i < vtkIdType(width) * height; ++i)
        {
          int worst = 0;
          for (int k = 0; k < 3; ++k)
          {
            worst =
              std::max(worst, std::abs(int(a->GetComponent(i, k)) - int(b->GetComponent(i, k))));
          }
          const unsigned char v = static_cast<unsigned char>(std::min(255, 4 * worst));
          rgb->SetTypedTuple(i, std::array<unsigned char, 3>{ v, v, v }.data());
          if (ids[std::size_t(i)] == -2)
          {
            rgb->SetTypedTuple(i, std::array<unsigned char, 3>{ 0, 0, 160 }.data());
          }
        }
        diff->GetPointData()->SetScalars(rgb);
        vtkNew<vtkPNGWriter> writer;
        writer->SetFileName(diffPath.c_str());
        writer->SetInputData(diff);
        writer->Write();
      }
    }
  }
  catch (const Error& e)
  {
    std::cerr << "px-software-render: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
