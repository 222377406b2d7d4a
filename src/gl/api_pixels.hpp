#pragma once
// The pixel-rectangle queries for glGet (api_query.cpp asks these after its own).

#include "gl/conversions.hpp"

#include <GL/gl.h>

namespace candela::gl {

class Context;

/// glGet of the raster position, pixel transfer, zoom, pixel map sizes, draw / read buffer;
/// false for any other name.
bool query_pixels(Context& ctx, GLenum pname, const Out& out);

} // namespace candela::gl
