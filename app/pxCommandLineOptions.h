// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCommandLineOptions_h
#define pxCommandLineOptions_h

#include <QSize>
#include <QString>
#include <QStringList>

namespace parallax
{
namespace gui
{
/**
 * The command line of parallax-gui: `parallax-gui [options] [FILE...]`.
 *
 * The options are declared once, as data (see the table in the .cxx), and both the parser
 * and the --help text are generated from that table. Parsing needs no QCoreApplication, so
 * --help and --version work without a display.
 */
struct CommandLineOptions
{
  QStringList Files;
  QString Screenshot; // --screenshot PNG: save the first frame and exit
  QSize Size;         // --size WxH: window size (invalid: remembered or default size)
  bool Timing = false;
  QStringList PluginPaths; // --plugin-path DIR (repeatable)
  bool Help = false;
  bool Version = false;
  QString Error; // a usage error; empty if the command line is fine

  /** arguments[0] is the program name, as in QCoreApplication::arguments(). */
  static CommandLineOptions parse(const QStringList& arguments);
  static QStringList fromArgv(int argc, char** argv);
  static QString helpText();
  static QString versionText();
  /** "1280x800" -> QSize(1280, 800); an invalid QSize for anything else. */
  static QSize parseSize(const QString& text);
};
} // namespace gui
} // namespace parallax

#endif
