// SPDX-License-Identifier: GPL-3.0-or-later
// px-bench-mocap read FILE REPEATS    -> one line: median seconds, MB/s, peak RSS, decoded bytes
// px-bench-mocap write OUT FRAMES MARKERS CHANNELS SAMPLES_PER_FRAME
//                                      -> a synthetic C3D written with writeC3D
// px-bench-mocap open FILE REPEATS    -> the app's trial loading, before and after sharing the
//                                        parsed trial (interleaved runs, medians, ratio)
#include "pxC3DFile.h"
#include "pxError.h"
#include "pxMarkerTrial.h"
#include "vtkPxMarkerTrialReader.h"

#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>

namespace
{
int readCommand(const std::string& path, int repeats)
{
  struct stat info
  {
  };
  if (::stat(path.c_str(), &info) != 0)
  {
    std::fprintf(stderr, "%s: no such file\n", path.c_str());
    return 2;
  }
  std::vector<double> seconds;
  std::vector<double> cpu;
  std::size_t decoded = 0;
  double checksum = 0.0;
  for (int r = 0; r < repeats; ++r)
  {
    timespec cpu0{};
    timespec cpu1{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu0);
    const auto start = std::chrono::steady_clock::now();
    const parallax::C3DFile file = parallax::readC3D(path);
    const auto stop = std::chrono::steady_clock::now();
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu1);
    seconds.push_back(std::chrono::duration<double>(stop - start).count());
    cpu.push_back(static_cast<double>(cpu1.tv_sec - cpu0.tv_sec) +
                  1e-9 * static_cast<double>(cpu1.tv_nsec - cpu0.tv_nsec));
    decoded = file.Points.Positions.size() * sizeof(float) +
              file.Points.Residuals.size() * sizeof(float) + file.CameraMasks.size() +
              file.Analog.size() * sizeof(float);
    // Touch the result so nothing is optimised away.
    if (!file.Points.Positions.empty())
    {
      const float v = file.Points.Positions[file.Points.Positions.size() / 2];
      checksum += std::isnan(v) ? 0.0 : static_cast<double>(v);
    }
  }
  std::sort(seconds.begin(), seconds.end());
  std::sort(cpu.begin(), cpu.end());
  const double median = seconds[seconds.size() / 2];
  const double cpuMedian = cpu[cpu.size() / 2];
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  const double mb = static_cast<double>(info.st_size) / 1e6;
  std::printf(
    "{\"file\": \"%s\", \"bytes\": %lld, \"median_s\": %.6f, \"cpu_s\": %.6f, \"mb_per_s\": %.1f, "
    "\"peak_rss_kb\": %ld, \"decoded_bytes\": %zu, \"repeats\": %d, \"checksum\": %g}\n",
    path.c_str(),
    static_cast<long long>(info.st_size),
    median,
    cpuMedian,
    mb / median,
    usage.ru_maxrss,
    decoded,
    repeats,
    checksum);
  return 0;
}

/**
 * What MocapPanel::openTrial did to show a trial's first frame and its charts. Before (the
 * previous stop): a probe reader's UpdateInformation (parse 1), readC3D for the charts
 * (parse 2), the view's reader (parse 3) and its first frame. After: one reader, its first
 * frame, the charts from GetFile(). Returns a checksum.
 */
double openBefore(const std::string& path)
{
  vtkNew<vtkPxMarkerTrialReader> probe;
  probe->SetFileName(path.c_str());
  probe->ReadTablesOff();
  probe->UpdateInformation();
  const parallax::C3DFile charts = parallax::readC3D(path);
  vtkNew<vtkPxMarkerTrialReader> view;
  view->SetFileName(path.c_str());
  view->ReadTablesOff();
  view->UpdateInformation();
  view->UpdateTimeStep(0.0);
  return static_cast<double>(view->GetOutput()->GetNumberOfPoints()) +
         static_cast<double>(charts.Points.Positions.size());
}

double openAfter(const std::string& path)
{
  vtkNew<vtkPxMarkerTrialReader> view;
  view->SetFileName(path.c_str());
  view->ReadTablesOff();
  view->UpdateInformation();
  view->UpdateTimeStep(0.0);
  const parallax::C3DFile& charts = view->GetFile();
  return static_cast<double>(view->GetOutput()->GetNumberOfPoints()) +
         static_cast<double>(charts.Points.Positions.size());
}

