// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's motion-capture part: the Motion capture dock and Tools > Open
// motion-capture trial...; the C3D/TRC/BVH/marker-CSV readers join the reader registry.
#include "pxGuiExtension.h"
#include "pxMainWindow.h"
#include "pxMocapPanel.h"
#include "pxMocapReaders.h"
#include "pxReaderRegistry.h"

#include <QAction>
#include <QFileDialog>
#include <QMenu>

namespace parallax
{
namespace gui
{
namespace
{
class MocapExtension : public GuiExtension
{
public:
  QString name() const override { return QStringLiteral("Mocap"); }

  void install(MainWindow& window) override
  {
    auto& registry = ReaderRegistry::instance();
    if (!registry.find("x.c3d"))
    {
      registerMocapReaders(registry);
    }
    auto* panel = new MocapPanel(window);
    // At the bottom (a timeline), hidden until a trial is opened, so the window's layout and
    // minimum size stay as they are without one.
    window.addPanel(panel, Qt::BottomDockWidgetArea);
    panel->hide();
    QAction* open = window.toolsMenu()->addAction(QObject::tr("Open motion-capture trial..."));
    open->setObjectName("actionOpenMocapTrial");
    QObject::connect(open,
      &QAction::triggered,
      panel,
      [panel, &window]
      {
        const QString path = QFileDialog::getOpenFileName(&window,
          QObject::tr("Open motion-capture trial"),
          QString(),
          QObject::tr("Motion capture (*.c3d *.C3D *.trc *.csv *.bvh);;All files (*)"));
        if (!path.isEmpty())
        {
          panel->openTrial(path);
        }
      });
  }
};
} // namespace

std::unique_ptr<GuiExtension> createGuiExtension_Mocap()
{
  return std::make_unique<MocapExtension>();
}
} // namespace gui
} // namespace parallax
