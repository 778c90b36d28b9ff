// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDisplayCheck.h"

#include <X11/Xlib.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace parallax
{
namespace gui
{
namespace
{
const char* const Headless =
  "Render headless instead: parallax render data/demo/demo.parallax.json --output demo.png";

Display* probe = nullptr;
}

bool DisplayCheck::available(std::string& message)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    message = std::string("parallax-gui: no display available (DISPLAY is not set). ") + Headless;
    return false;
  }
  if (!probe)
  {
    for (int attempt = 0; attempt < 5 && !probe; ++attempt)
    {
      if (attempt > 0)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
      probe = XOpenDisplay(nullptr);
    }
  }
  if (!probe)
  {
    message = std::string("parallax-gui: no display available (cannot connect to X display '") +
              display + "'). " + Headless;
    return false;
  }
  message.clear();
  return true;
}

void DisplayCheck::release()
{
  if (probe)
  {
    XCloseDisplay(probe);
    probe = nullptr;
  }
}

std::string DisplayCheck::forceXcbPlatform()
{
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  std::string note;
  if (platform && *platform && std::string(platform).rfind("xcb", 0) != 0)
  {
    note = std::string("parallax-gui: ignoring QT_QPA_PLATFORM=") + platform +
           " (the 3D view needs X11/GLX); using xcb";
  }
  if (!platform || !note.empty())
  {
    setenv("QT_QPA_PLATFORM", "xcb", 1);
  }
  return note;
}
} // namespace gui
} // namespace parallax
