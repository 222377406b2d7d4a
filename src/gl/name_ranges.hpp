#pragma once
// The display-list names in use, kept as disjoint ranges rather than one entry a name, so that
// glGenLists and glDeleteLists cost the same for a range of 2^31 names as for one (issue 16).

#include <GL/gl.h>

#include <map>

namespace candela::gl {

/// The last of the names first .. first + count - 1 (count > 0), or the largest name if they run
/// past it.
GLuint last_name(GLuint first, GLuint count);

class NameRanges {
  public:
    /// Marks the lowest `count` consecutive unused names (from 1) used and returns the first;
    /// 0 when count is 0 or no such run of names is left.
    GLuint reserve(GLuint count);
    /// Marks one name used (glNewList of a name glGenLists did not give).
    void add(GLuint name);
    /// Marks names first .. first + count - 1 (those that exist) unused again.
    void release(GLuint first, GLuint count);
    bool contains(GLuint name) const;

  private:
    void insert(GLuint first, GLuint last); // merges with the ranges it touches
    std::map<GLuint, GLuint> ranges_;       // first -> last (inclusive), disjoint
};

} // namespace candela::gl
