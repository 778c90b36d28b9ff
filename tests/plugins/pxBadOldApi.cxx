// SPDX-License-Identifier: GPL-3.0-or-later
// A plugin built against plugin API version 0: the interface id says so.
#include "pxPluginApi.h"

#include <QObject>

class BadOldApiPlugin
  : public QObject
  , public parallax::Plugin
{
  Q_OBJECT
  Q_PLUGIN_METADATA(IID "org.parallax.Plugin/0")
  Q_INTERFACES(parallax::Plugin)

public:
  void registerComponents(parallax::PluginRegistrar&) override {}
};

#include "pxBadOldApi.moc"
