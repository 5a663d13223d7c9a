#pragma once
// Scheme M's engine (muscl/engine.hpp) over processes (hydro/partition.hpp): its own columns,
// the exchange of the conserved fields around them, the gather of the state, the horizontal
// column faces, and the floors, wall stresses and finite check summed over the processes in
// global column order (docs/parallel.md, "Decomposed continuum").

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
  double* w = walls_.data();
  comm_->share_columns(std::span<double* const>(&w, 1), 2);
  WallStress m;
  for (std::size_t c = 0; c < cols_.size(); ++c) {
    m.plate += walls_[2 * c];
    m.ceiling += walls_[2 * c + 1];
  }
  m.plate /= static_cast<double>(cols_.size());
  m.ceiling /= static_cast<double>(cols_.size());
  return m;
}

/// The faces along horizontal axis A of this process's columns: on each line of its block
/// along A (positions b ... e - 1), the faces j = b ... e (face j between positions j - 1 and
/// j, periodic), each as batches over the heights, and as soon as the faces on both sides of
/// a column are known, its divergence (the left face's flux added first, as on a line).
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
  LB pb{};  // the grid's arrays themselves (smoothing may have swapped them: taken here)
  pb.buf[LB::kN] = cf_.n.data();
  for (int b = 0; b < D; ++b) pb.buf[LB::kU + b] = cf_.u[b].data();
  pb.buf[LB::kT] = cf_.T.data();
  pb.buf[LB::kMu] = cf_.mu.data();
  pb.buf[LB::kLam] = cf_.lam.data();
  pb.buf[LB::kKap] = cf_.kap.data();
  for (int b = 0; b < D; ++b)
    for (int c = 0; c < D; ++c) pb.grad[b][c] = cf_.grad[b][c].data();
  const bool whole = blk.begin[A] == 0 && blk.end[A] == m;  // face m is face 0
  for (int o = blk.begin[O]; o < blk.end[O]; ++o) {
    int prev = -1;
    for (int j = blk.begin[A]; j <= blk.end[A]; ++j) {
      int slot = 0;
      if (!(whole && j == blk.end[A])) {
        slot = j == blk.begin[A] ? 0 : (prev == 1 ? 2 : 1);
        const std::size_t base[4] = {base_at(j - 2, o), base_at(j - 1, o), base_at(j, o),
                                     base_at(j + 1, o)};
        for (int f = 0; f < nf; ++f) pb.flux[f] = planes_[static_cast<std::size_t>(slot)][f].data();
        call_faces<A>(pb, base, 0, nz, h);
      }
      if (j > blk.begin[A]) {
        const std::size_t cell = base_at(j - 1, o);
        for (int f = 0; f < nf; ++f)
          add_face_divergence<Into>(rhs_[f].data() + cell, nz, planes_[static_cast<std::size_t>(prev)][f].data(),
                              planes_[static_cast<std::size_t>(slot)][f].data(), inv_h);
      }
      prev = slot;
    }
  }
}

SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::apply_floors() {
  const auto& mc = prm_.muscl;
  const int nz = grid_.nz();
  FloorHits dens, temp;
  for (std::size_t c : mine_) {
    const ColumnFloor r = column_density_floor<D>(st_.fields, cols_[c].base, nz, mc.density_floor,
                                                  mc.temperature_floor, cv_, conserve_floor_mass_);
    dens.add(r.hits);
    floor_cols_[2 * c] = r.added;
    floor_cols_[2 * c + 1] = r.returned;
  }
  for (std::size_t c : mine_) {
    const std::size_t b = cols_[c].base;
    temp.add(temperature_floor<D>(st_.fields, b, b + static_cast<std::size_t>(nz), mc.temperature_floor, cv_));
  }
  // counts exact in any order; the first cells the lowest indices; the mass in column order
  std::array<std::uint64_t, 2> count{dens.count, temp.count}, first{dens.first, temp.first};
  comm_->sum(count);
  comm_->min(first);
  if (count[0] > 0) {
    kernels::note_first(diag_.density_floor, st_.time, static_cast<std::size_t>(first[0]));
    diag_.density_floor.count += count[0];
    double* fm = floor_cols_.data();
    comm_->share_columns(std::span<double* const>(&fm, 1), 2);
    for (std::size_t c = 0; c < cols_.size(); ++c) {
      floor_mass_.added += floor_cols_[2 * c];
      floor_mass_.returned += floor_cols_[2 * c + 1];
    }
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
  bool bad_here = false;
  for (int f = 0; f < nf && !bad_here; ++f)
    for_my_cells([&](std::size_t i) { bad_here = bad_here || !std::isfinite(st_.fields[f][i]); });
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
