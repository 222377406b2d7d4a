#pragma once
// The chapter's figures as PNG images, each drawn from a scene in code through render_scene (the
// gamma ramps through figure_gamma), several renders composed side by side on a white page.
// `candela figures` writes them all.

#include "candela/image_io.hpp"

#include <functional>
#include <string>
#include <vector>

namespace candela {

struct ChapterFigure {
    std::string name;    ///< short name ("spotlight")
    std::string file;    ///< PNG file name ("figure-3.8-spotlight.png")
    std::string caption; ///< what it shows, panel by panel
    /// Empty when the figure can be drawn; otherwise why not (then `draw` is empty).
    std::string unavailable;
    std::function<Image()> draw; ///< 8-bit RGB, sRGB-encoded
};

/// Every figure of the chapter, in chapter order (3.1 / 3.2 .. 3.9, table 3.1, the shading
/// models, the bit-depth ramp, colour-index fog).
const std::vector<ChapterFigure>& chapter_figures();

/// Panels (8-bit RGB or RGBA, any sizes) in a grid of `columns`, `gap` pixels of white around and
/// between them; cells are as large as the largest panel, panels centred in them.
Image compose_panels(const std::vector<Image>& panels, int columns, int gap = 16);

} // namespace candela
