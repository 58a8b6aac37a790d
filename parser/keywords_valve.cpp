// Declaration of *VALSALVA_VALVE, the project keyword that turns on the valve measures of a run
// (valve/monitor.hpp; docs/valve.md). LS-DYNA would stop at it; Valsalva's own decks only.
#include "parser/keyword_dsl.hpp"

namespace valsalva::deck {
using namespace dsl;

void register_valve_keywords(KeywordRegistry& reg) {
  reg.add({.name = "*VALSALVA_VALVE",
           .category = Category::Valve,
           .cards = {card({I("NSID", 0, Unit::Id, "-> *SET_NODE: free edge, ordered commissure to commissure"),
                           I("PID", 0, Unit::Id, "-> *PART: the leaflet (stresses)"),
                           I("LCLV", 0, Unit::Id, "LV pressure curve (plot only; 0 = none)"),
                           I("LCAO", 0, Unit::Id, "aortic pressure curve (plot only; 0 = none)"),
                           R("MULT", 3, Unit::None, "valve area = MULT x modelled sector's area"),
                           R("DTS", 0.001, Unit::Time, "sample interval (0 = every step)"),
                           R("ANGLE", 60, Unit::Angle, "sector half-angle about the bisector")}),
                     card({R("XA", 0, Unit::Length, "valve axis: a point"), R("YA", 0, Unit::Length),
                           R("ZA", 0, Unit::Length), R("XD", 0, Unit::None, "valve axis: direction (toward the aorta)"),
                           R("YD", 0), R("ZD", 1)}),
                     card({R("XB", 1, Unit::None, "sector bisector direction (normal to the axis)"), R("YB", 0),
                           R("ZB", 0), I("EBELLY", 0, Unit::Id, "critical element: middle of the leaflet belly"),
                           I("EATT", 0, Unit::Id, "critical element: attachment near the sinotubular junction")}),
                     card({R("FLO", 0.05, Unit::None,
                             "opening starts / closure ends at FLO of the swing from the diastolic baseline"),
                           R("FHI", 0.90, Unit::None, "full opening / closure starts at FHI of that swing"),
                           R("GMIN", 0.05, Unit::Area, "cm^2: a largest GOA below this is no opening (no times)")})},
           .summary = "valve measures of a run: GOA(t), ET, RVOT, RVCT, leaflet stresses "
                      "(valve_metrics.json, goa.csv, goa.svg, goa_systole.svg)"});
}

}  // namespace valsalva::deck
