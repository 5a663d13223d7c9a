#pragma once
// Scheme R's stabilisation (reference/engine.hpp), physics.md §4.4: the low-density
// smoothing (blend and flux form), the temperature clip, the mass renormalisation, the
// emergency smoothing, the density floor, the boundary conditions and the fault check.

#include "shaken/hydro/reference/engine.hpp"

namespace shaken::hydro::detail {

#define SHAKEN_REF_TEMPLATE template <int D, class Model, simd::Lanes Width>
#define SHAKEN_REF ReferenceEngine<D, Model, Width>

/// §4.4 low-density smoothing of u and T: X <- X + s (X̄ - X), s = exp(-rate n), X̄ the
/// separable three-point filter along z, y and x (periodic; filter_column); u by default
/// in momentum-conserving flux form instead (smooth_u_flux_form). One parallel run of
/// the team with a barrier wherever a stage reads what the previous one wrote in other
/// columns: after the weights, between the flux form's horizontal sweeps, after each
/// blended field but the last. The last stages (the flux form's last sweep, the blend of
/// T) read nothing the other writes: they end with the run, and the arrays they wrote into
/// are swapped in after it.
SHAKEN_REF_TEMPLATE
void SHAKEN_REF::smooth_low_density() {
  const int nz = grid_.nz();
  const std::size_t m = static_cast<std::size_t>(nz);
  const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(mine_.size());
  constexpr double third = 1.0 / 3.0;
  const double* s = s_.data();
  const bool conservative = prm_.reference.momentum_conserving_smoothing;
  team_.run(nc > 1, [&](Team::Member& team) {
    // the weights column by column (the same batches whichever process computes a
    // column), in this process's columns and those next to them, whose a_i the flux form
    // reads
    team.for_each(static_cast<std::ptrdiff_t>(near_.size()), [&](std::ptrdiff_t j) {
      const std::size_t b = cols_[near_[static_cast<std::size_t>(j)]].base;
      const double* n = st_.fields[Fi::n].data() + b;
      smoothing_weights(n, s_.data() + b, m);
      if (conservative)  // the flux form's a_i = n_i s_i / 3
        for (std::size_t i = 0; i < m; ++i) a_[b + i] = third * n[i] * s[b + i];
    });
    // the thread's scratch (allocated with the engine: nothing in a run may throw)
    double* h = scratch_.data() + 2 * static_cast<std::size_t>(nz) * static_cast<std::size_t>(team.index());
    double* bar = h + nz;
    if (conservative) smooth_u_flux_form(team, h);  // u; h as the kernels' scratch
    // The blended fields (T, and u in [RC]'s form): X̄ column by column (filter_column
    // reads only X), blended into tmp1_, and the arrays swapped (T's after the run). T < 0
    // counted per column on the way (for clip_temperature, which then reads only columns
    // with hits).
    for (int f = conservative ? Fi::T : Fi::u0; f <= Fi::T; ++f) {
      const double* x = st_.fields[f].data();
      double* o = tmp1_.data();
      team.for_each_nowait(nc, [&](std::ptrdiff_t j) {
        const std::size_t cc = mine_[static_cast<std::size_t>(j)], b = cols_[cc].base;
        filter_column(cols_, cc, nz, x, third, third, third, h, bar);
        std::uint32_t neg = 0;
        for (int k = 0; k < nz; ++k) {
          const double y = kernels::smoothing_blend(x[b + k], s[b + k], bar[k]);
          o[b + k] = y;
          neg += y < 0.0 ? 1u : 0u;
        }
        if (f == Fi::T) negative_[cc] = neg;
      });
      if (f == Fi::T) break;
      team.barrier();  // every thread done reading field f before its array becomes tmp1_
      team.single([&] { std::swap(st_.fields[f], tmp1_); });
    }
  });
  std::swap(st_.fields[Fi::T], tmp1_);
  // the flux form's sweeps alternate between the fields and su_: an odd count ends in su_
  if (conservative && (D - 1) % 2 == 1)
    for (int f = 0; f < D; ++f) std::swap(st_.fields[Fi::u0 + f], su_[f]);
}

/// The momentum-conserving low-density smoothing of u (ReferenceControls::
/// momentum_conserving_smoothing; kernels and formula in detail/smoothing.hpp), each
/// component along x, y, z in turn. The components are independent, so one sweep takes
/// all of them: along each horizontal axis from the fields into su_ (swapped back), the
/// last horizontal axis and z in the same column loop; along z in place. A node whose
/// neighbours are denser is smoothed exactly as by [RC]'s blend u + s (ū − u) (weight
/// s_i/3 per face), and the denser neighbours take up the momentum it gives away (weight
/// a_thin/n_dense, small); on a uniform n it is [RC]'s blend. A face's weight is at most
/// n_i/3 for either of its nodes, so node i's weights sum to at most 2/3: each stage is a
/// convex average (no new extrema). Along z the faces next to the walls carry u_z's
/// exchange with the wall node (u_z = 0 there; without it, and with min(a_i, a_{i+1}) as
/// the face weight, a thin node between the plate's dense gas and the layer is left
/// undamped and its u_z grows into the odd-even fault of docs/hydro.md, S = 50, Γ = 2.84
/// at f t = 1.05), and nothing for the tangential components (free slip); the wall nodes
/// are left to the boundary conditions. Called by every member of smooth_low_density's
/// team (`team`); F is nz values of the thread's scratch.
SHAKEN_REF_TEMPLATE
void SHAKEN_REF::smooth_u_flux_form(Team::Member& team, double* F) {
  const int nz = grid_.nz();
  const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(mine_.size());
  const double* n = st_.fields[Fi::n].data();
  const double* a = a_.data();
  const auto along_z = [&](std::size_t c, int f, double* x) {
    const double w =
        smooth_faces_along<Width>(nz, n + cols_[c].base, a + cols_[c].base, x, f == vz, F);
    if (f == vz) to_walls_[c] = w;
  };
  if constexpr (D == 1) {
    for (int f = 0; f < D; ++f) along_z(0, f, st_.fields[Fi::u0 + f].data());
  } else {
    // axis a reads the fields and writes su_ for even a, the other way round for odd a (no
    // swap: smooth_low_density swaps after its run when D - 1 is odd)
    for (int axis = 0; axis < D - 1; ++axis) {
      if (axis > 0) {  // the previous sweep complete in every column, and in the ghosts
        team.barrier();
        team.single([&] {
          std::array<Array*, D> x;
          for (int f = 0; f < D; ++f) x[f] = axis % 2 == 0 ? &st_.fields[Fi::u0 + f] : &su_[f];
          halo({0, -1}, x, 1);
        });
      }
      team.for_each_nowait(nc, [&](std::ptrdiff_t j) {
        const std::size_t cc = mine_[static_cast<std::size_t>(j)];
        const Column<D>& col = cols_[cc];
        const std::size_t b = col.base, bp = col.plus[axis], bm = col.minus[axis];
        std::array<const double*, D> x0, xp, xm;
        std::array<double*, D> o;
        for (int f = 0; f < D; ++f) {
          const double* x = (axis % 2 == 0 ? st_.fields[Fi::u0 + f] : su_[f]).data();
          x0[f] = x + b;
          xp[f] = x + bp;
          xm[f] = x + bm;
          o[f] = (axis % 2 == 0 ? su_[f] : st_.fields[Fi::u0 + f]).data() + b;
        }
        smooth_faces_across<D, Width>(nz, n + b, n + bp, n + bm, a + b, a + bp, a + bm, x0, xp, xm,
                                      o);
        if (axis == D - 2)
          for (int f = 0; f < D; ++f) along_z(cc, f, o[f]);
      });
    }
  }
}

/// Sets every x[i] < bound to `value` (columns in parallel); returns the number of
/// cells reset and the lowest such index (size() if none).
SHAKEN_REF_TEMPLATE
std::pair<std::uint64_t, std::size_t> SHAKEN_REF::clamp_below(double* x, double bound,
                                                              double value) const {
  const std::size_t N = grid_.size();
  const std::size_t nz = static_cast<std::size_t>(grid_.nz());
  // per thread, then combined (a sum of counts and a minimum: any order gives the same)
  std::vector<std::pair<std::uint64_t, std::size_t>> part(static_cast<std::size_t>(team_.size()),
                                                          {0, N});
  for_columns_of_members([&](Team::Member& m, std::ptrdiff_t c) {
    auto& [hits, first] = part[static_cast<std::size_t>(m.index())];
    const std::size_t b = cols_[static_cast<std::size_t>(c)].base;
    // a branch-free count first (it vectorises; most columns of most steps have no hit),
    // the reset only in a column that has hits
    std::uint64_t h = 0;
    for (std::size_t i = b; i < b + nz; ++i) h += x[i] < bound ? 1u : 0u;
    if (h == 0) return;
    hits += h;
    for (std::size_t i = b; i < b + nz; ++i)
      if (x[i] < bound) {
        first = std::min(first, i);
        x[i] = value;
      }
  });
  std::pair<std::uint64_t, std::size_t> total{0, N};
  for (const auto& [h, f] : part) total = {total.first + h, std::min(total.second, f)};
  return over_processes(total);
}

/// T < 0 set to the clip value; `counted`: the smoothing has counted the T < 0 nodes of
/// each column (negative_), so only columns with hits are read (the same result).
SHAKEN_REF_TEMPLATE
bool SHAKEN_REF::clip_temperature(bool counted) {
  double* T = st_.fields[Fi::T].data();
  const double clip = prm_.reference.temperature_clip;
  std::uint64_t hits = 0;
  std::size_t first = grid_.size();
  if (counted) {
    const std::size_t nz = static_cast<std::size_t>(grid_.nz());
    for (std::size_t c : mine_) {
      if (negative_[c] == 0) continue;
      hits += negative_[c];
      for (std::size_t i = cols_[c].base; i < cols_[c].base + nz; ++i)
        if (T[i] < 0.0) {
          first = std::min(first, i);
          T[i] = clip;
        }
    }
    std::tie(hits, first) = over_processes(std::pair{hits, first});
  } else {
    std::tie(hits, first) = clamp_below(T, 0.0, clip);
  }
  if (hits == 0) return false;
  kernels::note_first(diag_.negative_T, st_.time, first);
  ++diag_.negative_T.count;
  return true;
}

/// Mean over columns of the trapezoid integral in z. Per-column sums in parallel, then
/// summed exactly, so the result does not depend on the thread count or process grid.
SHAKEN_REF_TEMPLATE
double SHAKEN_REF::column_integral(const double* x) const {
  const int nz = grid_.nz();
  std::vector<double> per_column(cols_.size());
  double* sums = per_column.data();
  for_columns([&](std::ptrdiff_t c) {
    const double* xc = x + cols_[static_cast<std::size_t>(c)].base;
    double s = 0.5 * (xc[0] + xc[nz - 1]);
    for (int k = 1; k < nz - 1; ++k) s += xc[k];
    sums[c] = s;
  });
  return mean_of_columns(sums);
}

/// Adds f w to n, with w = n exp(-100 (n - n_half)^2) (largest in the layer), so that the
/// column mass is the target again. One sweep computes w and, from the column just
/// written (in L1), the column integrals of n and w — in the order of column_integral,
/// so the result is that of the separate integrals bit for bit; a second adds f w.
SHAKEN_REF_TEMPLATE
void SHAKEN_REF::renormalise_mass(bool initial) {
  double* n = st_.fields[Fi::n].data();
  const double nhalf = kernels::renormalisation_centre<Model>();
  const std::size_t nz = static_cast<std::size_t>(grid_.nz());
  double* w = tmp1_.data();
  std::vector<double> sums(2 * cols_.size());
  double* sn = sums.data();
  double* sw = sn + cols_.size();
  for_columns([&](std::ptrdiff_t c) {
    const std::size_t b = cols_[static_cast<std::size_t>(c)].base;
    simd::for_batches<Width>(b, b + nz, [&](std::size_t i, auto v) {
      simd::store(w + i, kernels::renormalisation_weight(simd::load<decltype(v)>(n + i), nhalf));
    });
    const double *ncol = n + b, *wcol = w + b;
    double a = 0.5 * (ncol[0] + ncol[nz - 1]), e = 0.5 * (wcol[0] + wcol[nz - 1]);
    for (std::size_t q = 1; q + 1 < nz; ++q) {
      a += ncol[q];
      e += wcol[q];
    }
    sn[c] = a;
    sw[c] = e;
  });
  const double m = mean_of_columns(sn);
  const double target = st_.mass_target;
  if (!initial && !(m > 0.5 * target && m < 2.0 * target)) {
    fault("column mass " + std::to_string(m) + " left [M/2, 2M] (M = " + std::to_string(target) +
          ")");
  }
  const double deficit = target - m;
  diag_.last_mass_correction = deficit;
  if (!initial)
    diag_.max_abs_mass_correction = std::max(diag_.max_abs_mass_correction, std::abs(deficit));
  const double W = mean_of_columns(sw);
  if (!(W > 0.0)) return;
  const double f = deficit / W;
  for_columns([&](std::ptrdiff_t c) {
    const std::size_t b = cols_[static_cast<std::size_t>(c)].base;
    for (std::size_t i = b; i < b + nz; ++i) n[i] += f * w[i];
  });
}

SHAKEN_REF_TEMPLATE
void SHAKEN_REF::emergency_smoothing() {
  const int nz = grid_.nz();
  std::vector<double> h(static_cast<std::size_t>(nz)), bar(static_cast<std::size_t>(nz));
  for (int f = 0; f < nf; ++f) {
    const double* x = st_.fields[f].data();  // the old fields (before the update)
    double* y = next_[f].data();
    for (std::size_t c : mine_) {
      const std::size_t b = cols_[c].base;
      filter_column(cols_, c, nz, x, 0.01 / 1.02, 0.25, 0.25, h.data(), bar.data());
      for (int k = 0; k < nz; ++k) y[b + k] += bar[k] - x[b + k];
    }
  }
}

SHAKEN_REF_TEMPLATE
void SHAKEN_REF::apply_density_floor() {
  const double fl = prm_.reference.density_floor;
  const auto [hits, first] = clamp_below(st_.fields[Fi::n].data(), fl, fl);
  if (hits) {
    kernels::note_first(diag_.density_floor, st_.time, first);
    diag_.density_floor.count += hits;
  }
}

SHAKEN_REF_TEMPLATE
void SHAKEN_REF::check_finite(const Reductions& r) {
  if (std::isfinite(r.probe) && std::isfinite(r.diff)) return;
  gather_fields();  // the same scan, and message, on every process
  const kernels::NonFinite bad = kernels::first_non_finite(st_.fields, grid_.size());
  if (!bad.found) return;
  kernels::record_non_finite(diag_, bad, st_.time);
  static const char* names[] = {"n", "u0", "u1", "u2", "T"};
  const int f = bad.field;
  const char* nm = f == Fi::n ? "n" : (f == Fi::T ? "T" : names[f]);
  const std::size_t i = bad.cell;
  fault(std::string("non-finite ") + nm + " at cell " + std::to_string(i) +
        " (z = " + std::to_string(grid_.z(static_cast<int>(i % grid_.nz()))) +
        ") at t = " + std::to_string(st_.time) + ", step " + std::to_string(st_.steps));
}

SHAKEN_REF_TEMPLATE
void SHAKEN_REF::apply_bc() {
  const int nz = grid_.nz();
  for (std::size_t j : mine_) {
    const Column<D>& c = cols_[j];
    double* uz = st_.fields[Fi::uz].data() + c.base;
    uz[0] = 0.0;
    uz[nz - 1] = 0.0;
    for (int f = Fi::u0; f < Fi::uz; ++f) {  // free slip
      double* x = st_.fields[f].data() + c.base;
      x[0] = (4.0 * x[1] - x[2]) / 3.0;
      x[nz - 1] = (4.0 * x[nz - 2] - x[nz - 3]) / 3.0;
    }
    double* t = st_.fields[Fi::T].data() + c.base;  // adiabatic
    t[0] = std::max(0.0, (4.0 * t[1] - t[2]) / 3.0);
    t[nz - 1] = std::max(0.0, (4.0 * t[nz - 2] - t[nz - 3]) / 3.0);
  }
}

#undef SHAKEN_REF
#undef SHAKEN_REF_TEMPLATE

}  // namespace shaken::hydro::detail
