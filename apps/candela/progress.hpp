#pragma once
// A progress bar on stderr for long renders: shown only when stderr is a terminal and the work
// has taken more than a second, redrawn at most ten times a second, erased when done.

#include <chrono>
#include <cstddef>
#include <string>

namespace candela::cli {

class ProgressBar {
  public:
    /// `label` names the work ("rendering"); `enabled` false never draws (--quiet).
    ProgressBar(std::string label, bool enabled);
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    /// `detail` is shown after the bar ("pass 3/16").
    void update(std::size_t done, std::size_t total, const std::string& detail = {});
    /// Erases the bar (if drawn).
    void finish();

  private:
    std::string label_;
    bool enabled_, drawn_ = false;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

} // namespace candela::cli
