// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxExamplePanel_h
#define pxExamplePanel_h

#include "pxPluginApi.h"

#include <QWidget>

class QLabel;

/** The example plugin's dock: counts the scene's nodes and objects, live. */
class ExamplePanel : public QWidget
{
public:
  explicit ExamplePanel(const parallax::PanelContext& context);
  ~ExamplePanel() override;
  void refresh();

private:
  parallax::SceneDocument* Document;
  QLabel* Summary;
  int Listener = -1;
};

#endif
