// ValveMonitor: maps the spec's ids onto the Model, samples the free edge and the leaflet stresses
// at the sample interval, and turns the histories into the valve measures and files.
#include "valve/monitor.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/file.hpp"
#include "core/text.hpp"
#include "solver/model.hpp"
#include "solver/solver.hpp"
#include "solver/state.hpp"

namespace valsalva::valve {
namespace {

constexpr int L = solver::kLanes;

using core::lower;

/// Leaflet stresses of one sample: the largest over the leaflet and at the critical elements.
struct StressSample {
  double p1 = kNoValue, vm = kNoValue;
  long long p1_element = 0, vm_element = 0;
  double belly_p1 = kNoValue, belly_vm = kNoValue, att_p1 = kNoValue, att_vm = kNoValue;
};

}  // namespace

std::string monitor_spec(const deck::Deck& d, bool force, MonitorSpec& out) {
  out = MonitorSpec{};
  out.title = d.title;
  const deck::Record* r = d.first("*VALSALVA_VALVE");
  if (!r) {
    if (!force) return "the deck has no *VALSALVA_VALVE";
    // Fallback for --valve: the conventions of the generated decks.
    const deck::Set* fe = nullptr;
    for (const auto& s : d.sets)
      if (s.kind == deck::SetKind::Node && lower(s.title).rfind("free edge", 0) == 0) fe = &s;
    const deck::Record* part = nullptr;
    for (const deck::Record* p : d.of(deck::Category::Part))
      if (lower(p->text("HEADING")) == "leaflet") part = p;
    if (!fe || !part)
      return "--valve needs *VALSALVA_VALVE in the deck (or a *SET_NODE titled \"free edge ...\" and a *PART "
             "titled \"leaflet\"; see docs/valve.md)";
    out.free_edge = fe->ids;
    out.leaflet_part = part->integer("PID");
    return "";
  }
  const std::string where = d.location(r->loc);
  auto err = [&](const std::string& what) { return fmt::format("{}: error: *VALSALVA_VALVE {}", where, what); };
  const deck::Id nsid = r->integer("NSID");
  const deck::Set* fe = d.set(deck::SetKind::Node, nsid);
  if (!fe) return err(fmt::format("NSID {}: no *SET_NODE with this id; expected the free-edge node set", nsid));
  if (fe->unsupported) return err(fmt::format("NSID {}: the set uses a form Valsalva does not expand; use *SET_NODE_LIST", nsid));
  if (fe->ids.size() < 2) return err(fmt::format("NSID {}: the free edge needs at least 2 nodes, got {}", nsid, fe->ids.size()));
  for (deck::Id n : fe->ids)
    if (d.node_index(n) < 0) return err(fmt::format("NSID {}: node {} is not defined", nsid, n));
  out.free_edge = fe->ids;
  out.leaflet_part = r->integer("PID");
  if (!d.part(out.leaflet_part)) return err(fmt::format("PID {}: no *PART with this id; expected the leaflet", out.leaflet_part));
  out.sector.copies = r->num("MULT");
  if (!(out.sector.copies > 0)) return err(fmt::format("MULT {}: expected > 0", out.sector.copies));
  out.sample_interval = r->num("DTS");
  if (out.sample_interval < 0) return err(fmt::format("DTS {}: expected >= 0", out.sample_interval));
  out.sector.half_angle_deg = r->num("ANGLE");
  if (!(out.sector.half_angle_deg > 0 && out.sector.half_angle_deg < 90))
    return err(fmt::format("ANGLE {}: expected a half-angle in (0, 90) degrees", out.sector.half_angle_deg));
  out.sector.point = {r->num("XA"), r->num("YA"), r->num("ZA")};
  out.sector.axis = {r->num("XD"), r->num("YD"), r->num("ZD")};
  out.sector.bisector = {r->num("XB"), r->num("YB"), r->num("ZB")};
  const auto& a = out.sector.axis;
  const auto& b = out.sector.bisector;
  const double an = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  if (!(an > 0)) return err("XD, YD, ZD: zero axis direction");
  const double ab = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / an;
  const double bn2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2] - ab * ab;
  if (!(bn2 > 1e-12)) return err("XB, YB, ZB: the sector bisector must not be parallel to the axis");
  out.f_lo = r->num("FLO");
  out.f_hi = r->num("FHI");
  if (!(out.f_lo > 0 && out.f_lo < out.f_hi && out.f_hi <= 1))
    return err(fmt::format("FLO {}, FHI {}: expected 0 < FLO < FHI <= 1", out.f_lo, out.f_hi));
  out.min_open = r->num("GMIN");
  if (out.min_open < 0) return err(fmt::format("GMIN {}: expected >= 0", out.min_open));
  out.belly_element = r->integer("EBELLY");
  out.attachment_element = r->integer("EATT");
  // Part of a solid or shell element, 0 if there is none with this id.
  auto part_of = [&](deck::Id e) -> deck::Id {
    for (std::size_t k = 0; k < d.solids.size(); ++k)
      if (d.solids.id[k] == e) return d.solids.pid[k];
    for (std::size_t k = 0; k < d.shells.size(); ++k)
      if (d.shells.id[k] == e) return d.shells.pid[k];
    return 0;
  };
  for (deck::Id e : {out.belly_element, out.attachment_element}) {
    if (e == 0) continue;
    const deck::Id pid = part_of(e);
    if (pid == 0) return err(fmt::format("EBELLY/EATT {}: no solid or shell element with this id", e));
    if (pid != out.leaflet_part)
      return err(fmt::format("element {} belongs to part {}, not to the leaflet part {}", e, pid, out.leaflet_part));
  }
  for (const char* f : {"LCLV", "LCAO"}) {
    const deck::Id lc = r->integer(f);
    if (lc == 0) continue;
    const deck::Curve* c = d.curve(lc);
    if (!c) return err(fmt::format("{} {}: no *DEFINE_CURVE with this id", f, lc));
    deck::Curve copy = *c;
    const bool lv = std::string(f) == "LCLV";
    copy.title = lv ? "LV pressure" : "aortic pressure";
    (lv ? out.lv_curve : out.ao_curve) = static_cast<int>(out.pressures.size());
    out.pressures.push_back(std::move(copy));
  }
  return "";
}

