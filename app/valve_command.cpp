// `valsalva valve deck --case NAME [-o FILE] ...`: writes the one-third aortic valve deck of a
// thesis case (valve/deck_builder); `valsalva valve cases` lists the cases.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/data_dir.hpp"
#include "parser/writer.hpp"
#include "valve/deck_builder.hpp"

namespace valsalva::app {
namespace {

namespace fs = std::filesystem;

struct DeckArgs {
  std::string case_name, output, waveforms, symmetry = "motion";
  long long density = 0;
  double thickness = 0, c1 = 0, rho = 0, coaptation_offset = -1, dt2ms = -1, damping = 100, tssfac = 0.8, tend = 0;
  bool shells = false;
  int elform = 1, leaflet_elform = 2;
};

/// The case's waveform include: --waveforms, else a waveforms/ folder next to the deck, else the
/// bundled decks/valve/waveforms (app/data_dir.hpp).
fs::path find_waveforms(const DeckArgs& a, const fs::path& out_dir, const std::string& file) {
  if (!a.waveforms.empty()) return fs::path(a.waveforms) / file;
  std::vector<fs::path> places = {out_dir / "waveforms"};
  if (const fs::path data = data_dir(); !data.empty()) places.push_back(data / "decks" / "valve" / "waveforms");
  std::error_code ec;
  for (const auto& p : places)
    if (fs::exists(p / file, ec)) return p / file;
  return {};
}

int write_deck(const DeckArgs& a, const std::string& command) {
  try {
    valve::DeckOptions o = valve::case_options(valve::valve_case(a.case_name), a.shells);
    if (a.thickness > 0) o.valve_case.thickness = o.geometry.dims.leaflet_thickness = a.thickness;
    if (a.c1 > 0) o.valve_case.c1 = a.c1;
    if (a.rho > 0) o.valve_case.density = a.rho * 1e-12;  // kg/m^3 -> t/mm^3
    if (a.coaptation_offset >= 0) o.geometry.dims.coaptation_offset = a.coaptation_offset;
    o.geometry.mesh = valve::resolution_for(a.density > 0 ? a.density : (a.shells ? 1300 : 6000), a.shells);
    o.elform = a.elform;
    o.leaflet_elform = a.leaflet_elform;
    if (a.dt2ms >= 0) o.dt2ms = a.dt2ms;
    o.damping = a.damping;
    o.tssfac = a.tssfac;
    if (a.tend > 0) o.end_time = a.tend;
    o.symmetry_motion = a.symmetry == "motion";
    o.command = command;
    const fs::path out = a.output.empty() ? fs::path(a.case_name + ".k") : fs::path(a.output);
    const fs::path out_dir = fs::absolute(out).parent_path();
    const std::string file = a.case_name + "_curves.k";
    const fs::path wf = find_waveforms(a, out_dir, file);
    if (wf.empty()) {
      const fs::path data = data_dir();
      std::fprintf(stderr,
                   "error: cannot find the pressure curves %s (looked in waveforms/ next to the deck and in %s); "
                   "give --waveforms DIR\n",
                   file.c_str(),
                   data.empty() ? "no bundled data: none installed" : (data / "decks/valve/waveforms").c_str());
      return 2;
    }
    std::error_code ec;
    // Relative to the deck, unless the two share nothing but the root (the installed curves).
    const fs::path rel = fs::absolute(wf).lexically_normal().lexically_relative(out_dir.lexically_normal());
    const fs::path below_root = out_dir.lexically_normal().relative_path();  // one object: begin/end pair
    const auto depth = std::distance(below_root.begin(), below_root.end());
    const bool via_root = std::count(rel.begin(), rel.end(), fs::path("..")) >= depth;
    o.waveform_include = (rel.empty() || via_root ? fs::absolute(wf).lexically_normal() : rel).generic_string();

    const valve::ValveMesh mesh = valve::build_valve_mesh(o.geometry);
    const deck::Deck d = valve::build_valve_deck(o, mesh);
    deck::WriteOptions wo;
    wo.header_comment = valve::deck_header(o, mesh);
    if (!out_dir.empty()) fs::create_directories(out_dir, ec);
    deck::write_deck_file(d, out.string(), wo);
    long long counts[5] = {0, 0, 0, 0, 0};
    for (int p : mesh.part) ++counts[p];
    std::printf("wrote %s: %zu %s (LVOT %lld, sinus %lld, aorta %lld, leaflet %lld), %zu nodes; curves %s\n",
                out.string().c_str(), mesh.elements.size(), mesh.shells ? "shells" : "hexahedra", counts[1], counts[2],
                counts[3], counts[4], mesh.nodes.size(), o.waveform_include.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

}  // namespace

void add_valve_commands(CLI::App& app, Commands& cmds) {
  auto* valve = app.add_subcommand("valve", "the one-third aortic valve model of the thesis (chapter 4)");
  valve->require_subcommand(1);

  static DeckArgs a;
  static std::string command;
  auto* deck = valve->add_subcommand("deck", "write the keyword deck of a thesis case");
  deck->add_option("--case", a.case_name, "invitro_pericardial, invitro_moderate, invitro_severe, invivo_patient1..3")
      ->required();
  deck->add_option("-o,--output", a.output, "deck to write (default: CASE.k)");
  deck->add_option("--density", a.density, "about this many elements (default 6000 hexahedra, 1300 shells)")
      ->check(CLI::PositiveNumber);
  deck->add_option("--thickness", a.thickness, "leaflet thickness (mm; the mesh is regenerated)")
      ->check(CLI::PositiveNumber);
  deck->add_option("--c1", a.c1, "leaflet C1 (MPa; also the *PARAMETER C1)")->check(CLI::PositiveNumber);
  deck->add_option("--rho", a.rho, "leaflet density (kg/m^3)")->check(CLI::PositiveNumber);
  deck->add_option("--coaptation-offset", a.coaptation_offset,
                   "radius of the free-edge centre at rest (mm; 0: on the axis, the leaflet built closed)")
      ->check(CLI::NonNegativeNumber);
  deck->add_flag("--shells", a.shells, "Belytschko-Lin-Tsai shells instead of hexahedra (FSI model)");
  deck->add_option("--elform", a.elform, "root solid formulation: 1 (one point + IHQ 6, default) or 2")
      ->check(CLI::IsMember({1, 2}));
  deck->add_option("--leaflet-elform", a.leaflet_elform,
                   "leaflet solid formulation: 2 (selective reduced, default) or 1 (one point + IHQ 6)")
      ->check(CLI::IsMember({1, 2}));
  deck->add_option("--symmetry", a.symmetry,
                   "wall nodes on the cut planes: motion (held on the planes, default) or rigidwall (one-sided, "
                   "as the thesis; the pressurised wall leaves the planes)")
      ->check(CLI::IsMember({"rigidwall", "motion"}));
  deck->add_option("--dt2ms", a.dt2ms,
                   "mass scaling: elements whose step is below this get mass (s; default: the case's measured value "
                   "for hexahedra, none for shells; 0: none)")
      ->check(CLI::NonNegativeNumber);
  deck->add_option("--damping", a.damping,
                   "*DAMPING_GLOBAL mass-proportional damping constant, *PARAMETER DAMP (1/s; default 100, 0: none)")
      ->check(CLI::NonNegativeNumber);
  deck->add_option("--tssfac", a.tssfac, "time step scale factor (default 0.8)")->check(CLI::Range(0.01, 1.0));
  deck->add_option("--tend", a.tend, "end time (default one beat, 60/70 s)")->check(CLI::PositiveNumber);
  deck->add_option("--waveforms", a.waveforms, "folder of the <case>_curves.k files (default: found)");
  cmds.push_back({deck, [] { return write_deck(a, command); }});
  deck->final_callback([] {
    command = "valsalva valve deck --case " + a.case_name;
    if (!a.output.empty()) command += " -o " + a.output;
    if (a.density > 0) command += fmt::format(" --density {}", a.density);
    if (a.thickness > 0) command += fmt::format(" --thickness {}", a.thickness);
    if (a.c1 > 0) command += fmt::format(" --c1 {}", a.c1);
    if (a.rho > 0) command += fmt::format(" --rho {}", a.rho);
    if (a.coaptation_offset >= 0) command += fmt::format(" --coaptation-offset {}", a.coaptation_offset);
    if (a.shells) command += " --shells";
    if (a.elform != 1) command += fmt::format(" --elform {}", a.elform);
    if (a.leaflet_elform != 2) command += fmt::format(" --leaflet-elform {}", a.leaflet_elform);
    if (a.symmetry != "motion") command += " --symmetry " + a.symmetry;
    if (a.dt2ms >= 0) command += fmt::format(" --dt2ms {}", a.dt2ms);
    if (a.damping != 100) command += fmt::format(" --damping {}", a.damping);
    if (a.tssfac != 0.8) command += fmt::format(" --tssfac {}", a.tssfac);
    if (a.tend > 0) command += fmt::format(" --tend {}", a.tend);
  });

  auto* cases = valve->add_subcommand("cases", "list the thesis cases and their leaflet properties");
  cmds.push_back({cases, [] {
                    std::cout << fmt::format("{:<22}{:>9}{:>10}{:>12}{:>12}  {}\n", "case", "C1 (MPa)", "t (mm)",
                                             "rho (kg/m3)", "GOA (cm2)", "title");
                    for (const auto& c : valve::valve_cases())
                      std::cout << fmt::format("{:<22}{:>9g}{:>10g}{:>12g}{:>12g}  {}\n", c.name, c.c1, c.thickness,
                                               c.density * 1e12, c.goa_max_cm2, c.title);
                    return 0;
                  }});
}

}  // namespace valsalva::app
