// The valve monitor: a run observer that samples GOA(t) and the leaflet stresses during a run and
// writes valve_metrics.json, goa.csv, goa.svg and goa_systole.svg into the run's folder (kept
// valid while it runs).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "parser/deck.hpp"
#include "solver/run.hpp"
#include "valve/metrics.hpp"

namespace valsalva::valve {

/// What the monitor measures, from *VALSALVA_VALVE (docs/valve.md).
struct MonitorSpec {
  std::vector<deck::Id> free_edge;  ///< node ids, commissure to commissure
  deck::Id leaflet_part = 0;
  Sector sector;
  double sample_interval = 0.001;   ///< s (0: every step)
  deck::Id belly_element = 0, attachment_element = 0;  ///< 0: not reported
  double f_lo = 0.05, f_hi = 0.90;
  double min_open = 0.05;           ///< cm^2: a smaller largest GOA is not an opening
  std::vector<deck::Curve> pressures;  ///< LV and aortic pressure curves, for the plot (titles = labels)
  int lv_curve = -1, ao_curve = -1;    ///< their places in `pressures` (-1: not given); both: the gradient check
  std::string title;
};

/// Reads the deck's *VALSALVA_VALVE and checks what it refers to. Without the keyword and with
/// `force` (valsalva run --valve), uses a node set whose title starts with "free edge" and the part
/// titled "leaflet". Returns "" on success, else the error ("file:line: error: ..." where the deck
/// has a location).
std::string monitor_spec(const deck::Deck& deck, bool force, MonitorSpec& out);

class ValveMonitor : public solver::RunObserver {
 public:
  explicit ValveMonitor(MonitorSpec spec);
  ~ValveMonitor() override;

  void start(const solver::Model& model, const std::string& out_dir) override;
  /// 0: the run calls sample() at every step and the monitor keeps its own interval, so that it
  /// does not depend on how the run spaces its calls; the final state is taken in finish().
  double sample_interval() const override { return 0; }
  void sample(const solver::Solver& solver) override;
  void finish(const solver::Solver& solver, const solver::RunResult& result) override;

  /// Sample times (s) and GOA (cm^2) so far.
  const std::vector<double>& times() const;
  const std::vector<double>& goa_cm2() const;
  /// The measures as last written (complete after finish()).
  const ValveMetrics& metrics() const;
  /// Problems met (unmapped ids, files that could not be written); empty if none.
  const std::vector<std::string>& warnings() const;

 private:
  struct Impl;
  void record(const solver::Solver& solver);
  void compute(const solver::RunResult& result, bool complete);
  void write_files();
  MonitorSpec spec_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace valsalva::valve
