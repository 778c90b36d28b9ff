// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCommandLine.h"

#include <iostream>

int main(int argc, char** argv)
{
  return parallax::CommandLine::run(argc, argv, std::cout, std::cerr);
}
