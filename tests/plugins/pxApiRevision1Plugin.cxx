// SPDX-License-Identifier: GPL-3.0-or-later
// A plugin as a third party built it against the first release of plugin API version 1: it
// compiles against the frozen revision-1 headers in api_r1/ (pxPluginApi.h, pxReaderRegistry.h,
// pxFilterRegistry.h of that release, where ReaderEntry had neither Folders nor Sniff) with the
// boilerplate and metadata that revision's parallax_add_plugin generated. Today's host must
// load it and use its reader and filter (plugins.api_revision1_plugin_loads).
#include "pxPluginApi.h"

#include <QObject>

#include <vtkNew.h>
#include <vtkSimplePointsReader.h>
#include <vtkTransform.h>
#include <vtkTransformFilter.h>

// Revision 1's header had no PARALLAX_PLUGIN_API_REVISION.
#ifdef PARALLAX_PLUGIN_API_REVISION
#error "this plugin must be built against the frozen revision-1 headers in tests/plugins/api_r1"
#endif

namespace
{
void registerRevision1(parallax::PluginRegistrar& registrar)
{
  parallax::ReaderEntry reader;
  reader.Name = "api_r1_points";
  reader.Extensions = { ".r1xyz" };
  reader.Create = [](const std::string& path)
  {
    auto r = vtkSmartPointer<vtkSimplePointsReader>::New();
    r->SetFileName(path.c_str());
    return vtkSmartPointer<vtkAlgorithm>(r);
  };
  reader.Check = [](const std::string& path)
  { return path.empty() ? std::string("no file name") : std::string(); };
  registrar.addReader(reader);

  parallax::FilterEntry filter;
  filter.Name = "api_r1_shift";
  filter.Label = "Shift along z (revision-1 plugin)";
  filter.Help = "Moves the data by dz along z";
  parallax::FilterProperty dz;
  dz.Name = "dz";
  dz.Label = "Shift";
  dz.Kind = parallax::FilterProperty::Type::Number;
  dz.Default = { 1.0 };
  dz.Minimum = -100.0;
  dz.Maximum = 100.0;
  filter.Properties = { dz };
  filter.Create = [](const parallax::FilterParameters& parameters)
  {
    vtkNew<vtkTransform> shift;
    shift->Translate(0.0, 0.0, parameters.number("dz"));
    auto f = vtkSmartPointer<vtkTransformFilter>::New();
    f->SetTransform(shift);
    return vtkSmartPointer<vtkAlgorithm>(f);
  };
  registrar.addFilter(filter);
}
} // namespace

class ApiRevision1Plugin
  : public QObject
  , public parallax::Plugin
{
  Q_OBJECT
  Q_PLUGIN_METADATA(IID ParallaxPlugin_iid FILE "api_r1/api_r1_plugin.json")
  Q_INTERFACES(parallax::Plugin)

public:
  void registerComponents(parallax::PluginRegistrar& registrar) override
  {
    registerRevision1(registrar);
  }
};

#include "pxApiRevision1Plugin.moc"
