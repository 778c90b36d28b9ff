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
 * Lighting follows VTK's model (ambient + diffuse + specular, the renderer's lights at
 * infinity and point lights, two-sided), so the models differ only in where it is evaluated.
 * The highlight is Phong's (R.V)^n, VTK's own term, or with halfVector Blinn's (N.H)^n,
 * H = normalize(L + V) (seed III.1), for every model: flat and Phong then replace VTK's
 * lighting code too. ka, kd, ks, n and the colours are the actor's vtkProperty
 * (Ambient, Diffuse, Specular, SpecularPower; AmbientColor, DiffuseColor, SpecularColor).
 * Objects drawn with edges, as wireframe or as points keep the per-pixel path for Gouraud and
 * hybrid, and VTK's R.V (VTK uses other shader variants for those).
 */

/**
 * Configure actor for model and highlight term (replaces earlier shading replacements; others
 * are kept). halfVector: N.H (Blinn) instead of R.V (Phong).
 */
PARALLAXRENDERING_EXPORT void applyShadingModel(vtkActor* actor,
  ShadingModel model,
  bool halfVector = false);
} // namespace parallax

#endif
