// ValveMesh + case -> keyword deck: parameters, materials, parts, sections, pressure loads on
// segment sets, the base fixed, the top stretched, cut-plane rigid walls (or symmetry), controls,
// outputs and *VALSALVA_VALVE. The reasons behind each choice are in valve/README.md.
#include "valve/deck_builder.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "parser/writer.hpp"

namespace valsalva::valve {
namespace {

deck::Record record(std::string_view keyword, std::string_view title = {}) {
  deck::Record r = deck::new_record(keyword);
  if (!title.empty()) {
    r.options |= deck::kOptTitle;
    r.keyword += "_TITLE";
    r.title = std::string(title);
  }
  return r;
}

/// Sets a field to a parameter's value (negated: -&NAME) and keeps the reference for the writer.
void set_param(deck::Record& r, std::string_view field, double value, std::string_view name, bool negate = false) {
  r.set(field, negate ? -value : value);
  r.params.push_back({static_cast<std::uint16_t>(r.index(field)), negate, std::string(name)});
}

deck::Set node_set(int id, std::string_view title, const std::vector<std::int32_t>& nodes) {
  deck::Set s;
  s.kind = deck::SetKind::Node;
  s.id = id;
  s.title = std::string(title);
  s.keyword = "*SET_NODE_LIST_TITLE";
  for (auto n : nodes) s.ids.push_back(n + 1);
  return s;
}

deck::Set segment_set(int id, std::string_view title, const std::vector<std::array<std::int32_t, 4>>& faces) {
  deck::Set s;
  s.kind = deck::SetKind::Segment;
  s.id = id;
  s.title = std::string(title);
  s.keyword = "*SET_SEGMENT_TITLE";
  for (const auto& f : faces) {
    s.segments.push_back({f[0] + 1, f[1] + 1, f[2] + 1, f[3] + 1});
    s.seg_attr.push_back({0, 0, 0, 0});
  }
  return s;
}

deck::Record heart_tissue(int mid, std::string_view title, const TissueConstants& t, double bulk_factor) {
  deck::Record m = record("*MAT_HEART_TISSUE", title);
  m.set("MID", mid);
  m.set("RO", t.density);
  m.set("C", t.c);
  m.set("B1", t.b1);
  m.set("B2", t.b2);
  m.set("B3", t.b3);
  m.set("P", bulk_factor * t.c);
  // AOPT 4: cylindrical axes about the valve axis (z through the origin); a = circumferential.
  m.set("AOPT", 4);
  m.set("XP", 0);
  m.set("YP", 0);
  m.set("ZP", 0);
  m.set("V1", 0);
  m.set("V2", 0);
  m.set("V3", 1);
  return m;
}

deck::Curve curve(int id, std::string_view title, std::vector<double> a, std::vector<double> o) {
  deck::Curve c;
  c.id = id;
  c.title = std::string(title);
  c.a = std::move(a);
  c.o = std::move(o);
  return c;
}

}  // namespace

DeckOptions case_options(const ValveCase& c, bool shells) {
  DeckOptions o;
  o.valve_case = c;
  o.geometry.dims.leaflet_thickness = c.thickness;
  o.geometry.shells = shells;
  o.dt2ms = shells ? 0 : c.dt2ms;
  o.waveform_include = "waveforms/" + c.name + "_curves.k";
  return o;
}

deck::Deck build_valve_deck(const DeckOptions& opt, const ValveMesh& mesh) {
  const ValveCase& vc = opt.valve_case;
  const RootDimensions& dims = opt.geometry.dims;
  if ((opt.elform != 1 && opt.elform != 2) || (opt.leaflet_elform != 1 && opt.leaflet_elform != 2))
    throw std::invalid_argument("valve deck: ELFORM must be 1 or 2");
  if (!(vc.c1 > 0)) throw std::invalid_argument("valve deck: C1 must be > 0");
  if (!(vc.density > 0)) throw std::invalid_argument("valve deck: the leaflet density must be > 0");
  deck::Deck d;
  d.title = fmt::format("{}: one-third aortic valve, C1 {:g} MPa, t {:g} mm{}", vc.name, vc.c1, dims.leaflet_thickness,
                        mesh.shells ? ", shells" : "");

  // Parameters the studies change (valsalva.run sets them; the mesh does not depend on them).
  // THICK documents the thickness the mesh was made for (solids) or sets the shell thickness.
  auto par = [&](std::string name, double v, std::string expr = {}) {
    deck::Parameter p;
    p.name = std::move(name);
    p.num = v;
    p.expression = std::move(expr);
    d.parameters.push_back(std::move(p));
  };
  par("C1", vc.c1);
  par("THICK", dims.leaflet_thickness);
  par("RHO", vc.density);
  par("PLEAF", opt.bulk_factor * vc.c1, fmt::format("{}*C1", opt.bulk_factor));
  if (opt.damping > 0) par("DAMP", opt.damping);
  if (opt.dt2ms > 0) par("DT2MS", opt.dt2ms);

  {
    deck::Record r = record("*CONTROL_TERMINATION");
    r.set("ENDTIM", opt.end_time);
    d.records.push_back(std::move(r));
  }
  {
    deck::Record r = record("*CONTROL_TIMESTEP");
    r.set("TSSFAC", opt.tssfac);
    if (opt.dt2ms > 0) set_param(r, "DT2MS", opt.dt2ms, "DT2MS", true);
    d.records.push_back(std::move(r));
  }
  if (opt.damping > 0) {
    deck::Record r = record("*DAMPING_GLOBAL");
    set_param(r, "VALDMP", opt.damping, "DAMP");
    d.records.push_back(std::move(r));
  }
  {
    deck::Record r = record("*DATABASE_BINARY_D3PLOT");
    r.set("DT", opt.d3plot_dt);
    d.records.push_back(std::move(r));
    deck::Record g = record("*DATABASE_GLSTAT");
    g.set("DT", opt.glstat_dt);
    d.records.push_back(std::move(g));
  }

  // Materials: root parts by region, the leaflet with the case's parameters.
  d.records.push_back(heart_tissue(kLvot, "LVOT", opt.lvot, opt.bulk_factor));
  d.records.push_back(heart_tissue(kSinus, "sinus", opt.sinus, opt.bulk_factor));
  d.records.push_back(heart_tissue(kAorta, "ascending aorta", opt.aorta, opt.bulk_factor));
  {
    TissueConstants leaf{vc.c1, 10.446, 1.925, 1.925, vc.density};
    deck::Record m = heart_tissue(kLeaflet, "leaflet", leaf, opt.bulk_factor);
    set_param(m, "RO", vc.density, "RHO");
    set_param(m, "C", vc.c1, "C1");
    set_param(m, "P", opt.bulk_factor * vc.c1, "PLEAF");
    d.records.push_back(std::move(m));
  }

  // Sections and parts: SECID 1 the root, 2 the leaflet.
  const bool hex1_root = !mesh.shells && opt.elform == 1, hex1_leaf = !mesh.shells && opt.leaflet_elform == 1;
  if (mesh.shells) {
    deck::Record w = record("*SECTION_SHELL", "aortic wall");
    w.set("SECID", 1);
    w.set("ELFORM", 2);
    w.set("NIP", 3);
    for (const char* f : {"T1", "T2", "T3", "T4"}) w.set(f, dims.wall_thickness);
    d.records.push_back(std::move(w));
    deck::Record l = record("*SECTION_SHELL", "leaflet");
    l.set("SECID", 2);
    l.set("ELFORM", 2);
    l.set("NIP", 3);
    for (const char* f : {"T1", "T2", "T3", "T4"}) set_param(l, f, dims.leaflet_thickness, "THICK");
    d.records.push_back(std::move(l));
  } else {
    auto section = [&](int secid, int elform, const char* what) {
      deck::Record s = record("*SECTION_SOLID", fmt::format("{}: {}", what, elform == 1 ? "one-point hexahedra + IHQ 6"
                                                                                         : "selective reduced hexahedra"));
      s.set("SECID", secid);
      s.set("ELFORM", elform);
      d.records.push_back(std::move(s));
    };
    section(1, opt.elform, "root");
    section(2, opt.leaflet_elform, "leaflet");
    if (hex1_root || hex1_leaf) {
      // IHQ 6 (assumed strain): exact in bending for parallelepipeds with QM 1, so that two
      // elements through a wall bend like the continuum; viscous forms or small QM let one-point
      // hexahedra bend far too easily.
      deck::Record h = record("*HOURGLASS", "IHQ 6 assumed strain, exact in bending at QM 1");
      h.set("HGID", 1);
      h.set("IHQ", 6);
      h.set("QM", opt.qm);
      d.records.push_back(std::move(h));
    }
  }
  const char* part_names[] = {"", "LVOT", "sinus", "ascending aorta", "leaflet"};
  for (int p = kLvot; p <= kLeaflet; ++p) {
    deck::Record r = record("*PART");
    r.set_text("HEADING", part_names[p]);
    r.set("PID", p);
    r.set("SECID", p == kLeaflet ? 2 : 1);
    r.set("MID", p);
    if (p == kLeaflet ? hex1_leaf : hex1_root) r.set("HGID", 1);
    d.records.push_back(std::move(r));
  }

  // Loads: positive pressure pushes against the segment normal (segments face the lumen on the
  // wall, the ventricle on the leaflet: both pressures push the wall out, LVP - AP > 0 opens).
  auto load = [&](int ssid, int lcid) {
    deck::Record r = record("*LOAD_SEGMENT_SET");
    r.set("SSID", ssid);
    r.set("LCID", lcid);
    d.records.push_back(std::move(r));
  };
  load(kSegLvot, kLcidLv);
  load(kSegAortic, kLcidAorta);
  load(kSegLeaflet, kLcidGradient);

  // Boundary conditions (thesis §4.3): base fixed, top stretched along z, cut planes.
  {
    deck::Record r = record("*BOUNDARY_SPC_SET");
    r.set("NSID", kSetBottom);
    r.set("DOFX", 1);
    r.set("DOFY", 1);
    r.set("DOFZ", 1);
    d.records.push_back(std::move(r));
    deck::Record m = record("*BOUNDARY_PRESCRIBED_MOTION_SET");
    m.set("NSID", kSetTop);
    m.set("DOF", 3);
    m.set("VAD", 2);
    m.set("LCID", kLcidStretch);
    d.records.push_back(std::move(m));
  }
  const double alpha = dims.sector_half_angle * std::numbers::pi / 180;
  auto wall = [&](int nsid, double sign) {
    deck::Record r = record("*RIGIDWALL_PLANAR");
    r.set("NSID", nsid);
    r.set("XH", std::sin(alpha));
    r.set("YH", -sign * std::cos(alpha));
    d.records.push_back(std::move(r));
  };
  if (opt.symmetry_motion) {
    for (int k = 0; k < 2; ++k) {
      const double sign = k == 0 ? 1 : -1;
      deck::Record v = record("*DEFINE_VECTOR", sign > 0 ? "normal of the +angle cut plane" : "normal of the -angle cut plane");
      v.set("VID", k + 1);
      v.set("XH", std::sin(alpha));
      v.set("YH", -sign * std::cos(alpha));
      d.records.push_back(std::move(v));
      deck::Record m = record("*BOUNDARY_PRESCRIBED_MOTION_SET");
      m.set("NSID", k == 0 ? kSetPlanePlus : kSetPlaneMinus);
      m.set("DOF", 4);
      m.set("VAD", 0);
      m.set("LCID", kLcidZero);
      m.set("VID", k + 1);
      d.records.push_back(std::move(m));
    }
    wall(kSetLeafletNodes, 1);
    wall(kSetLeafletNodes, -1);
  } else {
    wall(kSetWallNodes, 1);
    wall(kSetWallNodes, -1);
  }

  // The valve measures.
  {
    deck::Record r = record("*VALSALVA_VALVE");
    r.set("NSID", kSetFreeEdge);
    r.set("PID", kLeaflet);
    r.set("LCLV", kLcidLv);
    r.set("LCAO", kLcidAorta);
    r.set("MULT", 360.0 / (2 * dims.sector_half_angle));
    r.set("DTS", opt.sample_dt);
    r.set("ANGLE", dims.sector_half_angle);
    r.set("ZD", 1);
    r.set("XB", 1);
    r.set("EBELLY", mesh.belly_element + 1);
    r.set("EATT", mesh.attachment_element + 1);
    r.set("FLO", 0.05);
    r.set("FHI", 0.90);
    r.set("GMIN", 0.05);
    d.records.push_back(std::move(r));
  }

  // Curves: the stretch (cosine ramp, then held) and a zero curve for the symmetry option.
  {
    const double D = opt.stretch * (dims.z_top() - dims.z_bottom());
    std::vector<double> a, o;
    for (int k = 0; k <= 10; ++k) {
      const double t = opt.stretch_ramp * k / 10;
      a.push_back(t);
      o.push_back(D * 0.5 * (1 - std::cos(std::numbers::pi * k / 10)));
    }
    a.push_back(std::max(1.0, 2 * opt.end_time));
    o.push_back(D);
    d.curves.push_back(curve(kLcidStretch, "top displacement: axial stretch of the whole model", a, o));
    if (opt.symmetry_motion)
      d.curves.push_back(curve(kLcidZero, "zero velocity normal to the cut planes", {0, std::max(1.0, 2 * opt.end_time)},
                               {0, 0}));
  }

  // Sets.
  std::vector<std::int32_t> wall_nodes = mesh.plane_nodes, plus, minus;
  for (auto n : mesh.plane_nodes) (mesh.nodes[n][1] > 0 ? plus : minus).push_back(n);
  {
    std::vector<char> in(mesh.nodes.size(), 0);
    for (auto n : wall_nodes) in[n] = 1;
    for (auto n : mesh.leaflet_nodes)
      if (!in[n]) wall_nodes.push_back(n), in[n] = 1;
  }
  d.sets.push_back(node_set(kSetBottom, "base (fixed)", mesh.bottom_nodes));
  d.sets.push_back(node_set(kSetTop, "top of the ascending aorta (stretched)", mesh.top_nodes));
  d.sets.push_back(node_set(kSetWallNodes, "cut-plane wall nodes and leaflet nodes (rigid walls)", wall_nodes));
  d.sets.push_back(node_set(kSetFreeEdge, "free edge, commissure to commissure", mesh.free_edge));
  if (opt.symmetry_motion) {
    d.sets.push_back(node_set(kSetPlanePlus, "wall nodes on the +angle cut plane", plus));
    d.sets.push_back(node_set(kSetPlaneMinus, "wall nodes on the -angle cut plane", minus));
    d.sets.push_back(node_set(kSetLeafletNodes, "leaflet nodes (coaptation walls)", mesh.leaflet_nodes));
  }
  d.sets.push_back(segment_set(kSegLvot, "inner LVOT wall (LV pressure)", mesh.lvot_faces));
  d.sets.push_back(segment_set(kSegAortic, "inner sinus and aorta wall (aortic pressure)", mesh.aortic_faces));
  d.sets.push_back(segment_set(kSegLeaflet, "ventricular leaflet surface (LVP - AP)", mesh.leaflet_faces));

  // Mesh.
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    d.nodes.id.push_back(static_cast<deck::Id>(i + 1));
    d.nodes.x.push_back(mesh.nodes[i]);
    d.nodes.tc.push_back(0);
    d.nodes.rc.push_back(0);
    d.nodes.loc.push_back({});
  }
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const auto& n = mesh.elements[e];
    if (mesh.shells) {
      d.shells.id.push_back(static_cast<deck::Id>(e + 1));
      d.shells.pid.push_back(mesh.part[e]);
      d.shells.n.push_back({n[0] + 1, n[1] + 1, n[2] + 1, n[3] + 1});
      d.shells.loc.push_back({});
      d.shells.extra.push_back(deck::Shells::kNone);
      d.shells.thick.push_back({0, 0, 0, 0});
      d.shells.beta.push_back(0);
    } else {
      std::array<deck::Id, 8> ids{};
      for (int k = 0; k < 8; ++k) ids[k] = n[k] + 1;
      d.solids.id.push_back(static_cast<deck::Id>(e + 1));
      d.solids.pid.push_back(mesh.part[e]);
      d.solids.n.push_back(ids);
      d.solids.loc.push_back({});
      if (opt.leaflet_local_fibres && mesh.part[e] == kLeaflet)
        d.solids.ortho.push_back({static_cast<std::uint32_t>(e), mesh.fibre_axes[e]});
    }
  }

  deck::RawBlock inc;
  inc.keyword_line = "*INCLUDE";
  inc.lines = {opt.waveform_include};
  d.raw.push_back(std::move(inc));
  d.reindex();
  return d;
}