struct ValveMonitor::Impl {
  std::string dir;
  std::vector<std::int32_t> edge;  // model node indices
  struct Block {
    bool shell;
    int index;
  };
  std::vector<Block> blocks;  // leaflet blocks
  struct Where {
    int block = -1;  // into blocks
    std::size_t q = 0;
  } belly, att;
  std::vector<double> t, goa;
  std::vector<StressSample> stress;
  ValveMetrics metrics;
  std::vector<std::string> warnings;
  bool started = false, write_failed = false;
  double next_due = 0;
};

ValveMonitor::ValveMonitor(MonitorSpec spec) : spec_(std::move(spec)), impl_(std::make_unique<Impl>()) {
  impl_->metrics.f_lo = spec_.f_lo;
  impl_->metrics.f_hi = spec_.f_hi;
  impl_->metrics.min_open = spec_.min_open;
}
ValveMonitor::~ValveMonitor() = default;

const std::vector<double>& ValveMonitor::times() const { return impl_->t; }
const std::vector<double>& ValveMonitor::goa_cm2() const { return impl_->goa; }
const ValveMetrics& ValveMonitor::metrics() const { return impl_->metrics; }
const std::vector<std::string>& ValveMonitor::warnings() const { return impl_->warnings; }

void ValveMonitor::start(const solver::Model& m, const std::string& out_dir) {
  Impl& s = *impl_;
  s.dir = out_dir;
  s.edge.clear();
  for (deck::Id id : spec_.free_edge) {
    const auto i = m.node_index.find(id);
    if (i < 0) {
      s.warnings.push_back(fmt::format("free-edge node {} is not in the model; GOA not measured", id));
      s.edge.clear();
      break;
    }
    s.edge.push_back(static_cast<std::int32_t>(i));
  }
  auto locate = [&](deck::Id id, Impl::Where& w) {
    if (id == 0) return;
    for (std::size_t b = 0; b < s.blocks.size(); ++b) {
      const auto& ids = s.blocks[b].shell ? m.shells[s.blocks[b].index].ids : m.solids[s.blocks[b].index].ids;
      for (std::size_t q = 0; q < ids.size(); ++q)
        if (ids[q] == id) {
          w = {static_cast<int>(b), q};
          return;
        }
    }
    s.warnings.push_back(fmt::format("critical element {} is not a leaflet element of the model", id));
  };
  for (std::size_t b = 0; b < m.solids.size(); ++b)
    if (m.parts[m.solids[b].part].id == spec_.leaflet_part) s.blocks.push_back({false, static_cast<int>(b)});
  for (std::size_t b = 0; b < m.shells.size(); ++b)
    if (m.parts[m.shells[b].part].id == spec_.leaflet_part) s.blocks.push_back({true, static_cast<int>(b)});
  if (s.blocks.empty())
    s.warnings.push_back(fmt::format("part {} has no solid or shell elements; no stresses", spec_.leaflet_part));
  locate(spec_.belly_element, s.belly);
  locate(spec_.attachment_element, s.att);
  s.started = true;
}

