// SPDX-License-Identifier: GPL-3.0-or-later
// The software pipeline's filters in the CLI's registry: "vertex-normals" (OpenMesh), for
// `parallax apply`, `parallax filters` and scene files.
#include "pxCliCommand.h"
#include "pxFilterRegistry.h"
#include "pxVertexNormals.h"

namespace
{
const bool registered = parallax::registerCliStartup(
  [] { parallax::VertexNormals::registerFilter(parallax::FilterRegistry::instance()); });
}
