// Bucket search: the segments whose inflated bounding box contains each tracked node, found through
// a uniform grid of cells. Run from time to time (the caller decides when, from how far the nodes
// can have moved since); between searches the candidate lists are what the contact checks.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace valsalva::solver::contact {

class BucketSearch {
 public:
  struct Input {
    const double *x, *y, *z;                   ///< node positions (global node arrays)
    const std::int32_t* nodes;                 ///< tracked nodes (global indices)
    std::size_t node_count;
    const std::array<std::int32_t, 4>* seg;    ///< segments (global node indices)
    std::size_t seg_count;
    const double* inflate;                     ///< per segment: how far its box reaches out
  };
  /// Finds the candidates of every node (deterministic: in segment order, whatever `threads`).
  /// Segments that contain the node itself are never candidates. Buffers grow here only when a
  /// search finds more entries than any before (amortised: x 1.25).
  void run(const Input& in, int threads);

  const std::uint32_t* begin(std::size_t node) const { return cand_.data() + start_[node]; }
  const std::uint32_t* end(std::size_t node) const { return cand_.data() + start_[node + 1]; }
  std::size_t candidates() const { return start_.empty() ? 0 : start_[nodes_]; }
  std::size_t cells() const { return static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]; }
  long long searches() const { return searches_; }

 private:
  std::vector<double> box_;               // 6 per segment: inflated box at the search
  std::vector<std::uint32_t> cell_start_, cell_item_, start_, cand_;
  std::vector<std::uint32_t> fill_;       // cell fill cursors
  double lo_[3] = {0, 0, 0}, h_ = 1;
  int n_[3] = {1, 1, 1};
  long long searches_ = 0;
  std::size_t nodes_ = 0;
  template <class F>
  void cells_of_box(const double* b, F&& f) const;
  long cell_of(const double p[3]) const;
};

}  // namespace valsalva::solver::contact
