#pragma once
// HOOK for feedback and selection (spec 5.2, 5.3), to be wired by the feedback helper: glBitmap,
// glDrawPixels and glCopyPixels call this with GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN or
// GL_COPY_PIXEL_TOKEN once they know the raster position is valid. In FEEDBACK mode it should
// write the token and the current raster position vertex; in SELECT mode record a hit; in both
// return true so that nothing is drawn (glBitmap still moves the raster position). Today there is
// only RENDER mode: it does nothing and returns false.

#include <GL/gl.h>

namespace candela::gl {

class Context;

inline bool raster_feedback_token(Context& /*ctx*/, GLenum /*token*/) {
    return false; // HOOK: no feedback / selection yet; RENDER mode draws
}

} // namespace candela::gl
