// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's space-partitioning part: Tools > Octree of selected object and the Octree
// dock (region octree at a chosen depth, white/black/partial colours, statistics).
#include "pxGuiExtension.h"
#include "pxMainWindow.h"
#include "pxOctreePanel.h"
#include "pxSpatialRegistration.h"

#include <QAction>
#include <QMenu>
#include <QSpinBox>

namespace parallax
{
namespace gui
{
namespace
{
class SpatialExtension : public GuiExtension
{
public:
  QString name() const override { return QStringLiteral("Spatial"); }

  void install(MainWindow& window) override
  {
    registerSpatialFilters(); // octree, point_lod, bsp_sort in the Filters menu and scenes
    auto* panel = new OctreePanel(window);
    window.addPanel(panel, Qt::RightDockWidgetArea);
    panel->hide();
    QAction* octree = window.toolsMenu()->addAction(QObject::tr("Octree of selected object"));
    octree->setObjectName("actionSpatialOctree");
    QObject::connect(octree,
      &QAction::triggered,
      panel,
      [panel]
      {
        panel->show();
        panel->raise();
        panel->showOctree(panel->depthBox()->value());
      });
  }
};
} // namespace

std::unique_ptr<GuiExtension> createGuiExtension_Spatial()
{
  return std::make_unique<SpatialExtension>();
}
} // namespace gui
} // namespace parallax
