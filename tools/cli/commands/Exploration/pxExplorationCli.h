// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxExplorationCli_h
#define pxExplorationCli_h

namespace parallax
{
/**
 * `parallax render --range-over-time`: colour by --color-by with the array's range over every
 * time step of each (time-varying) file. The flag is added to the render subcommand by the
 * measure command's setup (render itself belongs to the core CLI) and read by the render
 * extension in pxExplorationStartup.cxx.
 */
bool& renderRangeOverTime();
} // namespace parallax

#endif
