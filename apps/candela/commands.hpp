#pragma once
// Each subcommand lives in its own cmd_*.cpp and registers itself on the root app here.

#include <CLI/CLI.hpp>

#include <string>

namespace candela::cli {

/// Exit status for bad input (unknown colour space, malformed value, unreadable file).
inline constexpr int kExitBadInput = 2;

/// Bad input found by a subcommand (not a usage error): main prints the message alone, without
/// CLI11's "Run with --help" hint, which would not help with a bad scene file.
struct BadInput : CLI::ValidationError {
    explicit BadInput(std::string message)
        : CLI::ValidationError("BadInput", std::move(message), CLI::ExitCodes::ValidationError) {}
};

/// Report bad input from inside a subcommand: main prints the message on stderr and turns it
/// into kExitBadInput. Nothing may have been written to stdout before.
[[noreturn]] inline void fail_bad_input(const std::string& message) {
    throw BadInput(message);
}

/// `candela color VALUE --from SPACE --to SPACE[,SPACE...] [--json]` (cmd_color.cpp).
void register_color(CLI::App& app);
/// `candela figure NAME -o FILE.png` (cmd_figure.cpp).
void register_figure(CLI::App& app);
/// `candela figures [-o DIR]`: every figure of the chapter (cmd_figures.cpp).
void register_figures(CLI::App& app);
/// `candela materials`: the materials tables and the heuristics checker (cmd_materials.cpp).
void register_materials(CLI::App& app);
/// `candela render [SCENE.json] [-o OUT.png]`: a scene through the pipeline (cmd_render.cpp).
void register_render(CLI::App& app);

} // namespace candela::cli
