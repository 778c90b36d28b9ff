// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxProceduralSources_h
#define pxProceduralSources_h

#include "ParallaxSceneModule.h"

#include <vtkSmartPointer.h>

#include <map>
#include <string>
#include <vector>

class vtkPolyData;

namespace parallax
{
/**
 * The procedural VTK sources a scene can name instead of a file: sphere, cube, cone,
 * cylinder, plane, disk, torus, arrow, superquadric. Each has documented parameters with
 * defaults; unknown names or parameters, wrong sizes and out-of-range values are errors.
 */
class PARALLAXSCENE_EXPORT ProceduralSources
{
public:
  struct Param
  {
    std::string Name;
    std::vector<double> Default;
    std::string Help;
    double Min; // inclusive lower bound for every component
  };
  struct SourceInfo
  {
    std::string Name;
    std::string Help;
    std::vector<Param> Params;
  };

  static const std::vector<SourceInfo>& all();
  static const SourceInfo* find(const std::string& name);
  /**
   * Check params against the source's declaration; returns "" or the problem
   * ("radius: must be >= 0", "unknown parameter 'radus' (expected radius, ...)").
   */
  static std::string validate(const std::string& name,
    const std::map<std::string, std::vector<double>>& params);
  /** Build the source's polydata; throws parallax::Error on invalid input. */
  static vtkSmartPointer<vtkPolyData> create(const std::string& name,
    const std::map<std::string, std::vector<double>>& params);
};
} // namespace parallax

#endif
