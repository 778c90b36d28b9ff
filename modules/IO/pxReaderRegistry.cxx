// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxReaderRegistry.h"

#include "pxAlgorithmMonitor.h"
#include "pxError.h"
#include "pxMeshFileChecks.h"
#include "pxPlyCheck.h"
#include "pxReporter.h"
#include "vtkPxOpenMeshReader.h"
#include "vtkPxPCDReader.h"

#include <vtkAlgorithm.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDataSetReader.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkSTLReader.h>
#include <vtkXMLGenericDataObjectReader.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace parallax
{
namespace
{
template<typename ReaderT>
ReaderEntry makeEntry(std::string name, std::vector<std::string> extensions)
{
  return ReaderEntry{ std::move(name),
    std::move(extensions),
    [](const std::string& path) -> vtkSmartPointer<vtkAlgorithm>
    {
      auto reader = vtkSmartPointer<ReaderT>::New();
      reader->SetFileName(path.c_str());
      return reader;
    },
    {} };
}

std::string joined(const std::vector<std::string>& items, const char* separator)
{
  std::ostringstream out;
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    out << (i ? separator : "") << items[i];
  }
  return out.str();
}

bool hasData(vtkDataObject* object)
{
  if (auto* ds = vtkDataSet::SafeDownCast(object))
  {
    return ds->GetNumberOfPoints() > 0 || ds->GetNumberOfCells() > 0;
  }
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(object))
  {
    return cds->GetNumberOfPoints() > 0;
  }
  return object != nullptr;
}
} // namespace

ReaderRegistry& ReaderRegistry::instance()
{
  static ReaderRegistry registry = []
  {
    ReaderRegistry r;
    registerBuiltins(r);
    return r;
  }();
  return registry;
}

void ReaderRegistry::registerBuiltins(ReaderRegistry& registry)
{
  registry.add(makeEntry<vtkXMLGenericDataObjectReader>(
    "VTK XML data", { ".vtp", ".vtu", ".vti", ".vts", ".vtr", ".vtm" }));
  registry.add(makeEntry<vtkDataSetReader>("VTK legacy data", { ".vtk" }));
  ReaderEntry stl = makeEntry<vtkSTLReader>("Stereolithography STL", { ".stl" });
  stl.Check = checkStlFile;
  registry.add(std::move(stl));
  registry.add(makeEntry<vtkOBJReader>("Wavefront OBJ", { ".obj" }));
  ReaderEntry ply = makeEntry<vtkPLYReader>("Stanford PLY", { ".ply" });
  ply.Check = checkPlyFile;
  registry.add(std::move(ply));
  ReaderEntry openMesh = makeEntry<vtkPxOpenMeshReader>("OpenMesh (OFF, OM)", { ".off", ".om" });
  openMesh.Check = [](const std::string& path)
  { return extensionOf(path) == ".off" ? checkOffFile(path) : std::string(); };
  registry.add(std::move(openMesh));
  registry.add(makeEntry<vtkPxPCDReader>("PCL point cloud", { ".pcd" }));
}

