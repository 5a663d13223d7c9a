#pragma once
// The horizontal decomposition of a continuum grid over processes (docs/parallel.md,
// "Decomposed continuum"), without any communication library.
//
// A decomposed run keeps every field on the global grid and its global linear index
// (grid.hpp) in every process: each process computes only the columns of its block (a
// range per horizontal axis, the vertical whole), and before each stage that reads other
// columns it asks the Exchange for the ghost columns around its block, one or two deep
// (max_depth: the widest horizontal stencil, the fourth-difference dissipation of n, reads
// two columns on either side), corners included. Sums over columns are formed from
// per-column values added exactly (sum_over_columns: an integer accumulator, reduced over
// the processes in any order), so that the result is the same bit for bit for every process
// grid and thread count; maxima and integer counts are reduced in any order (they are
// exact too). Storage is therefore that of the whole grid in every
// process: the decomposition divides the work, not the memory.
//
// Exchange is the interface the engines call; Alone (one process) implements it with no
// communication, and shaken/mpi/exchange.hpp with MPI. It is an interface rather than a
// template parameter so that a decomposed solver is the same type (the same compiled
// code) as a single-process one: an engine is instantiated once per dimension and scheme,
// and its calls into Exchange are a few per step, not per cell.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "shaken/core/error.hpp"
#include "shaken/core/exact_sum.hpp"
#include "shaken/core/team.hpp"

