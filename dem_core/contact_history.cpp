#include "dem_core/parallel.hpp"
#include "dem_core/contact_history.hpp"

#include <algorithm>

namespace regoseis::dem {

void ContactMemory::resize(std::size_t n, bool friction) {
  const std::size_t ns = friction ? n : 0;
  sx.assign(ns, 0.0);
  sy.assign(ns, 0.0);
  sz.assign(ns, 0.0);
}

bool ContactMemory::active(std::size_t k) const {
  return !sx.empty() && (sx[k] != 0.0 || sy[k] != 0.0 || sz[k] != 0.0);
}

void ContactHistory::permute_grains(const std::vector<std::int32_t>& order) {
  for (auto& w : walls) {
    w.for_each_array([&order](PairArray& a) {
      if (a.empty()) return;
      const auto copy = a;
      for (std::size_t k = 0; k < order.size(); ++k) a[k] = copy[order[k]];
    });
  }
}

void transfer_pair_memory(const std::vector<std::int64_t>& old_ids, const NeighborList& old_list,
                          const ContactMemory& old_memory, const ParticleStore& p,
                          const NeighborList& new_list, ContactMemory& new_memory, bool friction) {
  new_memory.resize(new_list.pairs(), friction);
  if (old_memory.size() == 0 || old_list.pairs() == 0) return;

  // Index the old active contacts by their lower grain id (ids are 0..N-1):
  // a contact is found by scanning the few records of one grain.
  struct Record {
    std::int64_t other;  // id of the partner
    bool flipped;        // the lower id was the pair's j
    std::size_t q;       // old pair index
  };
  const std::size_t n = old_ids.size();
  std::vector<std::int32_t> start(n + 1, 0);
  std::vector<Record> rec;
  const auto old_n = static_cast<std::int32_t>(old_list.offsets.size()) - 1;
  for (std::int32_t i = 0; i < old_n; ++i)
    for (std::int32_t q = old_list.offsets[i]; q < old_list.offsets[i + 1]; ++q)
      if (old_memory.active(q)) ++start[std::min(old_ids[i], old_ids[old_list.partner[q]]) + 1];
  for (std::size_t k = 0; k < n; ++k) start[k + 1] += start[k];
  rec.resize(start[n]);
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  for (std::int32_t i = 0; i < old_n; ++i)
    for (std::int32_t q = old_list.offsets[i]; q < old_list.offsets[i + 1]; ++q) {
      if (!old_memory.active(q)) continue;
      const std::int64_t a = old_ids[i], b = old_ids[old_list.partner[q]];
      const std::int64_t lo = std::min(a, b);
      rec[fill[lo]++] = Record{a == lo ? b : a, a != lo, static_cast<std::size_t>(q)};
    }
  if (rec.empty()) return;

  const auto new_n = static_cast<std::int32_t>(new_list.offsets.size()) - 1;
#pragma omp parallel for schedule(static) if (new_n >= kMinParallelItems)
  for (std::int32_t i = 0; i < new_n; ++i) {
    for (std::int32_t q = new_list.offsets[i]; q < new_list.offsets[i + 1]; ++q) {
      const std::int64_t a = p.id[i], b = p.id[new_list.partner[q]];
      const std::int64_t lo = std::min(a, b), hi = std::max(a, b);
      const bool new_flipped = a != lo;
      for (std::int32_t r = start[lo]; r < start[lo + 1]; ++r) {
        if (rec[r].other != hi) continue;
        // Vectors are "of i relative to j": they change sign when i and j swap.
        const double sign = rec[r].flipped == new_flipped ? 1.0 : -1.0;
        const std::size_t o = rec[r].q;
        if (friction) {
          new_memory.sx[q] = sign * old_memory.sx[o];
          new_memory.sy[q] = sign * old_memory.sy[o];
          new_memory.sz[q] = sign * old_memory.sz[o];
        }
        break;
      }
    }
  }
}

}  // namespace regoseis::dem
