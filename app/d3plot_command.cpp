// `valsalva d3plot info|export`: look into d3plot families (ours and LS-DYNA's).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "solver/output/d3plot_export.hpp"
#include "solver/output/d3plot_info.hpp"

namespace valsalva::app {

namespace {

constexpr const char* kStateHelp = "a state index from 0, a negative index from the end (-1: the last) or 'last'";

/// --state's text as an index from the start (>= 0) or from the end (< 0: -1 is the last); false when
/// it is neither an integer nor "last".
bool parse_state(const std::string& text, long long& index) {
  if (text == "last") {
    index = -1;
    return true;
  }
  std::size_t used = 0;
  try {
    index = std::stoll(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size();
}

/// The state to export: counted from the end when negative; throws std::out_of_range past either end.
std::size_t resolve_state(const output::D3plotReader& r, long long index) {
  const auto n = static_cast<long long>(r.state_count());
  const long long k = index < 0 ? n + index : index;
  if (n == 0 || k < 0 || k >= n)
    throw std::out_of_range("d3plot " + r.root_path() + ": state " + std::to_string(index) + " requested, the family has " +
                            std::to_string(n) + (n ? " (0.." + std::to_string(n - 1) + ", or -" + std::to_string(n) + "..-1)" : ""));
  return static_cast<std::size_t>(k);
}

/// The export format of -o/--output from its extension: "vtu", "csv", or empty when unknown.
std::string format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".vtu" || ext == ".csv" ? ext.substr(1) : std::string();
}

}  // namespace

void add_d3plot_commands(CLI::App& app, Commands& cmds) {
  auto* d3 = app.add_subcommand("d3plot", "inspect or export d3plot families");
  d3->require_subcommand(1);
  static std::string info_path;
  auto* info = d3->add_subcommand("info", "header, counts, states and arrays of a d3plot family");
  info->add_option("path", info_path, "d3plot file or the folder holding it")->required();
  static std::string ex_path, output, vtu, csv, state_text = "last";
  static bool base64 = false;
  auto* ex = d3->add_subcommand("export", "write one state as VTK XML (.vtu) or CSV");
  ex->add_option("path", ex_path, "d3plot file or folder")->required();
  ex->add_option("--state", state_text, std::string("state to export: ") + kStateHelp + " (default: last)")
      ->check([](const std::string& s) {
        long long k = 0;
        return parse_state(s, k) ? std::string() : std::string("expected ") + kStateHelp;
      });
  ex->add_option("-o,--output", output, "file to write, its format from the extension: .vtu (VTK) or .csv")
      ->check([](const std::string& s) {
        return format_of(s).empty() ? "cannot tell the format of '" + s + "': give a .vtu or .csv file name"
                                    : std::string();
      });
  ex->add_option("--vtu", vtu, "VTK unstructured grid to write (as -o FILE.vtu)");
  ex->add_option("--csv", csv, "CSV table to write, one row per node and per element (as -o FILE.csv)");
  ex->add_flag("--base64", base64, "binary (base64) data arrays in the .vtu");
  auto guarded = [](auto fn) {
    try {
      return fn();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 2;
    }
  };
  cmds.push_back({d3, [=] {
                    if (info->parsed())
                      return guarded([] {
                        std::cout << output::d3plot_info(info_path);
                        return 0;
                      });
                    return guarded([] {
                      std::string to_vtu = vtu, to_csv = csv;
                      if (!output.empty()) (format_of(output) == "vtu" ? to_vtu : to_csv) = output;
                      if (to_vtu.empty() && to_csv.empty()) {
                        std::fprintf(stderr, "error: d3plot export: give -o OUT.vtu or -o OUT.csv\n");
                        return 1;
                      }
                      long long index = -1;
                      parse_state(state_text, index);  // validated by --state's check
                      const output::D3plotReader reader(ex_path);
                      const std::size_t k = resolve_state(reader, index);
                      auto wrote = [&](const std::string& out) {
                        std::printf("wrote %s: state %zu (t = %g) of %zu\n", out.c_str(), k, reader.times()[k],
                                    reader.state_count());
                      };
                      if (!to_vtu.empty()) {
                        output::export_vtu(reader, k, to_vtu,
                                           {base64 ? output::VtuEncoding::Base64 : output::VtuEncoding::Ascii, true});
                        wrote(to_vtu);
                      }
                      if (!to_csv.empty()) {
                        output::export_csv(reader, k, to_csv);
                        wrote(to_csv);
                      }
                      return 0;
                    });
                  }});
}

}  // namespace valsalva::app
