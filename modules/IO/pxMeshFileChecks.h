// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMeshFileChecks_h
#define pxMeshFileChecks_h

#include "ParallaxIOModule.h"

#include <string>

namespace parallax
{
/**
 * Checks run before VTK's and OpenMesh's mesh readers, which read a truncated file without an
 * error and return part of it (or garbage). Each returns "" or the problem.
 */
/**
 * STL: an ASCII file starts with "solid" and has a "facet"; a binary file needs its 84-byte
 * header and the 50 bytes per triangle its triangle count announces (extra bytes at the end,
 * which some exporters write, are allowed).
 */
PARALLAXIO_EXPORT std::string checkStlFile(const std::string& path);

/**
 * ASCII OFF (OFF, COFF, NOFF, CNOFF, STOFF, 4OFF headers; comments with #): the header's
 * vertex and face counts must be followed by at least that many vertex and face lines, and
 * every face line must list as many indices as it announces, each below the vertex count.
 * Binary OFF and OpenMesh's .om are left to OpenMesh.
 */
PARALLAXIO_EXPORT std::string checkOffFile(const std::string& path);
} // namespace parallax

#endif
