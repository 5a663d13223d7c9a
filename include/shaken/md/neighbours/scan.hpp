#pragma once
// The pair scan shared by the neighbour-search policies (physics.md §2.5): per-particle
// candidate lists, the structure-of-arrays scratch, the gather of cell members and the
// batched evaluation of pair times with the one pair kernel (md/pair_kernel.hpp).
//
// Each particle keeps its kCand earliest finite pair candidates (time, partner, partner's
// counter at prediction), sorted by time. They stay exact while the partner's counter is
// unchanged, so a stale-partner pop or a cell crossing does not need a full rescan of
// the 3^d cells: the owner's next event is the earliest valid candidate (plus its own
// cell/wall events, recomputed), and after a crossing only the newly entered slab of
// cells is scanned. If candidates were dropped for lack of room, the earliest dropped
// time is kept; a full rescan happens whenever the list cannot prove its minimum.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "shaken/core/vec.hpp"
#include "shaken/md/arch/simd.hpp"
#include "shaken/md/cells.hpp"
#include "shaken/md/pair_kernel.hpp"
#include "shaken/md/predict.hpp"
#include "shaken/md/trajectory.hpp"

namespace shaken::md {

/// What a scan reads of the simulator: the lazy particle states, their collision counters,
/// the current time and gravity.
template <int Dim>
struct Frame {
  const ParticleState<Dim>* ps;
  const std::uint32_t* cnt;
  double now;
  double g;
};

/// The periodic coordinates (axes 0 … PeriodicAxes − 1) of r into [0, L).
template <int PeriodicAxes, int Dim>
inline void wrap_into_box(Vec<Dim>& r, const CellList<Dim>& cells) noexcept {
  for (int a = 0; a < PeriodicAxes; ++a) {
    const double L = cells.length(a);
    if (r[a] < 0.0) r[a] += L;
    if (r[a] >= L) r[a] -= L;  // (two tests: -tiny + L may round to L)
  }
}

/// Candidates and scratch of the pair scan; PeriodicAxes: the axes that wrap (image shifts).
template <int Dim, int PeriodicAxes>
class PairScan {
 public:
  static constexpr int periodic_axes = PeriodicAxes;
  static constexpr int kCand = 8;
  struct Candidate {
    double t;
    std::int32_t j;
    std::uint32_t cj;
  };


  void resize(std::size_t n_particles) {
    cand_.assign(n_particles * kCand, Candidate{never, 0, 0});
    ncand_.assign(n_particles, 0);
    dropped_.assign(n_particles, never);
  }
  /// Forgets i's candidates (before a full rescan).
  void reset(int i) noexcept {
    ncand_[i] = 0;
    dropped_[i] = never;
  }
  /// Drops i's candidates whose partner has changed from the front; returns the earliest
  /// valid one, nullptr if there is none.
  const Candidate* front(int i, const std::uint32_t* cnt) noexcept {
    Candidate* c = &cand_[static_cast<std::size_t>(i) * kCand];
    int n = ncand_[i];
    int first = 0;
    while (first < n && cnt[c[first].j] != c[first].cj) ++first;
    if (first > 0) {
      for (int k = first; k < n; ++k) c[k - first] = c[k];
      n -= first;
      ncand_[i] = static_cast<std::uint8_t>(n);
    }
    return n > 0 ? c : nullptr;
  }
  /// Whether i's earliest valid candidate `c` (front()) is provably its earliest pair event:
  /// false if a dropped candidate may come first (then i needs a full rescan).
  bool proven(int i, const Candidate* c) const noexcept {
    return !(dropped_[i] < never && (c == nullptr || c->t > dropped_[i]));
  }
  /// Pass 1's results: member m's particle index, cell ordinal, and the image shift of
  /// the cell with ordinal k along periodic axis a.
  const std::int32_t* gathered() const noexcept { return scratch_j_.data(); }
  const std::int32_t* gathered_cells() const noexcept { return scratch_f_.data(); }
  double shift(int a, int k) const noexcept { return shifts_[a][k]; }
  std::size_t memory_bytes() const noexcept {
    return cand_.capacity() * sizeof(Candidate) + ncand_.capacity() + dropped_.capacity() * 8;
  }

  // Scan in two passes: first gather every neighbour's relative position (before its
  // flight), velocity and flight time into structure-of-arrays scratch (walking the cell
  // lists), then evaluate all pairs in batches with the pair kernel (pair_kernel.hpp),
  // then insert the finite ones in scan order.
  static constexpr int kFields = 2 * Dim + 2;  // dr0 (Dim), v (Dim), dt, tau
  // Pass 1: indices and image shifts of the members of the cells that `for_cells` visits,
  // into scratch_j_ (member), scratch_f_ (cell ordinal) and shifts_ (per axis and ordinal;
  // the last two only with Shifts).
  // The first CellList::slots members of every cell are read from its slot record without
  // branches (a cell rarely holds more), so the end of a short list is neither a
  // mispredicted jump nor a chain of dependent loads; entries past a list's end are written
  // but not counted. Returns the number gathered.
  template <bool Shifts = true, class CellsOf>
  std::size_t gather_cells(const CellList<Dim>& cells, CellsOf&& for_cells) {
    std::size_t n = 0, cap = scratch_cap_;
    std::int32_t* js = scratch_j_.data();
    std::int32_t* ks = scratch_f_.data();
    int ncells = 0;
    const auto reserve = [&](std::size_t need) {
      if (need > cap) {
        grow_scratch(need);
        cap = scratch_cap_;
        js = scratch_j_.data();
        ks = scratch_f_.data();
      }
    };
    // room for every cell's S-entry block: cap >= n + S × (cells still to come) holds
    // throughout (a block adds at most S; an overflowing cell restores it)
    constexpr int S = CellList<Dim>::slots;
    constexpr std::size_t all_blocks = CellList<Dim>::n_neighbours * S;
    reserve(all_blocks);
    for_cells([&](int flat, const Vec<Dim>& shift) {
      const int k = ncells++;
      // one scalar at a time: a vector copy of the callee's freshly stored shift is a
      // store-forwarding stall (~20 % of a scan)
      // (with walls the vertical shift is always 0 and is neither stored nor applied)
      if constexpr (Shifts)
        for (int a = 0; a < periodic_axes; ++a) shifts_[a][k] = shift[a];
      // the record as one 16-byte block (members first, then the -1 padding): its count is
      // the number of non-negative entries
      static_assert(S == 4);
      const typename CellList<Dim>::Slots& first = cells.first(flat);
      std::memcpy(js + n, first.data(), sizeof(first));
      if constexpr (Shifts) std::fill_n(ks + n, S, static_cast<std::int32_t>(k));
      n += static_cast<std::size_t>(arch::count_non_negative4(first.data()));
      if (first[S - 1] >= 0) [[unlikely]] {
        for (int j = cells.next(first[S - 1]); j >= 0; j = cells.next(j)) {
          reserve(n + 1);
          js[n] = j;
          if constexpr (Shifts) ks[n] = k;
          ++n;
        }
        reserve(n + all_blocks);
      }
    });
    return n;
  }

