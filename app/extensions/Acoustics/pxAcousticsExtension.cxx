// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's acoustics part: the Audio dock and Tools > Audio.
#include "pxAudioPanel.h"
#include "pxGuiExtension.h"
#include "pxMainWindow.h"

#include <QAction>
#include <QMenu>

namespace parallax
{
namespace gui
{
namespace
{
class AcousticsExtension : public GuiExtension
{
public:
  QString name() const override { return QStringLiteral("Acoustics"); }

  void install(MainWindow& window) override
  {
    auto* panel = new AudioPanel(window);
    window.addPanel(panel, Qt::RightDockWidgetArea);
    panel->hide();
    QAction* show = window.toolsMenu()->addAction(QObject::tr("Audio..."));
    show->setObjectName("actionAudio");
    QObject::connect(show,
      &QAction::triggered,
      panel,
      [panel]
      {
        panel->show();
        panel->raise();
      });
  }
};
} // namespace

std::unique_ptr<GuiExtension> createGuiExtension_Acoustics()
{
  return std::make_unique<AcousticsExtension>();
}
} // namespace gui
} // namespace parallax
