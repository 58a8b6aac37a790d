// `valsalva script FILE.lua [args...]`: runs a study script with the embedded Lua API; everything after
// FILE reaches the script untouched (its own --help included).
#include <cstdio>

#include "app/commands.hpp"
#include "app/data_dir.hpp"
#include "app/lua_api.hpp"
#include "app/run_support.hpp"

namespace valsalva::app {

void add_script_command(CLI::App& app, Commands& cmds) {
  auto* sub = app.add_subcommand("script", "run a Lua study script (docs/lua.md): valsalva script FILE.lua [ARGS...]");
  // No declared positional: with prefix_command the first positional (FILE) and everything after it,
  // options included, land in remaining() so the script can parse them itself.
  sub->prefix_command();
  sub->footer(
      "FILE.lua [ARGS...]: the script (a shipped one also by name: c1_search.lua) and its arguments\n"
      "(passed untouched; `valsalva script FILE.lua --help` "
      "shows the script's own help). Exit status: the script's, 2 on a Lua error.");
  cmds.push_back({sub, [sub] {
                    std::vector<std::string> rest = sub->remaining();
                    if (rest.empty()) {
                      std::fprintf(stderr, "valsalva script: missing FILE.lua\nusage: valsalva script FILE.lua [ARGS...]\n");
                      return 1;
                    }
                    const std::string path = bundled_input(rest.front(), "scripts");  // `script c1_search.lua`
                    rest.erase(rest.begin());
                    lua::HostOptions opt;
                    // As `valsalva run` does: the solver plus the observers the deck asks for (valve measures).
                    opt.runner = [](const deck::Deck& d, const solver::RunOptions& o) { return run_with_observers(d, o); };
                    return lua::run_script(path, rest, opt);
                  }});
}

}  // namespace valsalva::app
