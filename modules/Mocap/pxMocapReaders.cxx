// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMocapReaders.h"

#include "pxBvhFile.h"
#include "pxC3DFile.h"
#include "pxError.h"
#include "pxMarkerCsv.h"
#include "pxReaderRegistry.h"
#include "pxTrcFile.h"
#include "vtkPxBvhReader.h"
#include "vtkPxMarkerTrialReader.h"

#include <vtkNew.h>

#include <memory>

namespace parallax
{
namespace
{
vtkSmartPointer<vtkAlgorithm> trialReader(const std::string& path)
{
  vtkNew<vtkPxMarkerTrialReader> reader;
  reader->SetFileName(path.c_str());
  reader->ReadTablesOff();
  return vtkSmartPointer<vtkAlgorithm>(reader.GetPointer());
}

/** Runs read(path) and returns "" or the reason it failed. */
template<typename Read>
std::string reasonOf(Read read)
{
  try
  {
    read();
    return {};
  }
  catch (const Error& e)
  {
    return e.reason();
  }
}
} // namespace

void registerMocapReaders(ReaderRegistry& registry, bool markerCsv)
{
  registry.add({ "C3D motion capture",
    { ".c3d" },
    trialReader,
    [](const std::string& path)
    {
      return reasonOf(
        [&]
        {
          C3DReadOptions options;
          options.ParametersOnly = true;
          readC3D(path, options);
        });
    } });
  registry.add({ "TRC marker trajectories", { ".trc" }, trialReader, [](const std::string& path) {
                  return reasonOf([&] { readTrc(path); });
                } });
  registry.add({ "BVH skeleton animation",
    { ".bvh" },
    [](const std::string& path) -> vtkSmartPointer<vtkAlgorithm>
    {
      vtkNew<vtkPxBvhReader> reader;
      reader->SetFileName(path.c_str());
      return vtkSmartPointer<vtkAlgorithm>(reader.GetPointer());
    },
    [](const std::string& path) { return reasonOf([&] { readBvh(path); }); } });
  if (markerCsv)
  {
    registerMarkerCsvReader(registry);
  }
}

void registerMarkerCsvReader(ReaderRegistry& registry)
{
  // Marker CSV shares `.csv` with other formats: the header sniff decides, other CSV files go
  // to the entry that had `.csv` before.
  std::shared_ptr<const ReaderEntry> previous;
  if (const ReaderEntry* before = registry.find("x.csv"))
  {
    previous = std::make_shared<const ReaderEntry>(*before);
  }
  const std::string others = previous ? " or " + previous->Name : std::string();
  const std::string notMarkers =
    "not a marker CSV (the first line is neither '# parallax-markers ...' nor "
    "'frame,time,<label>_x,<label>_y,<label>_z,...') and no other CSV reader is available";
  registry.add({ "Marker CSV (frame,time,<label>_x,...)" + others,
    { ".csv" },
    [previous, notMarkers](const std::string& path) -> vtkSmartPointer<vtkAlgorithm>
    {
      if (isMarkerCsv(path))
      {
        return trialReader(path);
      }
      if (previous && previous->Create)
      {
        return previous->Create(path);
      }
      throw Error(path, notMarkers);
    },
    [previous, notMarkers](const std::string& path) -> std::string
    {
      if (isMarkerCsv(path))
      {
        return reasonOf([&] { readMarkerCsv(path); });
      }
      if (previous)
      {
        return previous->Check ? previous->Check(path) : std::string();
      }
      return notMarkers;
    },
    previous && previous->Folders });
}
} // namespace parallax
