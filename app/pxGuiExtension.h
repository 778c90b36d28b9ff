// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxGuiExtension_h
#define pxGuiExtension_h

#include <QString>
#include <Qt>

#include <memory>
#include <vector>

class QDockWidget;
class QMenu;

namespace parallax
{
namespace gui
{
class MainWindow;

/**
 * A feature area's part of the desktop app: dock panels, menu entries, view overlays.
 *
 * Each area keeps its GUI in app/extensions/<Module>.cxx (and helper classes in
 * app/extensions/<Module>*.h/.cxx), built when the VTK module Parallax::<Module> is. The file
 * defines
 *
 *   std::unique_ptr<parallax::gui::GuiExtension> parallax::gui::createGuiExtension_<Module>();
 *
 * which the generated list (pxGuiExtensionList.cxx) calls. MainWindow installs every extension
 * after its own docks and menus exist and before the window settings are restored, and
 * destroys them before its document. Use MainWindow::addPanel() for docks (they get a toggle
 * in View > Panels and are saved with the window state) and MainWindow::toolsMenu() or
 * MainWindow::menu() for actions; report errors with MainWindow's reporter.
 */
class GuiExtension
{
public:
  virtual ~GuiExtension() = default;
  /** The feature area's name (the module's), for the log. */
  virtual QString name() const = 0;
  virtual void install(MainWindow& window) = 0;
};

/** Every extension built into this application, in module-name order. */
std::vector<std::unique_ptr<GuiExtension>> createGuiExtensions();
} // namespace gui
} // namespace parallax

#endif