void ValveMonitor::sample(const solver::Solver& solver) {
  Impl& s = *impl_;
  if (!s.started) return;
  const double time = solver.state().time;
  if (!s.t.empty() && time < s.next_due) return;
  s.next_due = time + spec_.sample_interval * (1 - 1e-9);
  record(solver);
  // Files along the way (every 100 samples), so that a long run can be watched and an
  // interrupted one keeps its measures.
  if (s.t.size() % 100 == 0) {
    solver::RunResult running;
    running.message = "running";
    compute(running, false);
    write_files();
  }
}

void ValveMonitor::record(const solver::Solver& solver) {
  Impl& s = *impl_;
  const solver::State& st = solver.state();
  const solver::Model& m = solver.model();
  if (!s.t.empty() && st.time <= s.t.back()) return;
  double goa = kNoValue;
  if (!s.edge.empty()) {
    std::vector<Point3> pts;
    pts.reserve(s.edge.size());
    for (auto i : s.edge) pts.push_back({st.x[i], st.y[i], st.z[i]});
    goa = goa_mm2(pts, spec_.sector) / 100;  // mm^2 -> cm^2
  }
  StressSample ss;
  auto consider = [&](const double sig[6], long long id, double& p1, double& vm) {
    const double a = principal_stresses(sig)[0], v = von_mises(sig);
    if (!(p1 >= a)) p1 = a;
    if (!(vm >= v)) vm = v;
    if (!(ss.p1 >= a)) ss.p1 = a, ss.p1_element = id;
    if (!(ss.vm >= v)) ss.vm = v, ss.vm_element = id;
  };
  for (std::size_t b = 0; b < s.blocks.size(); ++b) {
    const bool belly_here = s.belly.block == static_cast<int>(b), att_here = s.att.block == static_cast<int>(b);
    if (!s.blocks[b].shell) {
      const solver::SolidBlock& blk = m.solids[s.blocks[b].index];
      const std::vector<double>& sigma = st.solids[s.blocks[b].index].sigma;
      const int np = blk.points();
      for (std::size_t q = 0; q < blk.count; ++q) {
        double p1 = kNoValue, vm = kNoValue;
        for (int g = 0; g < np; ++g) {
          double sig[6];
          for (int c = 0; c < 6; ++c) sig[c] = sigma[(((q / L) * np + g) * 6 + c) * L + q % L];
          consider(sig, blk.ids[q], p1, vm);
        }
        if (belly_here && s.belly.q == q) ss.belly_p1 = p1, ss.belly_vm = vm;
        if (att_here && s.att.q == q) ss.att_p1 = p1, ss.att_vm = vm;
      }
    } else {
      // Principal values are frame-independent: the local in-plane stress and transverse shear
      // (plane stress, zz = 0) give them without turning to global axes.
      const solver::ShellBlock& blk = m.shells[s.blocks[b].index];
      const solver::ShellBlockState& bs = st.shells[s.blocks[b].index];
      for (std::size_t q = 0; q < blk.count; ++q) {
        double p1 = kNoValue, vm = kNoValue;
        const std::size_t bb = q / L, l = q % L;
        for (int g = 0; g < blk.nip; ++g) {
          const double* sg = &bs.sigma[((bb * blk.nip + g) * 3) * L];
          const double sig[6] = {sg[l], sg[L + l], 0, sg[2 * L + l], bs.shear[(bb * 2) * L + l],
                                 bs.shear[(bb * 2 + 1) * L + l]};
          consider(sig, blk.ids[q], p1, vm);
        }
        if (belly_here && s.belly.q == q) ss.belly_p1 = p1, ss.belly_vm = vm;
        if (att_here && s.att.q == q) ss.att_p1 = p1, ss.att_vm = vm;
      }
    }
  }
  s.t.push_back(st.time);
  s.goa.push_back(goa);
  s.stress.push_back(ss);
}

void ValveMonitor::finish(const solver::Solver& solver, const solver::RunResult& result) {
  Impl& s = *impl_;
  if (!s.started) return;
  record(solver);  // the final state, whatever the interval
  compute(result, true);
  write_files();
}

