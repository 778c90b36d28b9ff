// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxExamplePanel.h"

#include "pxScene.h"
#include "pxSceneDocument.h"

#include <QLabel>
#include <QVBoxLayout>

ExamplePanel::ExamplePanel(const parallax::PanelContext& context)
  : QWidget(context.Parent)
  , Document(context.Document)
  , Summary(new QLabel(this))
{
  this->setObjectName(QStringLiteral("examplePanelWidget"));
  this->Summary->setObjectName(QStringLiteral("exampleSummary"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(this->Summary);
  layout->addStretch(1);
  if (this->Document)
  {
    this->Listener =
      this->Document->addListener([this](const parallax::SceneChange&) { this->refresh(); });
  }
  this->refresh();
}

ExamplePanel::~ExamplePanel()
{
  if (this->Document && this->Listener >= 0)
  {
    this->Document->removeListener(this->Listener);
  }
}

void ExamplePanel::refresh()
{
  if (!this->Document)
  {
    this->Summary->setText(tr("No scene"));
    return;
  }
  const parallax::Scene& scene = this->Document->scene();
  int objects = 0;
  for (parallax::NodeId id : scene.depthFirst())
  {
    objects += scene.at(id).Object.Type != parallax::ObjectSpec::Kind::None ? 1 : 0;
  }
  this->Summary->setText(
    tr("%1 nodes, %2 objects").arg(static_cast<int>(scene.size())).arg(objects));
}
