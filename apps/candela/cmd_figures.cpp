// `candela figures [-o DIR] [--only NAME ...]`: regenerate the chapter's figures as PNGs.

#include "commands.hpp"
#include "progress.hpp"

#include "candela/chapter_figures.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace candela::cli {
namespace {

struct FiguresArgs {
    std::string dir = "figures";
    std::vector<std::string> only;
    bool quiet = false;
};

std::string names() {
    std::string out;
    for (const ChapterFigure& f : chapter_figures()) out += (out.empty() ? "" : ", ") + f.name;
    return out;
}

void run_figures(const FiguresArgs& args) {
    for (const std::string& name : args.only) {
        bool known = false;
        for (const ChapterFigure& f : chapter_figures()) known = known || f.name == name;
        if (!known) fail_bad_input("--only: unknown figure \"" + name + "\"; figures: " + names());
    }
    std::error_code ec;
    std::filesystem::create_directories(args.dir, ec);
    if (ec) fail_bad_input("-o " + args.dir + ": cannot create the folder: " + ec.message());
    int written = 0, missing = 0;
    for (const ChapterFigure& f : chapter_figures()) {
        if (!args.only.empty() &&
            std::find(args.only.begin(), args.only.end(), f.name) == args.only.end())
            continue;
        if (!f.draw) {
            ++missing;
            std::cerr << "candela figures: NOT PRODUCED: " << f.name << " (" << f.caption
                      << "): " << f.unavailable << "\n";
            continue;
        }
        const std::filesystem::path path = std::filesystem::path(args.dir) / f.file;
        try {
            write_png(path, f.draw());
        } catch (const std::exception& e) {
            fail_bad_input("figure " + f.name + ": " + e.what());
        }
        ++written;
        if (!args.quiet) std::cout << "wrote " << path.string() << ": " << f.caption << "\n";
    }
    if (!args.quiet || missing > 0)
        (missing > 0 ? std::cerr : std::cout)
            << written << " figure" << (written == 1 ? "" : "s") << " written to " << args.dir
            << (missing > 0 ? "; " + std::to_string(missing) + " NOT produced (see above)" : "")
            << "\n";
}

} // namespace

void register_figures(CLI::App& app) {
    auto args = std::make_shared<FiguresArgs>();
    CLI::App* cmd = app.add_subcommand(
        "figures", "Regenerate the chapter's figures as PNG files, each rendered from a scene");
    cmd->add_option("-o,--output", args->dir, "the folder to write into (created if needed)")
        ->type_name("DIR")
        ->capture_default_str();
    cmd->add_option("--only", args->only, "only these figures: " + names())->type_name("NAME");
    cmd->add_flag("-q,--quiet", args->quiet, "print nothing but problems");
    std::string footer = "Figures:\n";
    for (const ChapterFigure& f : chapter_figures())
        footer += "  " + f.name + std::string(18 - std::min<std::size_t>(17, f.name.size()), ' ') +
                  f.file + (f.draw ? "" : " (not produced yet)") + "\n";
    footer += "Figures that need what the renderer does not have yet are reported on stderr as NOT "
              "PRODUCED; the others are still written.\n";
    cmd->footer(footer);
    cmd->callback([args] { run_figures(*args); });
}

} // namespace candela::cli
