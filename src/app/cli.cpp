#include <CLI/CLI.hpp>
#include <ostream>

#include "app/cli_options.h"
#include "app/commands.h"

namespace adam::app {

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"Adam: co-evolve the body and brain of modular hinge robots, simulate them, and show the results."};
  app.name("adam");
  app.set_version_flag("--version", std::string("adam ") + ADAM_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'adam COMMAND --help' for the options of one command.");

  CheckOptions check;
  auto* check_cmd = app.add_subcommand("check", "Parse and validate robot scripts; print a summary of each robot");
  check_cmd->add_option("files", check.files, "Robot scripts (.adam)")->required();

  FmtOptions fmt;
  auto* fmt_cmd = app.add_subcommand("fmt", "Print a robot script in canonical form");
  fmt_cmd->add_option("file", fmt.file, "Robot script (.adam)")->required();
  auto* in_place = fmt_cmd->add_flag("-i,--in-place", fmt.in_place, "Rewrite the file instead of printing it");
  fmt_cmd->add_flag("--check", fmt.check, "Only check: exit 1 if the file is not in canonical form")->excludes(in_place);

  RenderOptions render;
  auto* render_cmd = app.add_subcommand("render", "Draw a robot at rest into a PNG picture");
  add_render_options(*render_cmd, render);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? kExitOk : kExitUsage;
  }
  if (check_cmd->parsed()) return run_check(check, out, err);
  if (fmt_cmd->parsed()) return run_fmt(fmt, out, err);
  if (render_cmd->parsed()) return run_render(render, out, err);
  return kExitUsage;
}

}  // namespace adam::app