double cpuSeconds()
{
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/** Wall and process CPU time (the machine is shared: CPU time is the steadier one). */
int openCommand(const std::string& path, int repeats)
{
  vtkObject::GlobalWarningDisplayOff();
  std::vector<double> wall[2];
  std::vector<double> cpu[2];
  double checksum = 0.0;
  for (int r = 0; r < repeats; ++r)
  {
    for (int which = 0; which < 2; ++which)
    {
      const double c0 = cpuSeconds();
      const auto start = std::chrono::steady_clock::now();
      checksum += which == 0 ? openBefore(path) : openAfter(path);
      const auto stop = std::chrono::steady_clock::now();
      cpu[which].push_back(cpuSeconds() - c0);
      wall[which].push_back(std::chrono::duration<double>(stop - start).count());
    }
  }
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("{\"file\": \"%s\", \"before_wall_s\": %.6f, \"after_wall_s\": %.6f, "
              "\"before_cpu_s\": %.6f, \"after_cpu_s\": %.6f, \"cpu_ratio\": %.2f, "
              "\"repeats\": %d, \"checksum\": %g}\n",
    path.c_str(),
    median(wall[0]),
    median(wall[1]),
    median(cpu[0]),
    median(cpu[1]),
    median(cpu[0]) / median(cpu[1]),
    repeats,
    checksum);
  return 0;
}

int writeCommand(const std::string& path,
  std::size_t frames,
  std::size_t markers,
  std::size_t channels,
  std::size_t perFrame)
{
  parallax::MarkerTrial trial;
  for (std::size_t m = 0; m < markers; ++m)
  {
    trial.Labels.push_back("M" + std::to_string(m + 1));
  }
  trial.Rate = 200.0;
  trial.resize(frames, markers);
  trial.Residuals.assign(frames * markers, 1.0f);
  for (std::size_t f = 0; f < frames; ++f)
  {
    for (std::size_t m = 0; m < markers; ++m)
    {
      float* p = trial.position(f, m);
      if ((f * 31 + m * 7) % 97 == 0)
      {
        trial.Residuals[f * markers + m] = -1.0f; // about 1 % gaps
        continue;
      }
      const double t = static_cast<double>(f) / trial.Rate;
      p[0] = static_cast<float>(1000.0 * std::sin(t + static_cast<double>(m)));
      p[1] = static_cast<float>(500.0 * std::cos(0.5 * t + static_cast<double>(m)));
      p[2] = static_cast<float>(900.0 + 10.0 * static_cast<double>(m));
    }
  }
  parallax::C3DFile file = parallax::makeC3DFile(trial);
  for (std::size_t c = 0; c < channels; ++c)
  {
    file.AnalogLabels.push_back("A" + std::to_string(c + 1));
  }
  file.AnalogScales.assign(channels, 0.01);
  file.AnalogOffsets.assign(channels, 0.0);
  file.AnalogSamplesPerFrame = perFrame;
  file.Analog.resize(frames * perFrame * channels);
  for (std::size_t i = 0; i < file.Analog.size(); ++i)
  {
    file.Analog[i] = static_cast<float>(std::sin(0.001 * static_cast<double>(i)));
  }
  parallax::writeC3D(path, file);
  return 0;
}
} // namespace

int main(int argc, char** argv)
{
  try
  {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "read" && argc == 4)
    {
      return readCommand(argv[2], std::atoi(argv[3]));
    }
    if (mode == "open" && argc == 4)
    {
      return openCommand(argv[2], std::atoi(argv[3]));
    }
    if (mode == "write" && argc == 7)
    {
      return writeCommand(argv[2],
        std::strtoull(argv[3], nullptr, 10),
        std::strtoull(argv[4], nullptr, 10),
        std::strtoull(argv[5], nullptr, 10),
        std::strtoull(argv[6], nullptr, 10));
    }
    std::fprintf(stderr,
      "usage: px-bench-mocap read FILE REPEATS\n"
      "       px-bench-mocap write OUT FRAMES MARKERS CHANNELS SAMPLES_PER_FRAME\n"
      "       px-bench-mocap open FILE REPEATS\n");
    return 2;
  }
  catch (const parallax::Error& e)
  {
    std::fprintf(stderr, "px-bench-mocap: error: %s\n", e.what());
    return 2;
  }
}
