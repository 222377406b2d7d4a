// `candela figure NAME -o FILE.png`: draw one of the chapter's figures.

#include "commands.hpp"

#include "candela/figures.hpp"
#include "candela/image_io.hpp"

#include <array>
#include <functional>
#include <iostream>
#include <memory>

namespace candela::cli {
namespace {

struct FigureArgs {
    std::string name, output;
    GammaFigureOptions gamma;
};

struct FigureEntry {
    const char* name;
    const char* what;
    std::function<Image(const FigureArgs&)> draw;
};

const std::array<FigureEntry, 1>& figures() {
    static const std::array<FigureEntry, 1> table{{
        {"gamma",
         "figures 3.1 and 3.2: an intensity ramp on a gamma-2.5 display, uncorrected and "
         "corrected through a lookup table",
         [](const FigureArgs& a) { return figure_gamma(a.gamma); }},
    }};
    return table;
}

std::string figure_names() {
    std::string names;
    for (const auto& f : figures()) {
        if (!names.empty()) names += ", ";
        names += f.name;
    }
    return names;
}

void run_figure(const FigureArgs& args) {
    const FigureEntry* entry = nullptr;
    for (const auto& f : figures())
        if (args.name == f.name) entry = &f;
    if (!entry)
        fail_bad_input("unknown figure \"" + args.name + "\"; known figures: " + figure_names());
    try {
        const Image image = entry->draw(args);
        write_png(args.output, image);
    } catch (const std::invalid_argument& e) {
        fail_bad_input(std::string("figure ") + entry->name + ": " + e.what());
    } catch (const ImageError& e) {
        fail_bad_input(std::string("figure ") + entry->name + ": " + e.what());
    }
    std::cout << "wrote " << args.output << " (" << entry->what << ")\n";
}

} // namespace

void register_figure(CLI::App& app) {
    auto args = std::make_shared<FigureArgs>();
    CLI::App* cmd = app.add_subcommand(
        "figure", "Draw one figure with its own options (gamma); `figures` draws them all");
    cmd->add_option("NAME", args->name, "the figure: " + figure_names())->required();
    cmd->add_option("-o,--output", args->output, "the PNG file to write")->required();
    cmd->add_option("--gamma", args->gamma.display_gamma,
                    "display gamma of the modelled screen (figure gamma)")
        ->capture_default_str();
    cmd->add_option("--width", args->gamma.width, "image width in pixels (figure gamma)")
        ->capture_default_str();
    cmd->callback([args] { run_figure(*args); });
}

} // namespace candela::cli
