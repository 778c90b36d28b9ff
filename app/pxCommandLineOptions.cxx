// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCommandLineOptions.h"

#include "pxReaderRegistry.h"
#include "pxResources.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QRegularExpression>

#include <vector>

namespace parallax
{
namespace gui
{
namespace
{
/** One option: its names, the value it takes ("" for a flag) and its help line. */
struct OptionSpec
{
  QStringList Names;
  QString ValueName;
  QString Help;
};

const std::vector<OptionSpec>& optionTable()
{
  static const std::vector<OptionSpec> table = {
    { { "screenshot" },
      "PNG",
      "After the first frame is rendered, save a PNG of the 3D view and exit (status 2 if a "
      "file failed to load, the PNG is written anyway)." },
    { { "size" }, "WxH", "Window size in pixels, e.g. 1280x800." },
    { { "plugin-path" },
      "DIR",
      "Also load plugins from DIR (repeatable; searched before PARALLAX_PLUGIN_PATH and the "
      "installed plugin folder)." },
    { { "timing" },
      "",
      "Print \"first-frame-ms: N\" on stdout: milliseconds from program start to the first "
      "frame showing the loaded files." },
    { { "h", "help" }, "", "Show this help and exit." },
    { { "v", "version" }, "", "Show the version and exit." },
  };
  return table;
}

QString optionSynopsis(const OptionSpec& spec)
{
  QStringList forms;
  for (const QString& name : spec.Names)
  {
    forms << (name.size() == 1 ? "-" + name : "--" + name);
  }
  QString text = forms.join(", ");
  if (!spec.ValueName.isEmpty())
  {
    text += " " + spec.ValueName;
  }
  return text;
}

/** Word-wrap text to width columns, every line indented by indent spaces but the first. */
QString wrap(const QString& text, int indent, int width)
{
  QString out;
  int column = indent;
  for (const QString& word : text.split(' ', Qt::SkipEmptyParts))
  {
    if (column > indent && column + 1 + word.size() > width)
    {
      out += '\n' + QString(indent, ' ');
      column = indent;
    }
    else if (column > indent)
    {
      out += ' ';
      ++column;
    }
    out += word;
    column += word.size();
  }
  return out;
}
} // namespace

QStringList CommandLineOptions::fromArgv(int argc, char** argv)
{
  QStringList list;
  for (int i = 0; i < argc; ++i)
  {
    list << QString::fromLocal8Bit(argv[i]);
  }
  return list;
}

QSize CommandLineOptions::parseSize(const QString& text)
{
  static const QRegularExpression pattern("^\\s*(\\d{1,5})\\s*[xX]\\s*(\\d{1,5})\\s*$");
  const QRegularExpressionMatch m = pattern.match(text);
  if (!m.hasMatch())
  {
    return {};
  }
  const int w = m.captured(1).toInt();
  const int h = m.captured(2).toInt();
  if (w < 16 || h < 16 || w > 16384 || h > 16384)
  {
    return {};
  }
  return { w, h };
}

CommandLineOptions CommandLineOptions::parse(const QStringList& arguments)
{
  CommandLineOptions options;
  QCommandLineParser parser;
  parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
  for (const OptionSpec& spec : optionTable())
  {
    QCommandLineOption option(spec.Names, spec.Help);
    if (!spec.ValueName.isEmpty())
    {
      option.setValueName(spec.ValueName);
    }
    parser.addOption(option);
  }
  parser.addPositionalArgument("FILE", "Scene or data files.", "[FILE...]");
  const QStringList args = arguments.isEmpty() ? QStringList{ "parallax-gui" } : arguments;
  if (!parser.parse(args))
  {
    options.Error = parser.errorText();
    return options;
  }
  options.Help = parser.isSet("help");
  options.Version = parser.isSet("version");
  options.Timing = parser.isSet("timing");
  options.Files = parser.positionalArguments();
  if (parser.isSet("screenshot"))
  {
    options.Screenshot = parser.value("screenshot");
    if (options.Screenshot.isEmpty())
    {
      options.Error = "--screenshot needs a file name";
    }
  }
  options.PluginPaths = parser.values("plugin-path");
  if (parser.isSet("size"))
  {
    options.Size = parseSize(parser.value("size"));
    if (!options.Size.isValid())
    {
      options.Error = QString("invalid --size '%1' (expected WxH, e.g. 1280x800, each 16 to 16384)")
                        .arg(parser.value("size"));
    }
  }
  return options;
}

QString CommandLineOptions::helpText()
{
  QStringList extensions;
  for (const std::string& e : ReaderRegistry::instance().extensions())
  {
    extensions << QString::fromStdString(e);
  }
  QString text;
  text += "Usage: parallax-gui [options] [FILE...]\n";
  text += "The Parallax desktop workbench: view and edit scenes and data files.\n\n";
  text += "Arguments:\n";
  constexpr int column = 24;
  constexpr int width = 100;
  const QString fileHelp = "A scene (*.parallax.json) to open, or data files (" +
                           extensions.join(" ") +
                           ") that become a new scene. Without FILE the bundled demo scene opens.";
  text += "  " + QString("FILE...").leftJustified(column - 2) + wrap(fileHelp, column, width) +
          "\n\nOptions:\n";
  for (const OptionSpec& spec : optionTable())
  {
    QString synopsis = "  " + optionSynopsis(spec);
    if (synopsis.size() >= column)
    {
      text += synopsis + "\n" + QString(column, ' ');
    }
    else
    {
      text += synopsis.leftJustified(column);
    }
    text += wrap(spec.Help, column, width) + "\n";
  }
  text += "\nWithout an X display parallax-gui exits with status 2; render headless with\n"
          "`parallax render SCENE --output PNG` instead.\n";
  return text;
}

QString CommandLineOptions::versionText()
{
  return QString("parallax-gui %1").arg(QString::fromLatin1(parallax::version()));
}
} // namespace gui
} // namespace parallax
