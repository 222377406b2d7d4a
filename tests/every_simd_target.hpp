#pragma once
// Runs a check once per Highway target the build compiled and this CPU supports (AVX-512, AVX2,
// SSE4, ..., and the portable fallback), with dispatch restricted to that target, so every
// compiled SIMD path is compared and not only the best one here. Returns the targets' names.

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <string>
#include <vector>

namespace candela::test {

template <typename Check>
std::vector<std::string> on_every_simd_target(Check&& check) {
    std::vector<std::string> tried;
    for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        hwy::GetChosenTarget().DeInit();
        tried.emplace_back(hwy::TargetName(target));
        SCOPED_TRACE(tried.back());
        check();
    }
    hwy::SetSupportedTargetsForTest(0);
    hwy::GetChosenTarget().DeInit();
    return tried;
}

/// The targets' names, space-separated (for RecordProperty).
inline std::string target_names(const std::vector<std::string>& tried) {
    std::string names;
    for (const auto& t : tried) names += t + " ";
    return names;
}

} // namespace candela::test
