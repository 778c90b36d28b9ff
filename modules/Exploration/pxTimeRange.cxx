// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTimeRange.h"

#include "pxAlgorithmMonitor.h"
#include "pxColorMapping.h"
#include "pxError.h"
#include "pxReaderRegistry.h"

#include <vtkAlgorithm.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkInformation.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

namespace parallax
{
namespace
{
std::string timeLabel(double t)
{
  std::ostringstream out;
  out << "time " << t;
  return out.str();
}

/** spec's range in data (a dataset, or every dataset of a composite). */
std::array<double, 2> rangeIn(vtkDataObject* data, const ColorBy& spec, const std::string& where)
{
  std::vector<vtkDataSet*> parts;
  if (auto* ds = vtkDataSet::SafeDownCast(data))
  {
    parts.push_back(ds);
  }
  else if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        parts.push_back(leaf);
      }
    }
  }
  if (parts.empty())
  {
    throw Error(where, "has no dataset to take a colour range from");
  }
  std::array<double, 2> range{ std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  for (vtkDataSet* part : parts)
  {
    try
    {
      vtkDataArray* array = ColorMapping::findArray(part, spec);
      const int components = array->GetNumberOfComponents();
      const std::array<double, 2> r =
        ColorMapping::dataRange(array, components == 1 ? 0 : spec.Component, spec.LogScale);
      range[0] = std::min(range[0], r[0]);
      range[1] = std::max(range[1], r[1]);
    }
    catch (const Error& e)
    {
      throw Error(where, e.reason());
    }
  }
  return range;
}
} // namespace

TimeRange TimeRange::of(vtkAlgorithm* source, const ColorBy& spec, const std::string& where)
{
  if (!source)
  {
    throw Error(where, "no source to take a range over time from");
  }
  TimeRange result;
  AlgorithmMonitor monitor(source, nullptr, "Range over time");
  auto check = [&](const std::string& when)
  {
    if (!monitor.errors().empty())
    {
      throw Error(where, (when.empty() ? "" : when + ": ") + monitor.firstError());
    }
  };
  source->UpdateInformation();
  check("");
  vtkInformation* info = source->GetOutputInformation(0);
  if (info && info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double* times = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    result.Times.assign(times, times + n);
  }
  result.Range = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  auto add = [&result](const std::array<double, 2>& r)
  {
    result.PerStep.push_back(r);
    result.Range[0] = std::min(result.Range[0], r[0]);
    result.Range[1] = std::max(result.Range[1], r[1]);
  };
  if (result.Times.empty())
  {
    source->Update();
    check("");
    add(rangeIn(source->GetOutputDataObject(0), spec, where));
    return result;
  }
  for (double t : result.Times)
  {
    source->UpdateTimeStep(t);
    check(timeLabel(t));
    add(rangeIn(source->GetOutputDataObject(0), spec, where + " at " + timeLabel(t)));
  }
  return result;
}

TimeRange TimeRange::ofFile(const std::string& path, const ColorBy& spec)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto stamp = fs::last_write_time(path, ec);
  if (ec)
  {
    throw Error(path, "no such file");
  }
  std::ostringstream key;
  key << path << "|" << stamp.time_since_epoch().count() << "|" << spec.Array << "|"
      << static_cast<int>(spec.Where) << "|" << spec.Component << "|" << spec.LogScale;
  static std::mutex mutex;
  static std::map<std::string, TimeRange> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key.str()); it != cache.end())
    {
      return it->second;
    }
  }
  const ReaderEntry* entry = ReaderRegistry::instance().find(path);
  if (!entry)
  {
    throw Error(path, "no reader for this file type (for a colour range over time)");
  }
  if (entry->Check)
  {
    if (const std::string problem = entry->Check(path); !problem.empty())
    {
      throw Error(path, "cannot be read as " + entry->Name + ": " + problem);
    }
  }
  vtkSmartPointer<vtkAlgorithm> reader = entry->Create(path);
  TimeRange result = of(reader, spec, path);
  std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() > 32)
  {
    cache.clear();
  }
  cache.emplace(key.str(), result);
  return result;
}
} // namespace parallax
