// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxRenderView.h"

namespace parallax
{
namespace gui
{
RenderView::~RenderView() = default;
} // namespace gui
} // namespace parallax
