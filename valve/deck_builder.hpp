// The valve decks: the keyword deck made from a ValveMesh and a thesis case (valve/cases.hpp) —
// materials, sections, loads, boundary conditions, controls and *VALSALVA_VALVE.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "parser/deck.hpp"
#include "valve/cases.hpp"
#include "valve/geometry.hpp"

namespace valsalva::valve {

/// *MAT_HEART_TISSUE constants of one root part (valve/README.md, "Materials").
struct TissueConstants {
  double c = 0.175;   ///< MPa
  double b1 = 10.446, b2 = 1.925, b3 = 1.925;
  double density = 1.0e-9;  ///< t/mm^3
};

struct DeckOptions {
  ValveCase valve_case;           ///< C1, thickness, density and the title come from here
  GeometryOptions geometry;       ///< geometry.dims.leaflet_thickness is set from the case
  TissueConstants lvot, sinus, aorta;
  double bulk_factor = 100;       ///< P = bulk_factor x C for every part (penalty bulk modulus)
  int elform = 1;                 ///< root: 1 (one point + IHQ 6) or 2 (selective reduced); shells: BLT
  /// Leaflet: 2 (selective reduced, default) or 1 (one point + IHQ 6). IHQ 6 takes its stiffness
  /// from the soft shear modulus C b2 / 2, so with b1 / b2 = 5.4 it leaves the fibre-direction
  /// hourglass modes of a thin, strongly loaded leaflet too soft: the healthy case folds within
  /// 3 ms with ELFORM 1 and runs with ELFORM 2 (valve/README.md, "Elements").
  int leaflet_elform = 2;
  double qm = 1.0;                ///< hourglass coefficient of IHQ 6
  double tssfac = 0.8;
  /// > 0: mass scaling of the elements whose step is below this (s): *PARAMETER DT2MS and
  /// *CONTROL_TIMESTEP DT2MS = -&DT2MS; 0: none. case_options() takes the case's value.
  double dt2ms = 0;
  /// *DAMPING_GLOBAL VALDMP = *PARAMETER DAMP (1/s); 0: none. The dry model has neither blood nor
  /// tissue viscosity: undamped, the leaflet rings for the whole beat and its largest GOA rides on
  /// that ringing, so that GOA(C1) jitters by +-2 % between C1 values 0.5 % apart (a C1 search
  /// cannot pin C1 better than +-4 %). 100 /s damps the few-ms flutter (about 2.5 % of critical
  /// at 300 Hz) and leaves the stenotic opening (RVOT) within 1 % (valve/README.md, "Damping").
  double damping = 100;
  double end_time = 60.0 / 70.0;  ///< one beat at 70 /min
  double d3plot_dt = 0.005, glstat_dt = 0.001, sample_dt = 0.001;
  double stretch = 0.20;          ///< axial stretch of the whole model (thesis §4.3)
  double stretch_ramp = 0.05;     ///< s over which the stretch is applied, then held
  /// How the wall nodes on the cut planes are held: zero normal velocity (two-sided symmetry,
  /// *BOUNDARY_PRESCRIBED_MOTION_SET DOF 4, default), or one-sided rigid walls as the thesis says.
  /// One-sided walls cannot hold a pressurised third of a tube (they push, the missing neighbours
  /// would pull): the wall leaves the planes by 4.7 mm within 2 ms (valve/README.md). The leaflet
  /// nodes meet rigid walls on the same planes in both cases (coaptation).
  bool symmetry_motion = true;
  /// Leaflet fibres along the leaflet's own circumferential lines (*ELEMENT_SOLID_ORTHO), instead
  /// of AOPT 4 about the valve axis, which turns them through the thickness where the leaflet lies
  /// on the cut planes (valve/README.md, "Fibres"). Solids only.
  bool leaflet_local_fibres = true;
  std::string waveform_include;   ///< *INCLUDE path (relative to the deck) of the case's curves
  std::string command;            ///< the command that made the deck (for the header)
};

/// Default options for a case (geometry at ~6000 hexahedra, or shells, at the case's thickness):
/// the case's mass scaling for hexahedra, none for shells (it was measured on the hexahedra).
DeckOptions case_options(const ValveCase& c, bool shells = false);

/// Curve and set ids of the generated decks.
inline constexpr int kLcidLv = 101, kLcidAorta = 102, kLcidGradient = 103, kLcidStretch = 10, kLcidZero = 11;
inline constexpr int kSetBottom = 1, kSetTop = 2, kSetWallNodes = 3, kSetFreeEdge = 4, kSetPlanePlus = 5,
                     kSetPlaneMinus = 6, kSetLeafletNodes = 7;
inline constexpr int kSegLvot = 1, kSegAortic = 2, kSegLeaflet = 3;

/// The deck (ids: node/element = index + 1; parts, materials = Part). `mesh` is the mesh it is
/// made of (build_valve_mesh(opt.geometry) with the case's thickness).
deck::Deck build_valve_deck(const DeckOptions& opt, const ValveMesh& mesh);

/// The `$` header of a generated deck: what it is, how to run it, what to expect.
std::string deck_header(const DeckOptions& opt, const ValveMesh& mesh);

}  // namespace valsalva::valve
