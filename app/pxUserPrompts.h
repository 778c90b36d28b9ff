// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxUserPrompts_h
#define pxUserPrompts_h

#include <QString>
#include <QStringList>

class QWidget;

namespace parallax
{
namespace gui
{
/**
 * The one place where the GUI shows error dialogs and asks questions.
 *
 * With PARALLAX_GUI_NONINTERACTIVE=1 in the environment (tests, CI) or after
 * setNonInteractive(true) (batch runs such as --screenshot) nothing modal is ever opened:
 * errors are written to stderr as "parallax-gui: error: TEXT" and recorded, and questions
 * get their non-destructive-to-the-run answer (unsaved changes are discarded), so a test can
 * never block on a dialog.
 */
class UserPrompts
{
public:
  enum class SaveChoice
  {
    Save,
    Discard,
    Cancel
  };

  static bool isNonInteractive();
  static void setNonInteractive(bool on);

  /** A critical message box (title, one-line text, optional details), or stderr. */
  static void showError(QWidget* parent,
    const QString& title,
    const QString& text,
    const QString& details = {});

  /** "Save changes to X?" with Save, Discard and Cancel; Discard when non-interactive. */
  static SaveChoice askToSave(QWidget* parent, const QString& documentName);

  /** All errors shown since the process started (or the last clear), oldest first. */
  static QStringList recordedErrors();
  static void clearRecordedErrors();

  UserPrompts() = delete;
};
} // namespace gui
} // namespace parallax

#endif
