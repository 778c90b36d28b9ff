// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's segment-fitting part: the Segments dock and Tools > Fit segments...
#include "pxGuiExtension.h"
#include "pxKinematicsPanel.h"
#include "pxMainWindow.h"

#include <QAction>
#include <QMenu>

namespace parallax
{
namespace gui
{
namespace
{
class KinematicsExtension : public GuiExtension
{
public:
  QString name() const override { return QStringLiteral("Kinematics"); }

  void install(MainWindow& window) override
  {
    auto* panel = new KinematicsPanel(window);
    window.addPanel(panel, Qt::RightDockWidgetArea);
    panel->hide(); // shown by Tools > Fit segments or View > Panels
    QAction* fit = window.toolsMenu()->addAction(QObject::tr("Fit segments..."));
    fit->setObjectName("actionFitSegments");
    QObject::connect(fit, &QAction::triggered, panel, &KinematicsPanel::fitInteractively);
  }
};
} // namespace

std::unique_ptr<GuiExtension> createGuiExtension_Kinematics()
{
  return std::make_unique<KinematicsExtension>();
}
} // namespace gui
} // namespace parallax