void ReaderRegistry::add(ReaderEntry entry)
{
  for (auto& ext : entry.Extensions)
  {
    std::transform(ext.begin(),
      ext.end(),
      ext.begin(),
      [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  }
  this->Entries.push_back(std::move(entry));
}

std::string ReaderRegistry::extensionOf(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(),
    ext.end(),
    ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

const ReaderEntry* ReaderRegistry::find(const std::string& path) const
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
  {
    // A folder is one dataset for readers that say so (the last registered wins).
    for (auto it = this->Entries.rbegin(); it != this->Entries.rend(); ++it)
    {
      if (it->Folders)
      {
        return &*it;
      }
    }
    return nullptr;
  }
  const std::string ext = extensionOf(path);
  const ReaderEntry* fallback = nullptr;
  const ReaderEntry* declined = nullptr;
  for (auto it = this->Entries.rbegin(); it != this->Entries.rend(); ++it)
  {
    if (std::find(it->Extensions.begin(), it->Extensions.end(), ext) == it->Extensions.end())
    {
      continue;
    }
    if (!it->Sniff)
    {
      fallback = fallback ? fallback : &*it;
      continue;
    }
    // A content test that cannot read the file declines it; read() reports the real reason.
    bool accepted = false;
    try
    {
      accepted = it->Sniff(path);
    }
    catch (...)
    {
      accepted = false;
    }
    if (accepted)
    {
      return &*it;
    }
    declined = declined ? declined : &*it;
  }
  // With no other reader for the extension, the (last) one that declined explains why.
  return fallback ? fallback : declined;
}

std::vector<std::string> ReaderRegistry::extensions() const
{
  std::set<std::string> all;
  for (const auto& e : this->Entries)
  {
    all.insert(e.Extensions.begin(), e.Extensions.end());
  }
  return { all.begin(), all.end() };
}

std::string ReaderRegistry::fileDialogFilter() const
{
  std::vector<std::string> patterns;
  for (const auto& ext : this->extensions())
  {
    patterns.push_back("*" + ext);
  }
  std::ostringstream out;
  out << "All supported files (" << joined(patterns, " ") << ")";
  for (const auto& e : this->Entries)
  {
    std::vector<std::string> own;
    for (const auto& ext : e.Extensions)
    {
      own.push_back("*" + ext);
    }
    out << ";;" << e.Name << " (" << joined(own, " ") << ")";
  }
  out << ";;All files (*)";
  return out.str();
}

vtkSmartPointer<vtkDataObject> ReaderRegistry::read(const std::string& path,
  Reporter* reporter) const
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
  {
    throw Error(path, "no such file");
  }
  if (fs::is_directory(status))
  {
    if (!this->find(path))
    {
      throw Error(path, "is a directory, not a file");
    }
  }
  else if (!std::ifstream(path, std::ios::binary).good())
  {
    throw Error(path, "cannot be opened for reading (permission denied?)");
  }
  else if (fs::file_size(path, ec) == 0)
  {
    throw Error(path, "the file is empty");
  }
  const ReaderEntry* entry = this->find(path);
  if (!entry)
  {
    const std::string ext = extensionOf(path);
    throw Error(path,
      (ext.empty() ? std::string("the file name has no extension")
                   : "unsupported file type '" + ext + "'") +
        " (supported: " + joined(this->extensions(), " ") + ")");
  }

  if (entry->Check)
  {
    const std::string problem = entry->Check(path);
    if (!problem.empty())
    {
      throw Error(path, "cannot be read as " + entry->Name + ": " + problem);
    }
  }
  vtkSmartPointer<vtkAlgorithm> reader = entry->Create(path);
  const std::string label = "Reading " + fs::path(path).filename().string();
  AlgorithmMonitor monitor(reader, reporter, label);
  if (reporter)
  {
    reporter->progress(0.0, label);
  }
  reader->Update();
  if (monitor.aborted())
  {
    throw Error(path, "loading was cancelled");
  }
  if (!monitor.errors().empty())
  {
    // Readers often start their message with the file name; the Error names it already.
    std::string why = monitor.firstError();
    for (const std::string& prefix : { path + ": ", fs::path(path).filename().string() + ": " })
    {
      if (why.rfind(prefix, 0) == 0)
      {
        why.erase(0, prefix.size());
        break;
      }
    }
    throw Error(path, "cannot be read as " + entry->Name + ": " + why);
  }
  vtkDataObject* output = reader->GetOutputDataObject(0);
  if (!hasData(output))
  {
    throw Error(path,
      "contains no points or cells (the file may be corrupt or not a " + entry->Name + " file)");
  }
  vtkSmartPointer<vtkDataObject> result;
  result.TakeReference(output->NewInstance());
  result->ShallowCopy(output);
  if (reporter)
  {
    reporter->progress(1.0, label);
  }
  return result;
}
} // namespace parallax
