// How the pair loop's rows are shared among its threads: one of System's parts (system.hpp).
#pragma once
#include <vector>

#include "sedrock/dem/neighbor_list.hpp"

namespace sedrock::dem {

/// @brief The rows [bounds[t], bounds[t+1]) of thread t, balanced by work, not by particle count:
/// a dense base and a loose top of a settling pack would otherwise leave one thread waiting for
/// the other. Cost model per row: 1 per listed pair, 3 more per pair in contact at the last
/// evaluation (a contact costs several times an apart pair), 2 per particle. The split is redrawn
/// at each list build (the rows change only then) and kept in checkpoints: it decides the order in
/// which cross-range forces are summed, hence the last bits of a run.
struct ThreadSplit {
  std::vector<int> row_contacts;  ///< contacts per list row at the last evaluation (the cost model)
  std::vector<int> bounds;        ///< first row of each thread, and N (size threads + 1)
  long drawn_at_build = -1;       ///< the list build the split was drawn at

  /// The split of `n` rows of `list` among `nt` threads, redrawn only after a new list build or a
  /// change of `nt` or `n`.
  void update(int nt, int n, const NeighborList& list);
  /// The cost model follows a spatial sort of the grains (new row k was row perm[k]).
  void permute_rows(const std::vector<int>& perm);
};

}  // namespace sedrock::dem
