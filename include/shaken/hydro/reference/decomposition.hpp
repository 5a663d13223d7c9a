#pragma once
// Scheme R's engine (reference/engine.hpp) over processes (hydro/partition.hpp): its own
// columns, the ghost-column exchanges, the gather of the state, and the sums formed from
// per-column values, summed exactly over the processes (sum_over_columns).

#include "shaken/hydro/reference/engine.hpp"

namespace shaken::hydro::detail {

#define SHAKEN_REF_TEMPLATE template <int D, class Model, simd::Lanes Width>
#define SHAKEN_REF ReferenceEngine<D, Model, Width>

SHAKEN_REF_TEMPLATE
void SHAKEN_REF::decompose(std::shared_ptr<Exchange> x) {
  require_same_grid(*x, grid_);
  comm_ = std::move(x);
  mine_ = columns_around(comm_->counts(), comm_->block(), 0);
  near_ = columns_around(comm_->counts(), comm_->block(), 1);
}

SHAKEN_REF_TEMPLATE
void SHAKEN_REF::gather_fields() {
  std::array<double*, nf> a{};
  for (int f = 0; f < nf; ++f) a[f] = st_.fields[f].data();
  comm_->share_columns(a, static_cast<std::size_t>(grid_.nz()));
}

/// Empty arrays (a switched-off term's) are left out.
SHAKEN_REF_TEMPLATE
void SHAKEN_REF::halo(std::pair<int, int> fields, std::span<Array* const> more, int depth) {
  std::array<double*, nf + ntau + 2 * D + 2> a{};
  std::size_t k = 0;
  for (int f = fields.first; f <= fields.second; ++f) a[k++] = st_.fields[f].data();
  for (Array* x : more)
    if (!x->empty()) a[k++] = x->data();
  comm_->halo(std::span<double* const>(a.data(), k), depth);
}

SHAKEN_REF_TEMPLATE
std::span<Array* const> SHAKEN_REF::pass_a_arrays() {
  std::size_t k = 0;
  for (auto& t : tau_) pass_a_arrays_[k++] = &t;
  for (auto& q : q_) pass_a_arrays_[k++] = &q;
  pass_a_arrays_[k++] = &p_;
  pass_a_arrays_[k++] = &lamh_;
  return {pass_a_arrays_.data(), k};
}

SHAKEN_REF_TEMPLATE
std::pair<std::uint64_t, std::size_t> SHAKEN_REF::over_processes(std::pair<std::uint64_t, std::size_t> x) const {
  std::uint64_t h = x.first, f = x.second;
  comm_->sum(std::span<std::uint64_t>(&h, 1));
  comm_->min(std::span<std::uint64_t>(&f, 1));
  return {h, static_cast<std::size_t>(f)};
}

SHAKEN_REF_TEMPLATE
std::pair<double, double> SHAKEN_REF::sum_walls() const {
  const auto s = sum_over_columns<2>(*comm_, mine_, walls_.data());
  return {s[0], s[1]};
}

SHAKEN_REF_TEMPLATE
WallStress SHAKEN_REF::wall_stress() const {
  const int nz = grid_.nz();
  for (std::size_t c : mine_) {
    walls_[2 * c] = node_stress<kBottom>(cols_[c], 0);
    walls_[2 * c + 1] = node_stress<kTop>(cols_[c], nz - 1);
  }
  const auto [plate, ceiling] = sum_walls();
  const double nc = static_cast<double>(cols_.size());
  return {plate / nc, ceiling / nc};
}

#undef SHAKEN_REF
#undef SHAKEN_REF_TEMPLATE

}  // namespace shaken::hydro::detail
