// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCommandLine_h
#define pxCommandLine_h

#include <iosfwd>
#include <string>
#include <vector>

namespace parallax
{
/**
 * The `parallax` command line: subcommands view, render, info, formats. run() returns the
 * process exit status: 0 success, 1 a failure while working, 2 bad usage or unreadable
 * input (one line on stderr).
 */
class CommandLine
{
public:
  static int run(int argc, char** argv, std::ostream& out, std::ostream& err);
};
} // namespace parallax

#endif
