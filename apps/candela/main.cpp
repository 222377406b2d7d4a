#include "candela/version.hpp"
#include "commands.hpp"

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"candela: exact software rendering of the OpenGL fixed-function colour, shading "
                 "and lighting pipeline"};
    app.set_version_flag("--version", candela::version_string());
    app.require_subcommand(1);
    app.failure_message([](const CLI::App* a, const CLI::Error& e) {
        if (e.get_name() == "BadInput") return std::string(e.what()) + "\n";
        return CLI::FailureMessage::simple(a, e);
    });
    candela::cli::register_color(app);
    candela::cli::register_figure(app);
    candela::cli::register_figures(app);
    candela::cli::register_materials(app);
    candela::cli::register_render(app);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        // CLI11 reports usage errors as 106/109...; the project promises 2 for bad input.
        return code == 0 ? 0 : candela::cli::kExitBadInput;
    }
    return 0;
}
