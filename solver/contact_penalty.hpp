// Penalty contact between surfaces: node-to-segment with closest-point projection, Coulomb friction
// (elastic trial spring limited by mu F_n), normal viscous damping, bucket search with a re-search
// interval from the nodes' speed. Single surface, surface to surface (symmetric: both sides
// tracked) and nodes to surface (one way).
#pragma once

#include <string>
#include <vector>

#include "solver/contact.hpp"
#include "solver/contact_search.hpp"
#include "solver/contact_surface.hpp"

namespace valsalva::solver::contact {

struct PenaltyOptions {
  deck::Id id = 0;
  std::string keyword, title;
  enum class Kind { SingleSurface, SurfaceToSurface, NodesToSurface } kind = Kind::SurfaceToSurface;
  double fs = 0, fd = 0, dc = 0;  ///< mu = FSF (FD + (FS - FD) exp(-DC |v_t|))
  double fsf = 1;
  double fricsf = 1;              ///< tangential spring stiffness / normal penalty stiffness
  double vdc = 0;                 ///< normal damping, percent of critical
  double birth = 0, death = 1e20;
  int soft = 0;                   ///< 0: penalty from the bulk modulus; 1: also from mass and step
  double sofscl = 0.1;
  double dtstif = 0;              ///< SOFT = 1 step (0: the first step of the run)
  int penopt = 1;                 ///< 0/1: min(tracked node, segment); 2: segment; 3: tracked node
  int bsort = 0;                  ///< search at least every BSORT cycles (0: from the speeds only)
};

class PenaltyContact final : public Interaction {
 public:
  /// `a` tracked side (SURFA), `b` reference side (SURFB; unused for a single surface).
  PenaltyContact(const Model& m, PenaltyOptions o, Surface a, Surface b);
  void add_forces(const Model& m, State& s, double t, double dt, int threads, double& energy) override;
  std::string describe() const override;
  deck::Id id() const override { return o_.id; }
  InteractionResultants resultants() const override { return res_; }

  std::size_t tracked_nodes() const;   ///< over all passes
  long long searches() const;          ///< bucket searches so far (all passes)
  std::size_t candidates() const;      ///< candidate pairs of the last search

 private:
  struct Pass {
    const Surface* slave = nullptr;
    const Surface* master = nullptr;
    bool swap_sides = false;  // the second pass of a symmetric contact tracks SURFB
    std::vector<std::int32_t> node, local;  // tracked nodes: global and interface-local indices
    std::vector<double> half, kn;
    std::vector<std::array<std::int32_t, 4>> seg_local;
    std::vector<double> range, inflate, box;
    double max_half = 0, tiny = 0;
    BucketSearch search;
    std::vector<std::int32_t> hit;      // per tracked node: segment in contact, -1 none
    std::vector<double> w, f, pen;      // weights (4), force on the node (3), penetration
    std::vector<double> ft, nprev;      // friction force and contact normal of the last step (3 each)
  };
  void init_pass(Pass& p, const Surface& slave, const Surface& master);
  void reset();
  void search(const State& s, int threads);
  void segment_boxes(Pass& p, const State& s, int threads);
  void track(Pass& p, std::size_t i, const State& s, double dt);

  PenaltyOptions o_;
  Surface a_, b_;
  std::vector<Pass> passes_;
  std::vector<std::int32_t> nodes_;   // interface nodes (global, ascending)
  std::vector<double> fc_, fc_old_;   // 3 per interface node: this step's and last step's forces
  double margin_ = 0, drift_ = 0;
  bool searched_ = false;
  long long cycles_since_search_ = 0;
  double dtc_ = 0;                    // SOFT = 1 step
  bool cleared_ = true;
  InteractionResultants res_;
};

}  // namespace valsalva::solver::contact
