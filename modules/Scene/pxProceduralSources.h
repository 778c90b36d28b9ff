// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxProceduralSources_h
#define pxProceduralSources_h

#include "ParallaxSceneModule.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

class vtkPolyData;

namespace parallax
{
/**
 * The procedural VTK sources a scene can name instead of a file: sphere, cube, cone,
 * cylinder, plane, disk, torus, arrow, superquadric, and those feature modules add (add():
 * Parallax::Modeling's teapot and implicit shapes). Each has documented parameters with
 * defaults; unknown names or parameters, wrong sizes and out-of-range values are errors.
 *
 * Described sources (addDescribed) are objects whose content is a JSON description instead of
 * numbers, written in a scene file as {"<key>": description}: Parallax::Modeling's "csg" trees.
 * They are ObjectSpec::Kind::Source objects with Source = key and the JSON text in
 * ObjectSpec::Description.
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

  using Factory = std::function<vtkSmartPointer<vtkPolyData>(
    const std::map<std::string, std::vector<double>>& params)>;
  /** A described source: Create builds it from the JSON text (files relative to baseDir). */
  struct DescribedSource
  {
    std::string Key;
    std::string Help;
    /** Throws parallax::Error (naming subject) when the description is not valid. */
    std::function<
      void(const std::string& description, const std::string& subject, const std::string& baseDir)>
      Validate;
    std::function<vtkSmartPointer<vtkPolyData>(const std::string& description,
      const std::string& subject,
      const std::string& baseDir)>
      Create;
    /**
     * Optional: the description with its relative file names rewritten for a scene saved from
     * fromDir into toDir (both absolute folders), so they name the same files (empty: the
     * description is saved as written).
     */
    std::function<std::string(const std::string& description,
      const std::string& fromDir,
      const std::string& toDir)>
      Rebase;
  };

  static const std::vector<SourceInfo>& all();
  /**
   * Add a source (feature modules at start-up); factory gets the parameters with the defaults
   * filled in and validated. A name already present is replaced.
   */
  static void add(SourceInfo info, Factory factory);
  static void addDescribed(DescribedSource source);
  static const DescribedSource* findDescribed(const std::string& key);
  static const std::vector<DescribedSource>& described();
  /** Build a described source; throws parallax::Error for an unknown key or bad description. */
  static vtkSmartPointer<vtkPolyData> createDescribed(const std::string& key,
    const std::string& description,
    const std::string& baseDir);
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
