// The six thesis cases, one designated initialiser per figure (valve/cases.hpp).
#include "valve/cases.hpp"

#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace valsalva::valve {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

const std::vector<ValveCase>& valve_cases() {
  // dt2ms (the last field): the mass scaling measured on each hexahedral deck (docs/valve.md, "Mass
  // scaling"). The stenotic leaflets open slowly under the pressures, so mass changes little there
  // (6e-6: GOA within 0.03 %, RVOT within 2.3 %); the thin healthy leaflet snaps open in 9 ms and
  // keeps 1e-6 (GOA -1.1 %, RVOT +1.3 %; 2e-6 slows its opening by 11 %).
  static const std::vector<ValveCase> cases = {
      {.name = "invitro_pericardial",
       .title = "in vitro, healthy pericardial bioprosthesis",
       .label = "in vitro pericardial",
       .c1 = 0.048,
       .thickness = 0.5,
       .density = 1.0e-9,
       .thickness_source = "thesis §4.4.1 (healthy)",
       .goa_max_cm2 = 6.03,
       .t_goa_max_s = 0.167,
       .t_closure_s = 0.44,
       .regurgitant_cm2 = 0.0,
       .et_ms = 325,
       .rvot_ms = 50,
       .rvct_ms = 60,
       .figures_source = "§4.4.1, Tables 4.2-4.3 (GOA 6.03 cm² measured; closure complete)",
       .dt2ms = 1e-6},
      {.name = "invitro_moderate",
       .title = "in vitro, silicone valve with moderate stenosis",
       .label = "in vitro moderate AS",
       .c1 = 0.945,
       .thickness = 1.5,
       .density = 1.25e-9,
       .thickness_source = "our choice, the thesis gives none (between 0.5 healthy and 2.5 severe)",
       .goa_max_cm2 = 1.4,
       .t_goa_max_s = 0.26,
       .t_closure_s = kNaN,
       .regurgitant_cm2 = 0.091,
       .et_ms = 340,
       .rvot_ms = 100,
       .rvct_ms = 117,
       .figures_source = "§4.4.2, Table 4.4 (regurgitant orifice 9.1 mm²)",
       .dt2ms = 6e-6},
      // GOA 0.936 cm²: §4.4.3's measured maximum; Table 3.1 gives the same measurement rounded (0.94).
      {.name = "invitro_severe",
       .title = "in vitro, silicone valve with severe stenosis",
       .label = "in vitro severe AS",
       .c1 = 3.25,
       .thickness = 2.5,
       .density = 1.25e-9,
       .thickness_source = "thesis §4.4.3",
       .goa_max_cm2 = 0.936,
       .t_goa_max_s = 0.26,
       .t_closure_s = 0.50,
       .regurgitant_cm2 = 0.23,
       .et_ms = 355,
       .rvot_ms = 125,
       .rvct_ms = 135,
       .figures_source = "§4.4.3, Table 4.5",
       .dt2ms = 6e-6},
      {.name = "invivo_patient1",
       .title = "in vivo, severe aortic stenosis, patient 1",
       .label = "patient 1",
       .c1 = 1.35,
       .thickness = 2.0,
       .density = 1.25e-9,
       .thickness_source = "thesis §4.5.1 (2 mm for every patient)",
       .goa_max_cm2 = 0.74,
       .t_goa_max_s = 0.23,
       .t_closure_s = 0.55,
       .regurgitant_cm2 = 0.19,
       .et_ms = 430,
       .rvot_ms = 100,
       .rvct_ms = 120,
       .figures_source = "§4.5.1, Tables 4.6-4.7 (GOA from ELCo, Cc = 0.67; regurgitant 19 mm²)",
       .dt2ms = 6e-6},
      {.name = "invivo_patient2",
       .title = "in vivo, severe aortic stenosis, patient 2",
       .label = "patient 2",
       .c1 = 1.0,
       .thickness = 2.0,
       .density = 1.25e-9,
       .thickness_source = "thesis §4.5.1 (2 mm for every patient)",
       .goa_max_cm2 = 1.07,
       .t_goa_max_s = 0.25,
       .t_closure_s = 0.50,
       .regurgitant_cm2 = 0.16,
       .et_ms = 340,
       .rvot_ms = 90,
       .rvct_ms = 90,
       .figures_source = "§4.5.2, Tables 4.6, 4.8",
       .dt2ms = 6e-6},
      {.name = "invivo_patient3",
       .title = "in vivo, severe aortic stenosis, patient 3",
       .label = "patient 3",
       .c1 = 7.38,
       .thickness = 2.0,
       .density = 1.25e-9,
       .thickness_source = "thesis §4.5.1 (2 mm for every patient)",
       .goa_max_cm2 = 0.61,
       .t_goa_max_s = 0.22,
       .t_closure_s = 0.45,
       .regurgitant_cm2 = 0.33,
       .et_ms = 330,
       .rvot_ms = 130,
       .rvct_ms = 130,
       .figures_source = "§4.5.3, Tables 4.6, 4.9",
       .dt2ms = 6e-6},
  };
  return cases;
}

const ValveCase& valve_case(std::string_view name) {
  std::string names;
  for (const auto& c : valve_cases()) {
    if (c.name == name) return c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw std::out_of_range(fmt::format("unknown valve case '{}'; expected one of {}", name, names));
}

}  // namespace valsalva::valve
