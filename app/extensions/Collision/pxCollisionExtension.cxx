// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's collision part: the Collision dock and Tools > Detect collisions.
#include "pxCollisionPanel.h"
#include "pxGuiExtension.h"
#include "pxMainWindow.h"

#include <QAction>
#include <QCheckBox>
#include <QMenu>

namespace parallax
{
namespace gui
{
namespace
{
class CollisionExtension : public GuiExtension
{
public:
  QString name() const override { return QStringLiteral("Collision"); }

  void install(MainWindow& window) override
  {
    auto* panel = new CollisionPanel(window);
    window.addPanel(panel, Qt::RightDockWidgetArea);
    panel->hide();
    QAction* toggle = window.toolsMenu()->addAction(QObject::tr("Detect collisions"));
    toggle->setObjectName("actionCollisionDetect");
    toggle->setCheckable(true);
    QObject::connect(toggle,
      &QAction::toggled,
      panel,
      [panel](bool on)
      {
        panel->show();
        panel->raise();
        panel->enabledBox()->setChecked(on);
      });
    QObject::connect(panel->enabledBox(), &QCheckBox::toggled, toggle, &QAction::setChecked);
  }
};
} // namespace

std::unique_ptr<GuiExtension> createGuiExtension_Collision()
{
  return std::make_unique<CollisionExtension>();
}
} // namespace gui
} // namespace parallax
