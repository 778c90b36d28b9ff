// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxExplorationReaders.h"

#include "pxError.h"
#include "pxGeoReader.h"
#include "pxReaderRegistry.h"
#include "vtkPxLASReader.h"
#include "vtkPxPVDReader.h"

#include <gdcmDirectory.h>
#include <gdcmIPPSorter.h>
#include <gdcmScanner.h>
#include <gdcmTag.h>
#include <vtkGDCMImageReader.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkNrrdReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTrivialProducer.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace parallax
{
namespace
{
namespace fs = std::filesystem;

/** The first bytes of a MetaImage header must be "Key = value" lines. */
std::string checkMetaImage(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.find('=') == std::string::npos)
  {
    return "not a MetaImage header (expected 'Key = Value' lines such as 'ObjectType = Image')";
  }
  return "";
}

std::string checkNrrd(const std::string& path)
{
  char magic[5] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(magic, 4);
  if (std::strncmp(magic, "NRRD", 4) != 0)
  {
    return "not a NRRD file (no 'NRRD000X' magic line)";
  }
  return "";
}

/** Error events of a VTK reader become the message of a parallax::Error. */
struct ErrorCollector
{
  std::string First;
  static void onError(vtkObject*, unsigned long, void* self, void* call)
  {
    auto* me = static_cast<ErrorCollector*>(self);
    if (me->First.empty() && call)
    {
      me->First = static_cast<const char*>(call);
    }
  }
};

vtkSmartPointer<vtkAlgorithm> producerOf(vtkDataObject* data)
{
  auto producer = vtkSmartPointer<vtkTrivialProducer>::New();
  producer->SetOutput(data);
  return producer;
}
} // namespace

DicomSeries DicomSeries::find(const std::string& fileOrFolder)
{
  std::error_code ec;
  const bool isFolder = fs::is_directory(fileOrFolder, ec);
  const fs::path folder = isFolder ? fs::path(fileOrFolder) : fs::path(fileOrFolder).parent_path();
  gdcm::Directory directory;
  directory.Load(folder.empty() ? std::string(".") : folder.string(), false);
  const gdcm::Tag seriesTag(0x0020, 0x000e), positionTag(0x0020, 0x0032);
  gdcm::Scanner scanner;
  scanner.AddTag(seriesTag);
  scanner.AddTag(positionTag);
  if (!scanner.Scan(directory.GetFilenames()))
  {
    throw Error(fileOrFolder, "the DICOM files of the folder cannot be scanned");
  }
  std::vector<std::string> files;
  for (const std::string& f : scanner.GetKeys())
  {
    files.push_back(f);
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
  {
    throw Error(fileOrFolder, "no DICOM file in " + folder.string());
  }
  DicomSeries series;
  std::string wanted;
  bool found = isFolder;
  const std::string& key = isFolder ? files.front() : fileOrFolder;
  for (const std::string& f : files)
  {
    if (f == key || fs::equivalent(f, key, ec))
    {
      const char* uid = scanner.GetValue(f.c_str(), seriesTag);
      wanted = uid ? uid : "";
      found = true;
      break;
    }
  }
  if (!found)
  {
    throw Error(fileOrFolder, "not a DICOM file (GDCM cannot parse it)");
  }
  std::vector<std::string> members;
  for (const std::string& f : files)
  {
    const char* uid = scanner.GetValue(f.c_str(), seriesTag);
    if ((uid ? std::string(uid) : std::string()) == wanted)
    {
      if (!scanner.GetValue(f.c_str(), positionTag))
      {
        throw Error(f, "has no Image Position (Patient) (0020,0032); cannot order the slices");
      }
      members.push_back(f);
    }
  }
  series.SeriesUid = wanted;
  if (members.size() == 1)
  {
    series.Files = members;
    return series;
  }
  gdcm::IPPSorter sorter;
  sorter.SetComputeZSpacing(true);
  sorter.SetZSpacingTolerance(1e-3);
  if (!sorter.Sort(members))
  {
    throw Error(fileOrFolder,
      "the " + std::to_string(members.size()) +
        " slices of the series cannot be sorted (not parallel, or duplicate positions)");
  }
  series.Files = sorter.GetFilenames();
  series.SliceSpacing = sorter.GetZSpacing();
  if (!(series.SliceSpacing > 0.0))
  {
    throw Error(fileOrFolder, "the slices of the series are not equally spaced");
  }
  return series;
}

vtkSmartPointer<vtkImageData> DicomSeries::read() const
{
  if (this->Files.empty())
  {
    throw Error("DICOM series", "has no files");
  }
  vtkNew<vtkGDCMImageReader> reader;
  vtkNew<vtkStringArray> names;
  for (const std::string& f : this->Files)
  {
    names->InsertNextValue(f);
  }
  reader->SetFileNames(names);
  // Patient coordinates: keep the rows as stored and take the origin from the first slice.
  reader->FileLowerLeftOn();
  ErrorCollector errors;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(&ErrorCollector::onError);
  callback->SetClientData(&errors);
  reader->AddObserver(vtkCommand::ErrorEvent, callback);
  reader->Update();
  if (!errors.First.empty())
  {
    throw Error(this->Files.front(), "cannot be read as DICOM: " + errors.First);
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  if (image->GetNumberOfPoints() == 0 || !image->GetPointData()->GetScalars())
  {
    throw Error(this->Files.front(), "the DICOM series has no pixel data");
  }
  if (this->SliceSpacing > 0.0)
  {
    double spacing[3];
    image->GetSpacing(spacing);
    spacing[2] = this->SliceSpacing;
    image->SetSpacing(spacing);
  }
  image->GetPointData()->GetScalars()->SetName("DICOMImage");
  return image;
}

void registerExplorationReaders(ReaderRegistry& registry)
{
  registry.add({ "MetaImage",
    { ".mhd", ".mha" },
    [](const std::string& path)
    {
      auto reader = vtkSmartPointer<vtkMetaImageReader>::New();
      reader->SetFileName(path.c_str());
      return vtkSmartPointer<vtkAlgorithm>(reader);
    },
    checkMetaImage });
  registry.add({ "NRRD",
    { ".nrrd", ".nhdr" },
    [](const std::string& path)
    {
      auto reader = vtkSmartPointer<vtkNrrdReader>::New();
      reader->SetFileName(path.c_str());
      return vtkSmartPointer<vtkAlgorithm>(reader);
    },
    checkNrrd });
  registry.add({ "DICOM series (GDCM)",
    { ".dcm" },
    [](const std::string& path)
    {
      vtkSmartPointer<vtkImageData> image = DicomSeries::find(path).read();
      return producerOf(image);
    },
    nullptr,
    true }); // a folder is a series
  registry.add({ "LAS point cloud",
    { ".las" },
    [](const std::string& path)
    {
      auto reader = vtkSmartPointer<vtkPxLASReader>::New();
      reader->SetFileName(path.c_str());
      return vtkSmartPointer<vtkAlgorithm>(reader);
    },
    nullptr });
  registry.add({ "ParaView data collection (time steps)",
    { ".pvd" },
    [](const std::string& path)
    {
      auto reader = vtkSmartPointer<vtkPxPVDReader>::New();
      reader->SetFileName(path.c_str());
      return vtkSmartPointer<vtkAlgorithm>(reader);
    },
    nullptr });
  registry.add({ "Geo data (GDAL/OGR; east-north-up around the first point)",
    GeoData::extensions(),
    [](const std::string& path)
    {
      const GeoData data = GeoData::read(path);
      return producerOf(data.toLocal(data.defaultFrame()));
    },
    nullptr });
}
} // namespace parallax
