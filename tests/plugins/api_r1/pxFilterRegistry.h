// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxFilterRegistry_h
#define pxFilterRegistry_h

#include "ParallaxSceneModule.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;

namespace parallax
{
class Reporter;

/** The values of a filter's properties: numbers (a vector each) and strings. */
struct PARALLAXSCENE_EXPORT FilterParameters
{
  std::map<std::string, std::vector<double>> Numbers;
  std::map<std::string, std::string> Strings;

  double number(const std::string& name, double fallback = 0.0) const;
  std::vector<double> numbers(const std::string& name) const;
  std::string string(const std::string& name) const;
  bool operator==(const FilterParameters& o) const
  {
    return Numbers == o.Numbers && Strings == o.Strings;
  }
};

/**
 * One declared property of a filter. The declaration is the single source for the scene file
 * (validation, defaults), the CLI (`--set name=value`, `parallax filters`) and the GUI (the
 * generated properties editor), the idea of ParaView's server-manager XML.
 */
struct PARALLAXSCENE_EXPORT FilterProperty
{
  enum class Type
  {
    Number,  // one double in [Minimum, Maximum]
    Integer, // one integer in [Minimum, Maximum]
    Boolean, // 0 or 1
    Vector3, // three doubles
    Choice,  // one of Choices (a string)
    Text     // free text (an array name, ...)
  };
  std::string Name;
  std::string Label;
  Type Kind = Type::Number;
  std::vector<double> Default;
  std::string DefaultText;
  double Minimum = -std::numeric_limits<double>::infinity();
  double Maximum = std::numeric_limits<double>::infinity();
  std::vector<std::string> Choices;
  std::string Help;
};

PARALLAXSCENE_EXPORT const char* filterPropertyTypeName(FilterProperty::Type type);

/** A filter: its name (scene files, CLI), label (GUI), help, properties and factory. */
struct PARALLAXSCENE_EXPORT FilterEntry
{
  std::string Name;
  std::string Label;
  std::string Help;
  std::vector<FilterProperty> Properties;
  /**
   * Build the configured algorithm; the registry connects the input data to port 0 and
   * updates it. Parameters are complete (defaults filled in) and valid when this is called.
   */
  std::function<vtkSmartPointer<vtkAlgorithm>(const FilterParameters& parameters)> Create;
  /** Where the filter comes from ("built-in" or a plugin's name), for listings. */
  std::string Provider = "built-in";

  const FilterProperty* property(const std::string& name) const;
};

/**
 * The one registry of filters behind scene files, the CLI, the GUI and plugins. Built-in
 * filters: clip, slice, threshold, contour, decimate, smooth, normals, outline,
 * extract_surface, shrink, elevation, glyph. A filter registered later under the same name
 * replaces the earlier one (a plugin can override a built-in).
 */
class PARALLAXSCENE_EXPORT FilterRegistry
{
public:
  FilterRegistry() = default;
  static FilterRegistry& instance();
  static void registerBuiltins(FilterRegistry& registry);

  void add(FilterEntry entry);
  const FilterEntry* find(const std::string& name) const;
  const std::vector<FilterEntry>& entries() const { return this->Entries; }

  /** "" if parameters suit the filter, else the reason (unknown filter or property, range). */
  std::string validate(const std::string& name, const FilterParameters& parameters) const;
  /** parameters with every missing property set to its default. */
  FilterParameters complete(const std::string& name, const FilterParameters& parameters) const;
  /**
   * Parse "name=value" (numbers with commas for vectors, true/false/on/off for booleans) into
   * parameters for the filter; throws parallax::Error naming the property.
   */
  void parseAssignment(const std::string& filter,
    const std::string& assignment,
    FilterParameters& parameters) const;

  /**
   * Run a filter on input (not modified); returns the output, detached from the pipeline.
   * Throws parallax::Error (unknown filter, invalid parameters, VTK errors, empty output where
   * the input was not empty is allowed and returned).
   */
  vtkSmartPointer<vtkDataObject> apply(const std::string& name,
    const FilterParameters& parameters,
    vtkDataObject* input,
    Reporter* reporter = nullptr) const;

private:
  std::vector<FilterEntry> Entries;
};
} // namespace parallax

#endif
