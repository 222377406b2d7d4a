#include "gl/display_lists.hpp"

#include "gl/list_block.hpp"

#include <iterator>

namespace candela::gl {

DisplayLists::DisplayLists() = default;
DisplayLists::~DisplayLists() = default;

void DisplayLists::begin(GLuint name, GLenum mode) {
    compiling_ = name;
    mode_ = mode;
    pending_ = std::make_shared<DisplayList>();
    block_.reset();
}

void DisplayLists::record(std::function<void()> command) {
    block_.reset(); // not a block's command: the block replays call by call
    pending_->push_back(std::move(command));
}

void DisplayLists::record_in_block(std::function<void()> command,
                                   const std::function<void(ListBlock&)>& feed) {
    pending_->push_back(std::move(command));
    if (block_) feed(*block_);
}

void DisplayLists::open_block(PrimitiveType mode) {
    block_ = std::make_unique<ListBlock>(mode);
    block_start_ = pending_->size() - 1;
}

void DisplayLists::close_block() {
    if (!block_) return;
    const auto first = pending_->begin() + static_cast<std::ptrdiff_t>(block_start_);
    DisplayList commands(std::make_move_iterator(first), std::make_move_iterator(pending_->end()));
    pending_->erase(first, pending_->end());
    pending_->push_back(block_->finish(std::move(commands)));
    block_.reset();
}

void DisplayLists::end() {
    block_.reset(); // a glBegin without its glEnd in this list: recorded call by call
    lists_[compiling_] = std::move(pending_);
    names_.add(compiling_);
    compiling_ = 0;
}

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