std::string deck_header(const DeckOptions& opt, const ValveMesh& mesh) {
  const ValveCase& c = opt.valve_case;
  const RootDimensions& dm = opt.geometry.dims;
  auto num = [](double v, const char* unit) { return std::isnan(v) ? std::string("-") : fmt::format("{:g} {}", v, unit); };
  long long counts[5] = {0, 0, 0, 0, 0};
  for (int p : mesh.part) ++counts[p];
  std::string h;
  h += fmt::format("{}.k: one third of an aortic root with one leaflet, {}\n", c.name, c.title);
  h += "(thesis ch. 4 dry model: §4.3 geometry, loads and boundary conditions; Table 4.1 dimensions).\n";
  h += fmt::format("Generated by: {}\n", opt.command.empty() ? "valsalva valve deck --case " + c.name : opt.command);
  h += "Do not edit by hand: regenerate (the mesh depends on the thickness; C1, RHO, DAMP, DT2MS can be changed as\n";
  h += "*PARAMETERs, THICK only by regenerating: valsalva valve deck --case NAME --thickness T).\n\n";
  h += "Leaflet: *MAT_HEART_TISSUE (Guccione) b1 10.446, b2 = b3 1.925 (Labrosse et al. 2010),\n";
  h += fmt::format("  C = C1 = {:g} MPa, P = PLEAF = {:g}*C1 (penalty bulk modulus, our reading of P),\n", c.c1,
                   opt.bulk_factor);
  h += fmt::format("  thickness {:g} mm: {},\n", dm.leaflet_thickness, c.thickness_source);
  h += mesh.dims.coaptation_offset > 0
           ? fmt::format("  built open: free-edge centre {:.3g} mm off the axis, so that L_h = {:g} mm (Table 4.1),\n",
                         mesh.dims.coaptation_offset, mesh.dims.leaflet_height)
           : std::string("  built closed: free edge in the cut planes,\n");
  h += fmt::format("  density {:.4g} kg/m^3 ({}).\n", c.density * 1e12,
                   c.density > 1.1e-9 ? "stenotic, thesis §4.3" : "healthy tissue");
  h += fmt::format("Root: C {:g} / {:g} / {:g} MPa (LVOT / sinus / aorta), same b, P = {:g}*C (valve/README.md).\n",
                   opt.lvot.c, opt.sinus.c, opt.aorta.c, opt.bulk_factor);
  h += fmt::format("Mesh: {} {} (LVOT {}, sinus {}, aorta {}, leaflet {}), {} nodes;\n  {}.\n", mesh.elements.size(),
                   mesh.shells ? "Belytschko-Lin-Tsai shells" : "hexahedra", counts[kLvot], counts[kSinus], counts[kAorta],
                   counts[kLeaflet], mesh.nodes.size(),
                   mesh.shells ? "shells on the inner wall and the ventricular leaflet surface"
                               : fmt::format("{} elements through the leaflet, {} through the wall; root ELFORM {}{},\n  "
                                             "leaflet ELFORM {}{}",
                                             opt.geometry.mesh.leaflet_layers, opt.geometry.mesh.wall_layers,
                                             opt.elform, opt.elform == 1 ? " + IHQ 6" : "", opt.leaflet_elform,
                                             opt.leaflet_elform == 1 ? " + IHQ 6" : " (IHQ 6 is too soft for the "
                                                                                    "fibres: README)"));
  if (!mesh.shells && (opt.elform == 1 || opt.leaflet_elform == 1))
    h += "  *HOURGLASS IHQ 6, QM 1: assumed-strain stabilisation, exact in bending for parallelepipeds,\n"
         "  so that two one-point hexahedra through a wall bend like the continuum.\n";
  if (!mesh.shells && opt.leaflet_local_fibres)
    h += "  Leaflet fibres: *ELEMENT_SOLID_ORTHO along the leaflet's own circumferential lines (AOPT 4\n"
         "  about the axis would point them through the thickness on the cut planes).\n";
  h += "Loads: AP (LCID 102) on the sinus and aorta, LVP (101) on the LVOT, LVP - AP (103) on the\n";
  h += "  ventricular leaflet surface; base fixed; top stretched 20 % in 50 ms; cut planes: rigid walls\n";
  h += fmt::format("  ({}), the leaflet's coaptation against them.\n",
                   opt.symmetry_motion ? "leaflet only; wall nodes held on the planes by DOF 4 motion,\n"
                                         "  as one-sided walls cannot hold the pressurised wall"
                                       : "wall and leaflet nodes, as the thesis");
  h += opt.damping > 0
           ? fmt::format("Damping: *DAMPING_GLOBAL DAMP = {:g} /s (mass-proportional; the dry model has no blood or\n"
                         "  tissue viscosity to stop the leaflet ringing: valve/README.md, \"Damping\").\n",
                         opt.damping)
           : std::string("Damping: none.\n");
  h += opt.dt2ms > 0
           ? fmt::format("Mass scaling: DT2MS = -&DT2MS, {:g} s: mass to the elements whose step is below it; its effect\n"
                         "  on max GOA and RVOT is measured in docs/valve.md (\"Mass scaling\"); *PARAMETER DT2MS 0: none.\n",
                         opt.dt2ms)
           : std::string("Mass scaling: none.\n");
  h += fmt::format("Curves: {} (decks/valve/waveforms, synthetic).\n\n", opt.waveform_include);
  h += "Run:    build/valsalva run decks/valve/" + c.name + ".k --out out/" + c.name + "\n";
  h += "Check:  build/valsalva check decks/valve/" + c.name + ".k\n";
  h += "Short:  build/valsalva run decks/valve/" + c.name + ".k --out out/" + c.name + "_short --tend 0.02\n";
  h += "Writes: d3plot, glstat, valve_metrics.json, goa.csv, goa.svg (GOA over the pressures),\n";
  h += "        goa_systole.svg (GOA over systole).\n\n";
  h += "The thesis's figures for this case (what this model's run is compared with in docs/valve.md;\n";
  h += "the curves here are synthetic, so the numbers are not expected to match one to one):\n";
  h += fmt::format("  GOA max                {}\n", num(c.goa_max_cm2, "cm^2"));
  h += fmt::format("  time of GOA max        {}\n", num(c.t_goa_max_s, "s"));
  h += fmt::format("  closure time           {}\n", num(c.t_closure_s, "s"));
  h += fmt::format("  regurgitant area       {}\n", num(c.regurgitant_cm2, "cm^2"));
  h += fmt::format("  ET                     {}\n", num(c.et_ms, "ms"));
  h += fmt::format("  RVOT                   {}\n", num(c.rvot_ms, "ms"));
  h += fmt::format("  RVCT                   {}\n", num(c.rvct_ms, "ms"));
  h += fmt::format("  (thesis: {})\n", c.figures_source);
  return h;
}

}  // namespace valsalva::valve
