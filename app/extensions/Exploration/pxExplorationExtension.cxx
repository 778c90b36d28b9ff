// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's dataset-exploration part: the exploration readers (volumes, DICOM, LAS,
// geo data) in the reader registry, the scene decorator that draws the nodes' "exploration"
// sections, and the Colour, Volume and Probe docks with their Tools menu entries, and
// Tools > Import geo-referenced data.
#include "pxColorPanel.h"
#include "pxExplorationDecorator.h"
#include "pxExplorationReaders.h"
#include "pxGeoImport.h"
#include "pxGuiExtension.h"
#include "pxMainWindow.h"
#include "pxProbePanel.h"
#include "pxReaderRegistry.h"
#include "pxVolumePanel.h"

#include <QAction>
#include <QMenu>

namespace parallax
{
namespace gui
{
namespace
{
template<typename Panel>
void addPanelAction(MainWindow& window,
  Panel* panel,
  const QString& text,
  const QString& objectName)
{
  window.addPanel(panel, Qt::RightDockWidgetArea);
  panel->hide();
  QAction* action = window.toolsMenu()->addAction(text);
  action->setObjectName(objectName);
  QObject::connect(action,
    &QAction::triggered,
    panel,
    [panel]
    {
      panel->show();
      panel->raise();
      panel->refresh();
    });
}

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
      installExplorationDecorator();
      return true;
    }();
    (void)readers;
    addPanelAction(window,
      new ColorPanel(window),
      QObject::tr("Colour by array"),
      QStringLiteral("actionExplorationColor"));
    addPanelAction(window,
      new VolumePanel(window),
      QObject::tr("Volume and slices"),
      QStringLiteral("actionExplorationVolume"));
    addPanelAction(window,
      new ProbePanel(window),
      QObject::tr("Probe and measure"),
      QStringLiteral("actionExplorationProbe"));
    QAction* geo = window.toolsMenu()->addAction(QObject::tr("Import geo-referenced data..."));
    geo->setObjectName("actionExplorationGeoImport");
    QObject::connect(geo, &QAction::triggered, &window, [&window] { GeoImport::run(window); });
  }
};
} // namespace

std::unique_ptr<GuiExtension> createGuiExtension_Exploration()
{
  return std::make_unique<ExplorationExtension>();
}
} // namespace gui
} // namespace parallax
