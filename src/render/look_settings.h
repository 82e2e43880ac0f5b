#pragma once
// The looks (view/look.h) as renderer settings: shaded, paper (rims outlined, a distinct
// inside) and flat2d (the projected paper cut of the paper's Fig. 11).
#include "render/gpu_mesh.h"
#include "render/mesh_renderer.h"
#include "view/look.h"

namespace jz::render {

/// Shading, outline and background colour of look, for a frame of heightPx rows (the outline
/// width grows with the frame: 2 px at 720 rows). The background image is not loaded here:
/// set RenderOptions::backgroundImage from look.background (cli does, with io::readPng).
RenderOptions renderOptionsFor(const Look& look, int heightPx = 720);

/// Upload settings of look (its crease angle; rim edges only when outlined).
UploadOptions uploadOptionsFor(const Look& look);

}  // namespace jz::render
