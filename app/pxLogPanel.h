// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxLogPanel_h
#define pxLogPanel_h

#include <QWidget>

class QPlainTextEdit;

namespace parallax
{
namespace gui
{
/**
 * The "Log" dock: messages of the GUI's Reporter, VTK's warnings and errors included (the
 * main window installs vtkPxOutputWindow with that reporter), time-stamped and coloured by
 * severity. Debug messages are not shown.
 */
class LogPanel : public QWidget
{
  Q_OBJECT

public:
  explicit LogPanel(QWidget* parent = nullptr);
  ~LogPanel() override;

  /** The text shown, one message per line (tests). */
  QString plainText() const;

public slots:
  /** severity is a parallax::Severity value. */
  void append(int severity, const QString& text);
  void clear();

private:
  QPlainTextEdit* Text;
};
} // namespace gui
} // namespace parallax

#endif
