// The pair loop's thread split (thread_split.hpp).
#include "sedrock/dem/thread_split.hpp"

#include <cstddef>

namespace sedrock::dem {

void ThreadSplit::update(int nt, int n, const NeighborList& list) {
  if (row_contacts.size() != std::size_t(n)) row_contacts.assign(std::size_t(n), 0);
  if (bounds.size() == std::size_t(nt) + 1 && bounds.back() == n && drawn_at_build == list.builds) return;
  bounds.assign(std::size_t(nt) + 1, n);
  bounds[0] = 0;
  drawn_at_build = list.builds;
  if (nt == 1) return;
  const int* off = list.offsets.data();
  double total = 0;
  for (int i = 0; i < n; ++i) total += double(off[i + 1] - off[i]) + 3.0 * row_contacts[std::size_t(i)] + 2.0;
  double run = 0;
  int i = 0;
  for (int t = 1; t < nt; ++t) {
    const double share = total * t / nt;
    while (i < n && run < share) {
      run += double(off[i + 1] - off[i]) + 3.0 * row_contacts[std::size_t(i)] + 2.0;
      ++i;
    }
    bounds[std::size_t(t)] = i;
  }
}

void ThreadSplit::permute_rows(const std::vector<int>& perm) {
  if (row_contacts.size() != perm.size()) return;
  std::vector<int> b(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k) b[k] = row_contacts[std::size_t(perm[k])];
  row_contacts.swap(b);
}

}  // namespace sedrock::dem
