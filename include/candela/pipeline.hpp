#pragma once
// The Renderer: draws vertex streams of any primitive type with an immutable RenderState into a
// Framebuffer (shared/DESIGN.md "One draw, end to end"). A Renderer owns its worker threads and
// scratch memory; it holds no other state, so the same draws give the same image whatever the
// thread count.

#include "candela/feedback.hpp"
#include "candela/framebuffer.hpp"
#include "candela/pixel_rect.hpp"
#include "candela/render_state.hpp"
#include "candela/vertex_stream.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>

namespace candela {

/// Raised for an invalid draw: bad state values, an index out of range, a bad attribute size.
struct DrawError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

struct RendererOptions {
    /// Worker threads including the calling thread; 0 reads CANDELA_THREADS (default 1).
    int threads = 0;
    /// Blend RGBA8 targets in exact 8-bit integer arithmetic (fragment_fixed.hpp) when dithering
    /// is off; false keeps the float reference path (docs/fragment-ops.md: the two differ by at
    /// most 1 LSB, at ties and from the source colour's quantization).
    bool fixed_point_blend = true;
    // Progress of long draws (candela render's progress bar).
    /// Called on the drawing thread after each row of screen tiles of each rasterization pass
    /// of draw() (a draw flushes its set-up primitives in one or more passes), with (rows done
    /// in this pass, rows). When set, the tiles of one row are drawn in parallel and the rows one
    /// after another; the image is the same either way.
    std::function<void(int rows_done, int rows)> on_tile_row = {};
};

class Renderer {
  public:
    explicit Renderer(RendererOptions options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    int thread_count() const;
    /// Runs job(i) for every i in [0, count) on the renderer's threads (the calling one
    /// included), returning when all are done; for work outside a draw that splits into
    /// independent items (mipmap levels by bands of rows). A job's exception is rethrown.
    void parallel_for(std::size_t count, const std::function<void(std::size_t)>& job);
    /// ARB_occlusion_query: how many fragments of the draws made with state.count_samples
    /// passed the depth and stencil tests (draw and draw_pixels), since the renderer was made.
    /// Counted per tile and summed, so it does not depend on the thread count.
    std::uint64_t samples_passed() const;

    /// Draw `stream` as `type` primitives. Throws DrawError (and draws nothing) on invalid input.
    void draw(const RenderState& state, PrimitiveType type, const VertexStream& stream,
              Framebuffer& target);

    /// Feedback and selection (feedback.hpp): runs `stream` through the vertex stage, assembly,
    /// clipping and culling as draw() would for a `width` x `height` drawable, and appends the
    /// surviving primitives to `out` instead of rasterizing. Throws DrawError like draw().
    void feedback(const RenderState& state, PrimitiveType type, const VertexStream& stream,
                  int width, int height, FeedbackOutput& out);
    // Pixel rectangles (candela/pixel_rect.hpp: glBitmap, glDrawPixels, glCopyPixels).
    /// Runs the rectangle's fragments through the fragment pipeline of `state`. Throws
    /// DrawError (and draws nothing) on invalid input.
    void draw_pixels(const RenderState& state, const PixelRectangle& rect, Framebuffer& target);
    /// Writes stencil indices (scissor and the front stencil write mask only).
    void draw_stencil_pixels(const RenderState& state, const StencilRectangle& rect,
                             Framebuffer& target);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The thread count a Renderer created with threads = 0 uses: CANDELA_THREADS if it is a number
/// in 1..64, else 1. Throws DrawError for a value that is set but not such a number.
int threads_from_environment();

} // namespace candela
