#include "gl/display_lists.hpp"

namespace candela::gl {

GLuint DisplayLists::generate(GLsizei range) {
    if (range <= 0) return 0;
    return names_.reserve(static_cast<GLuint>(range)); // names only: lists_ gets none yet
}

void DisplayLists::remove(GLuint first, GLsizei range) {
    if (range <= 0) return;
    const auto count = static_cast<GLuint>(range);
    lists_.erase(lists_.lower_bound(first), lists_.upper_bound(last_name(first, count)));
    names_.release(first, count);
}

void DisplayLists::call(GLuint name) {
    if (replay_depth_ >= kMaxListNesting) return;
    const auto it = lists_.find(name);
    if (it == lists_.end()) return;
    const std::shared_ptr<const DisplayList> list = it->second; // survives glDeleteLists inside
    ++replay_depth_;
    for (const auto& command : *list) command();
    --replay_depth_;
}

} // namespace candela::gl
