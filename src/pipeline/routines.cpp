#include "routines.hpp"

#include "chain_span_kernel.hpp"
#include "fragment_pipeline.hpp"
#include "fragment_program.hpp"
#include "span_kernel.hpp"

#include <array>

namespace candela::pipeline {

namespace {

template <ShadeModel S, DepthMode D, CompareFunc F, bool Sum>
Routines make() {
    // Triangles by the SIMD span kernel (span_kernel.hpp); lines and points by quads.
    return {&raster_triangle_fast<S, D, F, Sum>, &raster_line, &raster_point,
            &process_quad<S, D, F, Sum>};
}

template <ShadeModel S, DepthMode D, bool Sum>
Routines by_func(CompareFunc f) {
    switch (f) {
    case CompareFunc::Never:
        return make<S, D, CompareFunc::Never, Sum>();
    case CompareFunc::Less:
        return make<S, D, CompareFunc::Less, Sum>();
    case CompareFunc::Equal:
        return make<S, D, CompareFunc::Equal, Sum>();
    case CompareFunc::LessEqual:
        return make<S, D, CompareFunc::LessEqual, Sum>();
    case CompareFunc::Greater:
        return make<S, D, CompareFunc::Greater, Sum>();
    case CompareFunc::NotEqual:
        return make<S, D, CompareFunc::NotEqual, Sum>();
    case CompareFunc::GreaterEqual:
        return make<S, D, CompareFunc::GreaterEqual, Sum>();
    case CompareFunc::Always:
        return make<S, D, CompareFunc::Always, Sum>();
    }
    return make<S, D, CompareFunc::Always, Sum>();
}

template <ShadeModel S, bool Sum>
Routines by_depth(const StateKey& key) {
    if (!key.depth_test) return make<S, DepthMode::Off, CompareFunc::Always, Sum>();
    const auto f = static_cast<CompareFunc>(key.depth_func);
    return key.depth_write ? by_func<S, DepthMode::TestAndWrite, Sum>(f)
                           : by_func<S, DepthMode::TestOnly, Sum>(f);
}

template <ShadeModel S>
Routines by_sum(const StateKey& key) {
    return key.color_sum ? by_depth<S, true>(key) : by_depth<S, false>(key);
}

} // namespace

Routines select_routines(const StateKey& key) {
    if (key.fragment_ops) // the general stage chain, built per draw (fragment_program.hpp)
        return {&raster_triangle_chain, &raster_line, &raster_point, &process_chain};
    switch (static_cast<ShadeModel>(key.shade)) {
    case ShadeModel::Flat:
        return by_sum<ShadeModel::Flat>(key);
    case ShadeModel::Smooth:
        return by_sum<ShadeModel::Smooth>(key);
    case ShadeModel::Phong:
        return by_depth<ShadeModel::Phong, true>(key);
    }
    return by_sum<ShadeModel::Smooth>(key);
}

} // namespace candela::pipeline