void ValveMonitor::compute(const solver::RunResult& result, bool complete) {
  Impl& s = *impl_;
  ValveMetrics& mt = s.metrics;
  mt.f_lo = spec_.f_lo;
  mt.f_hi = spec_.f_hi;
  mt.run_status = result.status;
  mt.run_message = result.message;
  mt.samples = static_cast<long long>(s.t.size());
  mt.end_time = s.t.empty() ? kNoValue : s.t.back();
  mt.complete = complete;
  // GOA history without unmeasured samples.
  // With both pressure curves, the gradient LVP - AP at the samples checks the opening.
  std::vector<double> tt, gg, grad;
  const bool check = spec_.lv_curve >= 0 && spec_.ao_curve >= 0;
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (std::isfinite(s.goa[i])) {
      tt.push_back(s.t[i]), gg.push_back(s.goa[i]);
      if (check)
        grad.push_back(spec_.pressures[spec_.lv_curve].eval(s.t[i]) - spec_.pressures[spec_.ao_curve].eval(s.t[i]));
    }
  mt.min_open = spec_.min_open;
  mt.times = opening_times(tt, gg, spec_.f_lo, spec_.f_hi, spec_.min_open, 0.02, grad);
  auto nearest = [&](double time) -> std::ptrdiff_t {
    if (!std::isfinite(time) || s.t.empty()) return -1;
    std::size_t best = 0;
    for (std::size_t i = 1; i < s.t.size(); ++i)
      if (std::fabs(s.t[i] - time) < std::fabs(s.t[best] - time)) best = i;
    return static_cast<std::ptrdiff_t>(best);
  };
  const std::ptrdiff_t iopen = nearest(mt.times.t_max);
  const std::ptrdiff_t iclose = nearest(std::isfinite(mt.times.t_closed) ? mt.times.t_closed : mt.times.t_regurgitant);
  mt.max_principal = {};
  mt.von_mises = {};
  for (std::size_t i = 0; i < s.stress.size(); ++i) {
    const StressSample& x = s.stress[i];
    if (std::isfinite(x.p1) && !(mt.max_principal.value >= x.p1)) mt.max_principal = {x.p1, x.p1_element, s.t[i]};
    if (std::isfinite(x.vm) && !(mt.von_mises.value >= x.vm)) mt.von_mises = {x.vm, x.vm_element, s.t[i]};
  }
  auto at = [&](std::ptrdiff_t i, StressPeak& p1, StressPeak& vm) {
    p1 = {};
    vm = {};
    if (i < 0 || s.stress.empty()) return;
    const StressSample& x = s.stress[i];
    p1 = {x.p1, x.p1_element, s.t[i]};
    vm = {x.vm, x.vm_element, s.t[i]};
  };
  at(iopen, mt.max_principal_at_opening, mt.von_mises_at_opening);
  at(iclose, mt.max_principal_at_closure, mt.von_mises_at_closure);
  mt.critical.clear();
  auto critical = [&](const char* name, deck::Id id, bool belly) {
    if (id == 0) return;
    CriticalPoint c;
    c.name = name;
    c.element = id;
    auto pick = [&](std::ptrdiff_t i) {
      PointStress p;
      if (i < 0 || s.stress.empty()) return p;
      const StressSample& x = s.stress[i];
      p.time = s.t[i];
      p.von_mises = belly ? x.belly_vm : x.att_vm;
      p.max_principal = belly ? x.belly_p1 : x.att_p1;
      return p;
    };
    c.at_max_opening = pick(iopen);
    c.at_closure = pick(iclose);
    mt.critical.push_back(c);
  };
  critical("belly", spec_.belly_element, true);
  critical("attachment", spec_.attachment_element, false);
}

void ValveMonitor::write_files() {
  Impl& s = *impl_;
  const ValveMetrics& mt = s.metrics;
  if (s.dir.empty() || s.write_failed) return;
  std::vector<Trace> traces;
  for (const deck::Curve& c : spec_.pressures) {
    Trace tr;
    tr.label = c.title;
    for (double x : s.t) {
      tr.t.push_back(x);
      tr.value.push_back(c.eval(x));
    }
    traces.push_back(std::move(tr));
  }
  try {
    namespace fs = std::filesystem;
    const fs::path d(s.dir);
    core::write_file_atomic((d / "goa.csv").string(), goa_csv(s.t, s.goa));
    core::write_file_atomic((d / "goa.svg").string(), goa_svg(s.t, s.goa, traces, spec_.title, mt.times));
    core::write_file_atomic((d / "goa_systole.svg").string(), goa_systole_svg(s.t, s.goa, spec_.title, mt.times));
    core::write_file_atomic((d / "valve_metrics.json").string(), metrics_json(mt));
  } catch (const std::exception& e) {
    s.write_failed = true;
    s.warnings.push_back(fmt::format("valve measures not written: {}", e.what()));
  }
}

}  // namespace valsalva::valve
