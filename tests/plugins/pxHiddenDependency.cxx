// SPDX-License-Identifier: GPL-3.0-or-later
// A library the bad_missing_library plugin needs but cannot find (and, built as
// not_a_plugin.so, a shared library without plugin metadata).
extern "C" int px_hidden_dependency_answer()
{
  return 42;
}
