// `valsalva translate IN.cdb -o OUT.k`: ANSYS archives to keyword decks (parser/cdb).
#include "app/commands.hpp"
#include "app/data_dir.hpp"
#include "parser/cdb/command.hpp"

namespace valsalva::app {

void add_translate_command(CLI::App& app, Commands& cmds) {
  static cdb::TranslateOptions opt;
  static std::string part_by = "mat";
  static double thickness = 0;
  auto* sub = app.add_subcommand("translate", "translate an ANSYS archive (CDWRITE .cdb) into a keyword deck");
  sub->add_option("input", opt.input, "ANSYS archive (.cdb)")->required();
  sub->add_option("-o,--output", opt.output, "keyword deck to write (.k)")->required();
  sub->add_option("--part-by", part_by, "one part per element type, material, real constant set or component")
      ->check(CLI::IsMember({"type", "mat", "real", "component"}));
  auto* t = sub->add_option("--shell-thickness", thickness, "thickness of shells the archive gives none");
  sub->add_option("--segments", opt.segments, "element component whose outer faces become a *SET_SEGMENT");
  cmds.push_back({sub, [t] {
                    opt.input = bundled_input(opt.input);
                    opt.part_by = *cdb::parse_part_by(part_by);
                    if (t->count()) opt.shell_thickness = thickness;
                    return cdb::translate_main(opt);
                  }});
}

}  // namespace valsalva::app
