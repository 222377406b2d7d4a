#pragma once
// A glBegin ... glEnd block compiled into a display list (spec 5.4), prepared once: when every
// command between the two is a vertex or a current-attribute call (glVertex, glColor,
// glSecondaryColor, glNormal, glTexCoord, glMultiTexCoord, glFogCoord, glIndex, glEdgeFlag), the
// vertices are built at compile time and glCallList draws them as one stream, instead of
// replaying each call. The replay does what the calls would: attributes the block never sets take
// their current values at replay, the ones it sets are current after it, COLOR_MATERIAL follows
// the last colour. A block that sets an attribute only after its first vertex (that vertex would
// take the value current at replay), replayed inside another Begin/End, or with a call that can
// raise an error, replays its calls one by one.

#include "gl/current_attributes.hpp"
#include "gl/immediate.hpp"

#include <GL/gl.h>

#include <functional>
#include <memory>
#include <vector>

namespace candela::gl {

class ListBlock {
  public:
    explicit ListBlock(PrimitiveType mode);

    // The block's commands, in order, with their arguments as the calls take them.
    void vertex(Vec4 p);
    void color(Vec4 c);
    void secondary_color(Vec4 c);
    void normal(Vec3 n);
    void tex_coord(long unit, Vec4 t); // unit index; outside 0..7 the call raises an error
    void fog_coord(float f);
    void index(float i);
    void edge_flag(bool flag);

    /// glEnd: the command that replays the block, given the block's recorded commands (glBegin
    /// to glEnd) for the cases that need them one by one.
    std::function<void()> finish(std::vector<std::function<void()>> commands);

  private:
    void set(unsigned attributes);

    PrimitiveType mode_;
    Immediate vertices_;
    CurrentAttributes current_; // the attributes the block sets, as they stand
    unsigned set_ = 0;          // what it has set so far
    unsigned before_first_ = 0; // what it had set before its first vertex
    bool has_vertex_ = false;
    bool preparable_ = true;
};

} // namespace candela::gl