  // Pass 2: each of the n neighbours js[m]'s position relative to i (before its flight;
  // image(m, axis, raw difference) applies the periodic image), velocity and flight time,
  // in structure-of-arrays scratch; then every pair time with pair_times() (xsimd batches,
  // the kernel of pair_time()); then the finite ones inserted in scan order.
  template <class Image>
  void evaluate_pairs(int i, std::size_t n, const std::int32_t* js, const Frame<Dim>& f,
                      Image&& image) {
    if (n > scratch_cap_) grow_scratch(n);
    const ParticleState<Dim>& p = f.ps[i];
    const double now = f.now, g = f.g;
    const std::size_t cap = scratch_cap_;
    // i's candidate list is needed after the pair times: its cache line is fetched now
    __builtin_prefetch(&cand_[static_cast<std::size_t>(i) * kCand], 1);
    double* buf = scratch_.data();
    const ParticleState<Dim>* ps = f.ps;
    for (std::size_t m = 0; m < n; ++m) {
      const ParticleState<Dim>& q = ps[js[m]];
      for (int a = 0; a < Dim; ++a) {
        buf[a * cap + m] = image(m, a, p.r[a] - q.r[a]);
        buf[(Dim + a) * cap + m] = q.v[a];
      }
      buf[2 * Dim * cap + m] = now - q.t;
    }
    double* taus = buf + (2 * Dim + 1) * cap;
    double pv[Dim];
    for (int a = 0; a < Dim; ++a) pv[a] = p.v[a];
    pair_times<Dim>(buf, cap, n, pv, g, taus);
    // Compact the finite ones (branch-free), then insert them in scan order with the list
    // length and the dropped bound held in registers.
    std::int32_t* fin = scratch_f_.data();  // (pass 1's cell ordinals are no longer needed)
    std::size_t nf = 0;
    for (std::size_t m = 0; m < n; ++m) {
      fin[nf] = static_cast<std::int32_t>(m);
      nf += ((taus[m] < never) & (js[m] != i)) ? 1 : 0;  // i itself: never a candidate
    }
    if (nf == 0) return;
    Candidate* c = &cand_[static_cast<std::size_t>(i) * kCand];
    const std::uint32_t* cnt = f.cnt;
    int nc = ncand_[i];
    double dropped = dropped_[i];
    for (std::size_t k = 0; k < nf; ++k) {
      const std::size_t m = static_cast<std::size_t>(fin[k]);
      const double t = now + taus[m];
      if (nc == kCand) {
        if (!(t < c[nc - 1].t)) {
          if (t < dropped) dropped = t;
          continue;
        }
        if (c[nc - 1].t < dropped) dropped = c[nc - 1].t;
        --nc;
      }
      int q = nc;
      while (q > 0 && t < c[q - 1].t) {
        // Field by field: a 16-byte copy of an entry just stored in pieces is a
        // store-forwarding stall.
        c[q].t = c[q - 1].t;
        c[q].j = c[q - 1].j;
        c[q].cj = c[q - 1].cj;
        --q;
      }
      c[q] = Candidate{t, js[m], cnt[js[m]]};
      ++nc;
    }
    ncand_[i] = static_cast<std::uint8_t>(nc);
    dropped_[i] = dropped;
  }


 private:
  void grow_scratch(std::size_t need) {
    std::size_t cap = std::max<std::size_t>(64, 2 * scratch_cap_);
    while (cap < need) cap *= 2;
    std::vector<double> s(kFields * cap);
    for (int f = 0; f < kFields; ++f)
      std::copy_n(scratch_.data() + f * scratch_cap_, scratch_cap_, s.data() + f * cap);
    scratch_ = std::move(s);
    scratch_j_.resize(cap);
    scratch_f_.resize(cap);
    scratch_cap_ = cap;
  }

  std::vector<Candidate> cand_;
  std::vector<std::uint8_t> ncand_;
  std::vector<double> dropped_;
  std::vector<double> scratch_;  // kFields arrays of scratch_cap_ doubles
  std::vector<std::int32_t> scratch_j_, scratch_f_;
  std::size_t scratch_cap_ = 0;
  // gather_cells: image shifts per axis and cell ordinal (with walls the vertical row is
  // never written and stays 0, which the neighbour lists rely on)
  double shifts_[Dim][CellList<Dim>::n_neighbours] = {};
};

}  // namespace shaken::md
