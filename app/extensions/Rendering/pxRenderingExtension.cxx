// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop app's rendering part: the Shading dock (highlight term, clipping planes), View >
// Depth precision (z-fighting demo), and the vertex-normals filter in the Filters menu.
#include "pxDepthPrecisionWindow.h"
#include "pxFilterRegistry.h"
#include "pxGuiExtension.h"
#include "pxMainWindow.h"
#include "pxShadingPanel.h"
#include "pxVertexNormals.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>

namespace parallax
{
namespace gui
{
namespace
{
class RenderingExtension : public GuiExtension
{
public:
  QString name() const override { return QStringLiteral("Rendering"); }

  void install(MainWindow& window) override
  {
    VertexNormals::registerFilter(FilterRegistry::instance());
    auto* panel = new ShadingPanel(window);
    window.addPanel(panel, Qt::RightDockWidgetArea);
    panel->hide();
    QAction* shading = window.toolsMenu()->addAction(QObject::tr("Shading and clipping planes"));
    shading->setObjectName("actionShadingPanel");
    QObject::connect(shading,
      &QAction::triggered,
      panel,
      [panel]
      {
        panel->show();
        panel->raise();
      });
    QAction* depth = window.toolsMenu()->addAction(QObject::tr("Depth precision..."));
    depth->setObjectName("actionDepthPrecision");
    QObject::connect(depth,
      &QAction::triggered,
      &window,
      [&window]
      {
        auto* dialog = window.findChild<DepthPrecisionWindow*>("DepthPrecisionWindow");
        if (!dialog)
        {
          dialog = new DepthPrecisionWindow(&window);
        }
        dialog->show();
        dialog->raise();
      });
  }
};
} // namespace

std::unique_ptr<GuiExtension> createGuiExtension_Rendering()
{
  return std::make_unique<RenderingExtension>();
}
} // namespace gui
} // namespace parallax
