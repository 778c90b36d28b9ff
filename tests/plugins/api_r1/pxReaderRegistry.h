// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxReaderRegistry_h
#define pxReaderRegistry_h

#include "ParallaxIOModule.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;

namespace parallax
{
class Reporter;

/** One file format: a name, its extensions (lower case, with the dot) and a reader factory. */
struct PARALLAXIO_EXPORT ReaderEntry
{
  std::string Name;
  std::vector<std::string> Extensions;
  /** Returns a reader algorithm with its file name set; Update() produces output port 0. */
  std::function<vtkSmartPointer<vtkAlgorithm>(const std::string& path)> Create;
  /** Optional check run before the reader: returns "" or why the file cannot be read. */
  std::function<std::string(const std::string& path)> Check;
};

/**
 * The one registry of readers behind every front end (CLI, GUI, scene files, plugins).
 *
 * read() turns every failure into a parallax::Error that names the file and the reason: a
 * missing or unreadable file, an empty file, an unknown extension, a reader error, an
 * output without data, a cancelled load. Formats registered later win over earlier ones for
 * the same extension, so a plugin can replace a built-in reader.
 */
class PARALLAXIO_EXPORT ReaderRegistry
{
public:
  /** An empty registry (tests); use instance() for the process-wide one. */
  ReaderRegistry() = default;

  /** The process-wide registry, with the built-in formats registered. */
  static ReaderRegistry& instance();
  /** Register VTK's (.vtp .vtu .vti .vts .vtr .vtk .stl .obj .ply), OpenMesh's and PCL's. */
  static void registerBuiltins(ReaderRegistry& registry);

  void add(ReaderEntry entry);
  /** The entry for path's extension (case-insensitive), or nullptr. */
  const ReaderEntry* find(const std::string& path) const;
  const std::vector<ReaderEntry>& entries() const { return this->Entries; }
  /** All extensions, sorted and unique (".obj", ".off", ...). */
  std::vector<std::string> extensions() const;
  /** A Qt file dialog filter: "All supported (*.obj *.off ...);;Wavefront OBJ (*.obj);;...". */
  std::string fileDialogFilter() const;

  /**
   * Read a file into a new data object, detached from the reader. Progress and cancellation
   * go through reporter (may be null). Throws parallax::Error.
   */
  vtkSmartPointer<vtkDataObject> read(const std::string& path, Reporter* reporter = nullptr) const;

  /** Lower-case extension with the dot (".ply"), or "" if the name has none. */
  static std::string extensionOf(const std::string& path);

private:
  std::vector<ReaderEntry> Entries;
};
} // namespace parallax

#endif
