// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPluginApi_h
#define pxPluginApi_h

/**
 * The Parallax plugin API: the one application header a plugin includes (with the public
 * headers of the Parallax modules it uses, such as pxReaderRegistry.h and pxFilterRegistry.h).
 *
 * A plugin is a Qt plugin (a shared library loaded with QPluginLoader) whose root object
 * implements parallax::Plugin:
 *
 *   class MyPlugin : public QObject, public parallax::Plugin
 *   {
 *     Q_OBJECT
 *     Q_PLUGIN_METADATA(IID ParallaxPlugin_iid FILE "myplugin.json")
 *     Q_INTERFACES(parallax::Plugin)
 *   public:
 *     void registerComponents(parallax::PluginRegistrar& registrar) override;
 *   };
 *
 * parallax_add_plugin() (CMake, from the SDK) generates this boilerplate and the JSON metadata.
 * The metadata (name, version, description, what the plugin provides, the SDK version it was
 * built for) can be listed without loading the library. See docs/plugins/authoring.md for the
 * compatibility promise: the interface id carries PARALLAX_PLUGIN_API_VERSION and changes
 * whenever this header changes incompatibly, so an old plugin is refused with a clear message
 * instead of crashing.
 */

#include "pxFilterRegistry.h"
#include "pxReaderRegistry.h"

#include <QtPlugin>

#include <functional>
#include <string>
#include <vector>

class QWidget;

#define PARALLAX_PLUGIN_API_VERSION 1
/**
 * Revision within version 1. 2 added render passes, tracker drivers, sound sources (and
 * ReaderEntry::Folders); 3 added ReaderEntry::Sniff. A plugin's metadata names the revision it
 * was built with ("api_revision", written by parallax_add_plugin; without it: 2 when
 * "provides" lists render_passes, else 1) and the host reads the entries the plugin passes in
 * that revision's layout, so plugins built against an older revision of version 1 keep
 * loading (tests/plugins/api_r1 builds one against frozen revision-1 headers).
 */
#define PARALLAX_PLUGIN_API_REVISION 3
#define ParallaxPlugin_iid "org.parallax.Plugin/1"

namespace parallax
{
class SceneDocument;
// Contribution kinds of API version 1's second revision (declared in their modules' headers:
// pxRenderPassRegistry.h, pxTrackerDriverRegistry.h, pxSoundSourceRegistry.h).
struct RenderPassEntry;
struct TrackerDriverEntry;
struct SoundSourceEntry;

/** What a GUI panel gets when the desktop app creates it. */
struct PanelContext
{
  /** The main window; the panel's widget is put in a dock widget parented to it. */
  QWidget* Parent = nullptr;
  /** The open scene (read it, edit it through its undoable operations). */
  SceneDocument* Document = nullptr;
  /** Ask the 3D view to render soon. */
  std::function<void()> RequestRender;
};

/** A dock panel contributed by a plugin (desktop app only). */
struct PanelEntry
{
  /** Unique name (object name of the dock, settings key). */
  std::string Name;
  /** Dock title. */
  std::string Title;
  std::function<QWidget*(const PanelContext& context)> Create;
};

/**
 * What the host offers a plugin while it registers. Everything a plugin adds is checked when
 * registerComponents() returns: a name that another plugin already registered, or an exception
 * thrown during registration, rejects the whole plugin (nothing of it is kept) and the reason is
 * shown with the plugin's path.
 */
class PluginRegistrar
{
public:
  virtual ~PluginRegistrar() = default;
  /** A file format (extensions, reader factory); see ReaderRegistry. */
  virtual void addReader(ReaderEntry entry) = 0;
  /** A filter with its declared properties; the GUI generates its editor from them. */
  virtual void addFilter(FilterEntry entry) = 0;
  /** A GUI dock panel; kept but not created in the command line. */
  virtual void addPanel(PanelEntry entry) = 0;
  /** The SDK version of the host (PARALLAX_PLUGIN_API_VERSION it was built with). */
  virtual int apiVersion() const = 0;

  // Added after the first release of version 1 (new virtual functions go at the end, so
  // plugins built against the older header keep loading; see PARALLAX_PLUGIN_API_REVISION).
  /** A named render pass (pxRenderPassRegistry.h): `render --pass`, View > Render pass. */
  virtual void addRenderPass(const RenderPassEntry& entry) = 0;
  /** A head-tracker driver (pxTrackerDriverRegistry.h): `tracker`, the Display panel. */
  virtual void addTrackerDriver(const TrackerDriverEntry& entry) = 0;
  /** A sound-source generator (pxSoundSourceRegistry.h): scene "sounds" signal types. */
  virtual void addSoundSource(const SoundSourceEntry& entry) = 0;
  /** The plugin search path, in order (a plugin that loads scripts looks there). */
  virtual std::vector<std::string> searchPaths() const = 0;
  /**
   * A problem that does not reject the plugin (a script that failed to load, ...): shown with
   * the plugin in the log and the plugin manager. Name the file and line.
   */
  virtual void reportProblem(const std::string& message) = 0;
};

/** The interface a plugin's root object implements. */
class Plugin
{
public:
  virtual ~Plugin() = default;
  virtual void registerComponents(PluginRegistrar& registrar) = 0;
};
} // namespace parallax

Q_DECLARE_INTERFACE(parallax::Plugin, ParallaxPlugin_iid)

#endif
