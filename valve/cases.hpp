// The six thesis cases (chapter 4), declared once: leaflet properties and the thesis's figures, for
// the deck builder, `valsalva valve cases` and the Lua studies (valsalva.valve.cases()).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace valsalva::valve {

/// One thesis case: the leaflet properties the thesis found and the figures it reports (for the
/// deck header and the studies). Times in s, areas in cm^2; NaN where the thesis gives none.
struct ValveCase {
  std::string name;       ///< also the waveform file stem: decks/valve/waveforms/<name>_curves.k
  std::string title;      ///< one line
  std::string label;      ///< short, for tables and plot axes (scripts/all_cases.lua)
  double c1 = 0;          ///< leaflet C (MPa), thesis §4.4-4.5
  double thickness = 0;   ///< leaflet thickness (mm)
  double density = 0;     ///< leaflet density (t/mm^3): 1000 kg/m^3 healthy, 1250 stenotic
  std::string thickness_source;  ///< where the thickness comes from
  // Thesis figures (numerical unless noted; NaN: the thesis gives none). goa_max_cm2 is the
  // measured GOA the C1 search targets (scripts/lib/study.lua reads it via valsalva.valve.cases()).
  double goa_max_cm2 = 0, t_goa_max_s = 0, t_closure_s = 0, regurgitant_cm2 = 0;
  double et_ms = 0, rvot_ms = 0, rvct_ms = 0;
  std::string figures_source;
  /// Mass scaling of the hexahedral deck (s; DT2MS = -dt2ms, *PARAMETER DT2MS): the largest value
  /// whose effect on max GOA and RVOT was measured within 2 % / 5 % of a run without it
  /// (docs/valve.md, "Mass scaling"). 0: none.
  double dt2ms = 0;
};

/// The six cases in thesis order: invitro_pericardial, invitro_moderate, invitro_severe,
/// invivo_patient1, invivo_patient2, invivo_patient3.
const std::vector<ValveCase>& valve_cases();
/// The case of this name; throws std::out_of_range listing the names.
const ValveCase& valve_case(std::string_view name);

}  // namespace valsalva::valve
