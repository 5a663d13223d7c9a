#pragma once
// Scheme M's engine (muscl/engine.hpp) over processes (hydro/partition.hpp): its own columns,
// the exchange of the conserved fields around them, the gather of the state, the horizontal
// column faces, and the floors, wall stresses and finite check reduced over the processes
// exactly (docs/parallel.md, "Decomposed continuum").

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <memory>
#include <span>
#include <string>

#include "shaken/hydro/muscl/engine.hpp"

namespace shaken::hydro::muscl {

#define SHAKEN_MUSCL_TEMPLATE                                                               \
  template <int D, class Model, SchemeStepper Stepper, simd::Lanes Width, class Policies>
#define SHAKEN_MUSCL MusclEngine<D, Model, Stepper, Width, Policies>

SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::decompose(std::shared_ptr<Exchange> x) {
  require_same_grid(*x, grid_);
  comm_ = std::move(x);
  mine_ = columns_around(comm_->counts(), comm_->block(), 0);
  near1_ = columns_around(comm_->counts(), comm_->block(), 1);
  near2_ = columns_around(comm_->counts(), comm_->block(), Exchange::max_depth);
  ring2_.clear();
  std::set_difference(near2_.begin(), near2_.end(), mine_.begin(), mine_.end(), std::back_inserter(ring2_));
}

SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::gather_fields() {
  std::array<double*, nf> a{};
  for (int f = 0; f < nf; ++f) a[f] = st_.fields[f].data();
  comm_->share_columns(a, static_cast<std::size_t>(grid_.nz()));
}

SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::halo_begin(std::array<Array, nf>& U, int depth) {
  std::array<double*, nf> a{};
  for (int f = 0; f < nf; ++f) a[f] = U[f].data();
  comm_->halo_begin(a, depth);
}

SHAKEN_MUSCL_TEMPLATE
WallStress SHAKEN_MUSCL::mean_walls() {
  const auto s = sum_over_columns<2>(*comm_, mine_, walls_.data());
  const double nc = static_cast<double>(cols_.size());
  return {s[0] / nc, s[1] / nc};
}

/// The faces along horizontal axis A of this process's columns: on each line of its block
/// along A (positions b ... e - 1), the faces j = b ... e (face j between positions j - 1 and
/// j, periodic), each as batches over the heights, and as soon as the faces on both sides of
/// a column are known, its divergence (the left face's flux added first, as on a line). The
/// threads share the lines; a 2-D grid's block has one line, cut into one segment per
/// thread (the face between two segments computed by both, with the same bits: a face's
/// batches run over its heights only).
SHAKEN_MUSCL_TEMPLATE
template <int A, DivergenceInto Into>
void SHAKEN_MUSCL::column_faces() {
  static_assert(A < vz);
  const std::array<int, 2> counts = horizontal_counts(grid_);
  const Block blk = comm_->block();
  const int m = counts[A], nz = grid_.nz();
  constexpr int O = 1 - A;  // the other horizontal axis ([0, 1) on a 2-D grid)
  const double h = grid_.spacing[A], inv_h = 1.0 / h;
  const auto base_at = [&](int p, int o) {
    const int q = (p % m + m) % m;
    const int c = A == 0 ? q * counts[1] + o : o * counts[1] + q;
    return cols_[static_cast<std::size_t>(c)].base;
  };
  const LB arrays = cell_view(0);  // (smoothing may have swapped the arrays: taken here)
  const int len = blk.extent(A), lines = blk.extent(O);
  const int pieces = lines >= team_.size() ? 1 : team_.size();
  const bool reuse = pieces == 1 && blk.begin[A] == 0 && blk.end[A] == m;  // face m is face 0
  const std::ptrdiff_t units = static_cast<std::ptrdiff_t>(lines) * pieces;
  team_.run(units > 1, [&](Team::Member& mem) {
    auto& planes = scratch_[static_cast<std::size_t>(mem.index())].planes;
    LB pb = arrays;
    const Share us = mem.share(units);
    for (std::ptrdiff_t u = us.begin; u < us.end; ++u) {
      const int o = blk.begin[O] + static_cast<int>(u / pieces);
      const Share seg = static_share(len, static_cast<int>(u % pieces), pieces);
      const int j0 = blk.begin[A] + static_cast<int>(seg.begin), j1 = blk.begin[A] + static_cast<int>(seg.end);
      if (j0 == j1) continue;
      int prev = -1;
      for (int j = j0; j <= j1; ++j) {
        int slot = 0;
        if (!(reuse && j == j1)) {
          slot = j == j0 ? 0 : (prev == 1 ? 2 : 1);
          const std::size_t base[4] = {base_at(j - 2, o), base_at(j - 1, o), base_at(j, o),
                                       base_at(j + 1, o)};
          for (int f = 0; f < nf; ++f) pb.flux[f] = planes[static_cast<std::size_t>(slot)][f].data();
          call_faces<A>(pb, base, 0, nz, h);
        }
        if (j > j0) {
          const std::size_t cell = base_at(j - 1, o);
          for (int f = 0; f < nf; ++f)
            add_face_divergence<Into>(rhs_[f].data() + cell, nz, planes[static_cast<std::size_t>(prev)][f].data(),
                                      planes[static_cast<std::size_t>(slot)][f].data(), inv_h);
        }
        prev = slot;
      }
    }
  });
}

SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::apply_floors() {
  const auto& mc = prm_.muscl;
  const int nz = grid_.nz();
  // column by column (each floor reads and writes its own column only), per thread
  std::vector<std::array<FloorHits, 2>> part(static_cast<std::size_t>(team_.size()));
  for_columns(mine_, [&](int t, std::size_t c) {
    auto& [d, tf] = part[static_cast<std::size_t>(t)];
    const std::size_t b = cols_[c].base;
    const ColumnFloor r = column_density_floor<D>(st_.fields, b, nz, mc.density_floor,
                                                  mc.temperature_floor, cv_, conserve_floor_mass_);
    d.add(r.hits);
    floor_cols_[2 * c] = r.added;
    floor_cols_[2 * c + 1] = r.returned;
    tf.add(temperature_floor<D>(st_.fields, b, b + static_cast<std::size_t>(nz), mc.temperature_floor, cv_));
  });
  FloorHits dens, temp;
  for (const auto& [d, tf] : part) {
    dens.add(d);
    temp.add(tf);
  }
  // counts exact in any order; the first cells the lowest indices; the mass summed exactly
  std::array<std::uint64_t, 2> count{dens.count, temp.count}, first{dens.first, temp.first};
  comm_->sum(count);
  comm_->min(first);
  if (count[0] > 0) {
    kernels::note_first(diag_.density_floor, st_.time, static_cast<std::size_t>(first[0]));
    diag_.density_floor.count += count[0];
    const auto fm = sum_over_columns<2>(*comm_, mine_, floor_cols_.data());
    floor_mass_.added += fm[0];
    floor_mass_.returned += fm[1];
  }
  if (count[1] > 0) {
    kernels::note_first(diag_.negative_T, st_.time, static_cast<std::size_t>(first[1]));
    diag_.negative_T.count += count[1];
  }
}

/// A non-finite value in any process's columns: the state gathered, so that every process
/// finds the same first one (field order, then index order), records it and throws.
SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::check_finite() {
  std::vector<char> bad_in(static_cast<std::size_t>(team_.size()), 0);  // per thread
  const auto nz = static_cast<std::size_t>(grid_.nz());
  for_columns(mine_, [&](int t, std::size_t c) {
    bool b = false;
    for (int f = 0; f < nf; ++f)
      for (std::size_t i = cols_[c].base, e = i + nz; i < e; ++i) b = b || !std::isfinite(st_.fields[f][i]);
    if (b) bad_in[static_cast<std::size_t>(t)] = 1;
  });
  const bool bad_here = std::find(bad_in.begin(), bad_in.end(), 1) != bad_in.end();
  if (!comm_->any(bad_here)) return;
  gather_fields();
  const kernels::NonFinite bad = kernels::first_non_finite(st_.fields, grid_.size());
  if (!bad.found) return;
  kernels::record_non_finite(diag_, bad, st_.time);
  if (prm_.stop_on_fault)
    throw SolverFault("shaken::hydro: non-finite conserved field " + std::to_string(bad.field) +
                      " at cell " + std::to_string(bad.cell) + " at t = " +
                      std::to_string(st_.time) + ", step " + std::to_string(st_.steps));
}

#undef SHAKEN_MUSCL
#undef SHAKEN_MUSCL_TEMPLATE

}  // namespace shaken::hydro::muscl
