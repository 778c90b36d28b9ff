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

void registerMocapReaders(ReaderRegistry& registry)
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
  // Marker CSV shares `.csv` with other formats (GDAL/OGR's geo CSV): the header sniff
  // (isMarkerCsv) makes the registry take this entry for marker files only, in any
  // registration order; other CSV files go to the other `.csv` entries.
  registry.add({ "Marker CSV (frame,time,<label>_x,<label>_y,<label>_z,...)",
    { ".csv" },
    trialReader,
    [](const std::string& path) -> std::string
    {
      if (!isMarkerCsv(path))
      {
        return "not a marker CSV (the first line is neither '# parallax-markers ...' nor "
               "'frame,time,<label>_x,<label>_y,<label>_z,...') and no other CSV reader is "
               "available";
      }
      return reasonOf([&] { readMarkerCsv(path); });
    },
    false,
    [](const std::string& path) { return isMarkerCsv(path); } });
}
} // namespace parallax
