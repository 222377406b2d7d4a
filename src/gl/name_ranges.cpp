#include "gl/name_ranges.hpp"

#include <iterator>
#include <limits>

namespace candela::gl {

namespace {
constexpr GLuint kLastName = std::numeric_limits<GLuint>::max();
} // namespace

GLuint last_name(GLuint first, GLuint count) {
    return kLastName - first < count - 1 ? kLastName : first + (count - 1);
}

GLuint NameRanges::reserve(GLuint count) {
    if (count == 0) return 0;
    GLuint candidate = 1; // 0 is never a list name
    for (const auto& [first, last] : ranges_) {
        if (first > candidate && first - candidate >= count) break;
        if (last == kLastName) return 0;
        if (last >= candidate) candidate = last + 1;
    }
    if (kLastName - candidate < count - 1) return 0;
    insert(candidate, candidate + (count - 1));
    return candidate;
}

void NameRanges::add(GLuint name) {
    if (name != 0 && !contains(name)) insert(name, name);
}

void NameRanges::release(GLuint first, GLuint count) {
    if (count == 0) return;
    const GLuint last = last_name(first, count);
    auto it = ranges_.upper_bound(first);
    if (it != ranges_.begin() && std::prev(it)->second >= first) --it;
    while (it != ranges_.end() && it->first <= last) {
        const GLuint a = it->first, b = it->second;
        it = ranges_.erase(it);
        if (a < first) ranges_.emplace(a, first - 1);
        if (b > last) ranges_.emplace(last + 1, b);
    }
}

bool NameRanges::contains(GLuint name) const {
    auto it = ranges_.upper_bound(name);
    return it != ranges_.begin() && std::prev(it)->second >= name;
}

void NameRanges::insert(GLuint first, GLuint last) {
    auto next = ranges_.upper_bound(first);
    if (next != ranges_.begin()) {
        auto prev = std::prev(next);
        if (prev->second != kLastName && prev->second + 1 == first) {
            first = prev->first;
            ranges_.erase(prev);
        }
    }
    if (next != ranges_.end() && last != kLastName && next->first == last + 1) {
        last = next->second;
        ranges_.erase(next);
    }
    ranges_[first] = last;
}

} // namespace candela::gl
