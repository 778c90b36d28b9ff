// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxGeometryCache_h
#define pxGeometryCache_h

#include "ParallaxSceneModule.h"

#include <vtkSmartPointer.h>

#include <map>
#include <mutex>
#include <string>

class vtkDataObject;
class vtkPolyData;

namespace parallax
{
class Reporter;
struct ObjectSpec;

/**
 * Renderable surfaces for scene objects, computed once per file or source. A file goes
 * through the ReaderRegistry and becomes polygonal (surface extraction for volumes, grids
 * and composite data; normals for meshes without them). Thread-safe, so the GUI can fill it
 * from a worker thread (with progress and cancel) before building the view.
 */
class PARALLAXSCENE_EXPORT GeometryCache
{
public:
  /** Surface for an absolute file path; throws parallax::Error. */
  vtkSmartPointer<vtkPolyData> file(const std::string& absolutePath, Reporter* reporter = nullptr);
  /** Surface for an object (file resolved against baseDir, or a procedural source). */
  vtkSmartPointer<vtkPolyData> object(const ObjectSpec& object,
    const std::string& absolutePath,
    Reporter* reporter = nullptr);
  bool contains(const std::string& absolutePath) const;
  void clear();
  /** Turn any data object into renderable polydata (shared with tests and the CLI). */
  static vtkSmartPointer<vtkPolyData> toSurface(vtkSmartPointer<vtkDataObject> data);

private:
  mutable std::mutex Mutex;
  std::map<std::string, vtkSmartPointer<vtkPolyData>> Entries;
};
} // namespace parallax

#endif
