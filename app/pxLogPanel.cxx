// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxLogPanel.h"

#include "pxReporter.h"

#include <QAction>
#include <QMenu>
#include <QPlainTextEdit>
#include <QScrollBar>
#include <QTime>
#include <QVBoxLayout>

namespace parallax
{
namespace gui
{
LogPanel::LogPanel(QWidget* parent)
  : QWidget(parent)
  , Text(new QPlainTextEdit(this))
{
  this->setObjectName("LogPanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(this->Text);
  this->Text->setReadOnly(true);
  this->Text->setAcceptDrops(false); // files dropped here open like anywhere else
  this->Text->setMaximumBlockCount(5000);
  this->Text->setLineWrapMode(QPlainTextEdit::WidgetWidth);
  this->Text->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(this->Text,
    &QWidget::customContextMenuRequested,
    this,
    [this](const QPoint& pos)
    {
      QMenu* menu = this->Text->createStandardContextMenu(pos);
      menu->addSeparator();
      menu->addAction(tr("Clear Log"), this, &LogPanel::clear);
      menu->exec(this->Text->viewport()->mapToGlobal(pos));
      delete menu;
    });
}

LogPanel::~LogPanel() = default;

QString LogPanel::plainText() const
{
  return this->Text->toPlainText();
}

void LogPanel::append(int severity, const QString& text)
{
  const auto s = static_cast<parallax::Severity>(severity);
  if (s == parallax::Severity::Debug)
  {
    return;
  }
  QString color;
  switch (s)
  {
    case parallax::Severity::Warning:
      color = "#b36b00";
      break;
    case parallax::Severity::Error:
      color = "#c0392b";
      break;
    default:
      break;
  }
  const QString stamp = QTime::currentTime().toString("HH:mm:ss");
  const QString label = QString::fromLatin1(parallax::severityName(s));
  QString html = QString("<span style=\"color:gray\">%1</span> ").arg(stamp);
  const QString body = (label + ": " + text).toHtmlEscaped().replace('\n', "<br>");
  html += color.isEmpty() ? body : QString("<span style=\"color:%1\">%2</span>").arg(color, body);
  QScrollBar* bar = this->Text->verticalScrollBar();
  const bool atEnd = bar->value() == bar->maximum();
  this->Text->appendHtml(html);
  if (atEnd)
  {
    bar->setValue(bar->maximum());
  }
}

void LogPanel::clear()
{
  this->Text->clear();
}
} // namespace gui
} // namespace parallax