namespace shaken::hydro {

/// A block of columns: [begin[a], end[a]) along horizontal axis a (axis 1 is [0, 1) on a
/// 2-D grid, both on a column).
struct Block {
  std::array<int, 2> begin{0, 0}, end{1, 1};
  int extent(int a) const noexcept { return end[a] - begin[a]; }
  friend bool operator==(const Block&, const Block&) = default;
};

/// The horizontal point counts of a grid as (nx, ny): (1, 1) for a column, (nx, 1) in 2-D.
template <class G>
std::array<int, 2> horizontal_counts(const G& g) noexcept {
  std::array<int, 2> n{1, 1};
  for (int a = 0; a < G::dim - 1; ++a) n[a] = g.count[a];
  return n;
}

/// The block of the process at `coords` in a process grid of `dims` over `counts`
/// columns: the contiguous shares of core/team.hpp's static_share along each axis.
inline Block block_of(std::array<int, 2> counts, std::array<int, 2> dims,
                      std::array<int, 2> coords) noexcept {
  Block b;
  for (int a = 0; a < 2; ++a) {
    const Share s = static_share(counts[a], coords[a], dims[a]);
    b.begin[a] = static_cast<int>(s.begin);
    b.end[a] = static_cast<int>(s.end);
  }
  return b;
}

/// The global column indices (x ny + y) of the columns within `ring` of block b
/// (periodically wrapped, corners included), ascending and without repeats; ring 0: the
/// block itself.
inline std::vector<std::size_t> columns_around(std::array<int, 2> counts, const Block& b, int ring) {
  std::vector<std::size_t> out;
  const auto span_of = [&](int a) {
    std::vector<int> v;
    const bool all = b.extent(a) + 2 * ring >= counts[a];
    for (int i = all ? 0 : b.begin[a] - ring; i < (all ? counts[a] : b.end[a] + ring); ++i)
      v.push_back((i % counts[a] + counts[a]) % counts[a]);
    return v;
  };
  for (int x : span_of(0))
    for (int y : span_of(1))
      out.push_back(static_cast<std::size_t>(x) * static_cast<std::size_t>(counts[1]) +
                    static_cast<std::size_t>(y));
  std::sort(out.begin(), out.end());
  return out;
}

/// What a decomposed engine needs from the processes it runs on. Every call is collective:
/// every process of the run makes the same calls in the same order.
class Exchange {
 public:
  virtual ~Exchange() = default;
  /// The horizontal point counts (nx, ny) and vertical points per column of the grid.
  virtual std::array<int, 2> counts() const noexcept = 0;
  virtual int nz() const noexcept = 0;
  /// The columns this process computes.
  virtual Block block() const noexcept = 0;
  /// Fills the ghost columns of each array (on the global grid, nz values per column) from
  /// the processes that own them: every column within `depth` (1 or max_depth) of the
  /// block along x and y, corners included.
  virtual void halo(std::span<double* const> arrays, int depth) = 0;
  static constexpr int max_depth = 2;
  /// halo(arrays, depth) in two halves, so that work reading only the block's own columns
  /// can run while the ghosts are on their way: begin starts the exchange, end completes
  /// it (no other call in between). By default begin does all of it.
  virtual void halo_begin(std::span<double* const> arrays, int depth) { halo(arrays, depth); }
  virtual void halo_end() {}
  /// Per-column arrays (`per_column` values per column, global column order): every
  /// process's owned entries copied to every process.
  virtual void share_columns(std::span<double* const> arrays, std::size_t per_column) = 0;
  /// Element-wise maximum, minimum and sum over the processes, in place (exact in any order).
  virtual void max(std::span<double> x) = 0;
  virtual void min(std::span<std::uint64_t> x) = 0;
  virtual void sum(std::span<std::uint64_t> x) = 0;
  /// True on every process if `b` is true on any (for decisions all must take together).
  virtual bool any(bool b) = 0;
};

/// Σ over the columns of every process of K per-column values (v[K c + k]; this process
/// fills its own columns, `mine`): exact and correctly rounded (core/exact_sum.hpp), so the
/// same bits for every process grid, thread count and order, and one reduction of
/// K × ExactSum::words integers whatever the number of columns.
template <std::size_t K>
std::array<double, K> sum_over_columns(Exchange& x, const std::vector<std::size_t>& mine, const double* v) {
  std::array<double, K> out;
  if (x.counts() == std::array<int, 2>{1, 1}) {  // a column: its value is the sum (+0 for -0)
    for (std::size_t k = 0; k < K; ++k) out[k] = v[k] + 0.0;
    return out;
  }
  std::array<ExactSum, K> acc;
  for (std::size_t c : mine)
    for (std::size_t k = 0; k < K; ++k) acc[k].add(v[K * c + k]);
  std::array<std::uint64_t, K * ExactSum::words> w;
  for (std::size_t k = 0; k < K; ++k) std::ranges::copy(acc[k].words_view(), w.begin() + static_cast<std::ptrdiff_t>(k * ExactSum::words));
  x.sum(w);
  for (std::size_t k = 0; k < K; ++k) {
    std::ranges::copy(std::span(w).subspan(k * ExactSum::words, ExactSum::words), acc[k].words_view().begin());
    out[k] = acc[k].value();
  }
  return out;
}

/// Throws InvalidParameter unless x divides a grid of g's dimensions (what every engine's
/// decompose checks first).
template <class G>
void require_same_grid(const Exchange& x, const G& g) {
  if (x.counts() != horizontal_counts(g) || x.nz() != g.nz())
    throw InvalidParameter("decomposition", "a grid of other dimensions", "this solver's grid");
}

/// One process: the whole grid is its block, and there is nothing to exchange.
class Alone final : public Exchange {
 public:
  Alone(std::array<int, 2> counts, int nz) noexcept : counts_(counts), nz_(nz) {}
  std::array<int, 2> counts() const noexcept override { return counts_; }
  int nz() const noexcept override { return nz_; }
  Block block() const noexcept override { return {{0, 0}, counts_}; }
  void halo(std::span<double* const>, int) override {}
  void share_columns(std::span<double* const>, std::size_t) override {}
  void max(std::span<double>) override {}
  void min(std::span<std::uint64_t>) override {}
  void sum(std::span<std::uint64_t>) override {}
  bool any(bool b) override { return b; }

 private:
  std::array<int, 2> counts_;
  int nz_;
};

}  // namespace shaken::hydro
