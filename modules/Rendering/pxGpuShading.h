// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxGpuShading_h
#define pxGpuShading_h

#include "ParallaxRenderingModule.h"

#include "pxShadingModel.h"

class vtkActor;

namespace parallax
{
/*
 * The lecture's shading models (III.2, ShadingModel in Core) on the GPU path.
 *
 * VTK 9.1's "Gouraud" lights every fragment (it is Phong shading); this class adds the real
 * models by shader replacements on the actor's vtkShaderProperty:
 * - Flat: one normal per polygon (VTK_FLAT: facet normals from derivatives).
 * - Gouraud: the Phong reflection model evaluated per vertex, in the vertex shader, with the
 *   renderer's lights; the fragment shader only interpolates the intensities (so a highlight
 *   inside a large polygon is missed, as the seed says).
 * - Phong: normals interpolated, lighting per fragment (VTK's own path).
 * - Hybrid (III.2.3): normals interpolated only at every second pixel of a row; the pixel in
 *   between gets the mean of the intensities of its two neighbours (their normals from the
 *   screen-space derivative of the interpolated normal). On a GPU this saves nothing (a
 *   fragment shader cannot reuse its neighbour's result), it reproduces the look.
 * Lighting follows VTK's model (ambient + diffuse + specular with R.V, the renderer's
 * directional lights, two-sided), so the models differ only in where it is evaluated.
 * Objects drawn with edges, as wireframe or as points keep the per-pixel path for Gouraud and
 * hybrid (VTK uses other shader variants for those).
 */

/** Configure actor for model (replaces earlier shading replacements; others are kept). */
PARALLAXRENDERING_EXPORT void applyShadingModel(vtkActor* actor, ShadingModel model);
} // namespace parallax

#endif
