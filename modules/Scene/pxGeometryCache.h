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
class Scene;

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
  /**
   * Surface for an object: a file (resolved against the scene's folder), a procedural source,
   * or a filter applied to its input object (evaluated recursively on the input's full data,
   * not its surface, so a contour of a volume works). Throws parallax::Error.
   */
  vtkSmartPointer<vtkPolyData> object(const ObjectSpec& object,
    const Scene& scene,
    Reporter* reporter = nullptr);
  /**
   * The object's data before surface extraction (a filter's raw output, a file as read); not
   * cached. Throws parallax::Error.
   */
  static vtkSmartPointer<vtkDataObject> data(const ObjectSpec& object,
    const Scene& scene,
    Reporter* reporter = nullptr);
  /** A key that identifies the object's content (absolute paths, parameters). */
  static std::string key(const ObjectSpec& object, const Scene& scene);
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
