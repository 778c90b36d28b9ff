// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's dataset-exploration part: the exploration readers (volumes, DICOM, LAS,
// geo data) in the reader registry, and Tools > Colour by array with the Colour dock.
#include "pxColorPanel.h"
#include "pxExplorationReaders.h"
#include "pxGuiExtension.h"
#include "pxMainWindow.h"
#include "pxReaderRegistry.h"

#include <QAction>
#include <QMenu>

namespace parallax
{
namespace gui
{
namespace
{
class ExplorationExtension : public GuiExtension
{
public:
  QString name() const override { return QStringLiteral("Exploration"); }

  void install(MainWindow& window) override
  {
    // Registered once per process: later entries win, so a repeat would only add duplicates.
    static const bool readers = []
    {
      registerExplorationReaders(ReaderRegistry::instance());
      return true;
    }();
    (void)readers;
    auto* panel = new ColorPanel(window);
    window.addPanel(panel, Qt::RightDockWidgetArea);
    panel->hide();
    QAction* colour = window.toolsMenu()->addAction(QObject::tr("Colour by array"));
    colour->setObjectName("actionExplorationColor");
    QObject::connect(colour,
      &QAction::triggered,
      panel,
      [panel]
      {
        panel->show();
        panel->raise();
        panel->refresh();
      });
  }
};
} // namespace

std::unique_ptr<GuiExtension> createGuiExtension_Exploration()
{
  return std::make_unique<ExplorationExtension>();
}
} // namespace gui
} // namespace parallax
