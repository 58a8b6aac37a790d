// The command-line interface (CLI11): the list of subcommands and their exit codes
// (0 ok, 1 usage, 2 input error, 3 numerical failure).
#include "app/cli.hpp"

#include <cstdio>
#include <iostream>

#include <fmt/format.h>

#include "app/check.hpp"
#include "app/commands.hpp"
#include "app/run_support.hpp"
#include "parser/reader.hpp"
#include "solver/model.hpp"
#include "solver/solver.hpp"
#include "version.hpp"

namespace valsalva::app {

namespace {

int cmd_check(const std::string& path, bool json) {
  deck::Diagnostics diag;
  diag.set_echo(true);
  deck::Deck d = deck::read_deck(path, diag);
  int errors = diag.error_count(), warnings = diag.warning_count();
  bool numerical = false;
  if (diag.ok()) {
    // The model `run` would build (ranges, unsupported combinations, model errors), not built twice
    // by different rules: what check passes, run accepts up to cycle 1.
    // A valid deck or fragment asking for what run does not solve only gets a warning (check reads
    // any deck, include files too).
    std::vector<std::string> model_warnings;
    std::string error;
    auto kind = solver::ModelError::Kind::Input;
    const auto model = solver::try_build_model(d, model_warnings, error, &kind);
    if (!model) {
      if (kind != solver::ModelError::Kind::Input)
        model_warnings.push_back("valsalva run would refuse this deck: " + error);
      else
        std::fprintf(stderr, "%s\n", error.c_str());
      errors += kind == solver::ModelError::Kind::Input ? 1 : 0;
    } else if (solver::Solver s(*model, 1); !s.initialize()) {
      // What run refuses at t = 0 (exit 3 there too): an initial time step of 0 or one that could
      // never reach the end time, an element inverted from the start.
      std::fprintf(stderr, "error: %s\n", s.failure().message.c_str());
      numerical = true;
    }
    for (const auto& w : model_warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    warnings += static_cast<int>(model_warnings.size());
  }
  if (json) std::cout << deck_summary_json(d, errors, warnings) << std::endl;
  if (errors || numerical) {
    std::fprintf(stderr, "%s: %d error(s), %d warning(s)\n", path.c_str(), errors + (numerical ? 1 : 0), warnings);
    return errors ? 2 : 3;
  }
  if (!json) std::cout << deck_summary_text(d, warnings);
  return 0;
}

}  // namespace

void add_check_commands(CLI::App& app, Commands& cmds) {
  static std::string deck_path;
  static bool json = false;
  auto* check = app.add_subcommand("check", "read a deck, resolve every reference, print a summary");
  check->add_option("deck", deck_path, "keyword deck (.k)")->required();
  check->add_flag("--json", json, "print one JSON object to stdout");
  cmds.push_back({check, [] { return cmd_check(deck_path, json); }});

  static bool markdown = false, brief = false;
  auto* keywords = app.add_subcommand("keywords", "list the supported keywords and their fields");
  keywords->add_flag("--markdown", markdown, "one Markdown table row per keyword (the README's list)");
  keywords->add_flag("--brief", brief, "names and summaries only");
  cmds.push_back({keywords, [] {
                    print_keywords(std::cout, markdown, !brief);
                    return 0;
                  }});
}

int run_cli(int argc, char** argv) {
  CLI::App app{"Valsalva: LS-DYNA-style keyword decks and an explicit solver for heart-valve biomechanics"};
  app.set_version_flag("--version", std::string("valsalva ") + VALSALVA_VERSION);
  app.require_subcommand(1);
  Commands cmds;
  add_check_commands(app, cmds);
  add_run_command(app, cmds);
  add_d3plot_commands(app, cmds);
  add_translate_command(app, cmds);
  add_script_command(app, cmds);
  add_valve_commands(app, cmds);
  // LS-DYNA's "i=deck.k ncpu=2" becomes "run deck.k --ncpu 2".
  std::vector<std::string> args = translate_lsdyna_args(argc, argv);
  std::vector<char*> av;
  for (auto& a : args) av.push_back(a.data());
  try {
    app.parse(static_cast<int>(av.size()), av.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  for (const auto& c : cmds)
    if (c.sub->parsed()) return c.run();
  return 1;
}

}  // namespace valsalva::app
