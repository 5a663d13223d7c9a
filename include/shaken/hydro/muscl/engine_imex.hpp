#pragma once
// MusclEngine's IMEX step (physics.md §4.10): stage i takes the explicit part
//     U = U⁰ + Δt Σ_{j<i} (A_ij E_j + Ã_ij I_j)             (step::stage_value),
// then, where Ã_ii > 0, solves U − Ã_ii Δt I(U) = that value column by column
// (muscl/implicit_column.hpp) and keeps I_i = (U − value)/(Ã_ii Δt); the floors; then E_i,
// the right-hand side without the implicit terms (face fluxes with ImplicitVerticalTransport,
// gravity, cooling), where a later stage or the weights need it. A stiffly accurate pair ends
// with the last stage; any other with U⁰ + Δt Σ_j (b_j E_j + b̃_j I_j). The walls' Π_zz is
// averaged with b over the explicit stages and with b̃ over the implicit ones.

#include <algorithm>
#include <array>

#include "shaken/hydro/muscl/engine.hpp"

namespace shaken::hydro::muscl {

namespace imex_detail {
/// Stage i's rates enter later: E_i if b_i or some A_ji (j > i) is non-zero, and likewise I_i.
template <step::ImexStepper S>
constexpr bool explicit_rate_used(int i) noexcept {
  bool used = S::explicit_b[static_cast<std::size_t>(i)] != 0.0;
  for (int j = i + 1; j < S::stages; ++j) used = used || S::explicit_a[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] != 0.0;
  return used;
}
template <step::ImexStepper S>
constexpr bool implicit_rate_used(int i) noexcept {
  bool used = S::implicit_b[static_cast<std::size_t>(i)] != 0.0;
  for (int j = i + 1; j < S::stages; ++j) used = used || S::implicit_a[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] != 0.0;
  return used;
}
/// I_i is known only from a stage's solve: a stage without one (Ã_ii = 0) must not be needed.
template <step::ImexStepper S>
constexpr bool rates_available() noexcept {
  for (int i = 0; i < S::stages; ++i)
    if (S::implicit_a[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] == 0.0 && implicit_rate_used<S>(i))
      return false;
  return true;
}
/// The last rows equal the weights: the step's result is the last stage's value.
template <step::ImexStepper S>
constexpr bool stiffly_accurate() noexcept {
  constexpr auto last = static_cast<std::size_t>(S::stages - 1);
  for (std::size_t j = 0; j < static_cast<std::size_t>(S::stages); ++j)
    if (S::explicit_a[last][j] != S::explicit_b[j] || S::implicit_a[last][j] != S::implicit_b[j])
      return false;
  return true;
}
}  // namespace imex_detail

template <int D, class Model, SchemeStepper Stepper, simd::Lanes Width, class Policies>
void MusclEngine<D, Model, Stepper, Width, Policies>::imex_stage_value(int i, double dt)
  requires imex
{
  auto& U = st_.fields;
  for (int f = 0; f < nf; ++f)
    for_my_cells([&](std::size_t c) {
      std::array<double, stages> e{}, m{};
      for (int j = 0; j < i; ++j) {
        e[static_cast<std::size_t>(j)] = erate_[static_cast<std::size_t>(j)][f][c];
        m[static_cast<std::size_t>(j)] = irate_[static_cast<std::size_t>(j)][f][c];
      }
      U[f][c] = step::stage_value<Stepper>(i, dt, u0_[f][c], e, m);
    });
}

template <int D, class Model, SchemeStepper Stepper, simd::Lanes Width, class Policies>
WallStress MusclEngine<D, Model, Stepper, Width, Policies>::imex_implicit_solve(int i, double dt)
  requires imex
{
  auto& U = st_.fields;
  auto& I = irate_[static_cast<std::size_t>(i)];
  const double h = dt * Stepper::implicit_a[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)];
  const auto& mc = prm_.muscl;
  using Solve = typename decltype(implicit_)::value_type;
  constexpr std::size_t L = Solve::lanes;
  const typename Solve::Constants k{grid_.dz(), cv_, mc.density_floor, mc.temperature_floor, &prm_.model};
  for (int f = 0; f < nf; ++f) for_my_cells([&](std::size_t c) { I[f][c] = U[f][c]; });  // the value
  const auto nz = static_cast<std::size_t>(grid_.nz());
  // the columns in groups of L, in the order of mine_ (a group's last lanes repeat its last
  // column when mine_ runs out: no lane's result depends on another's), the groups shared
  // among the team
  const auto groups = static_cast<std::ptrdiff_t>((mine_.size() + L - 1) / L);
  team_.run(groups > 1, [&](Team::Member& mem) {
    Solve& solve = implicit_[static_cast<std::size_t>(mem.index())];
    const Share share = mem.share(groups);
    for (std::ptrdiff_t q = share.begin; q < share.end; ++q) {
      const std::size_t g = static_cast<std::size_t>(q) * L;
      const std::size_t count = std::min(L, mine_.size() - g);
      std::array<typename Solve::In, L> r;
      std::array<typename Solve::Out, L> p;
      for (std::size_t l = 0; l < L; ++l) {
        const std::size_t base = cols_[mine_[g + std::min(l, count - 1)]].base;
        for (int f = 0; f < nf; ++f) {
          r[l][static_cast<std::size_t>(f)] = I[f].data() + base;
          p[l][static_cast<std::size_t>(f)] = U[f].data() + base;
        }
      }
      const std::array<WallStress, L> wc = solve.solve(r, p, count, nz, h, k);
      for (std::size_t l = 0; l < count; ++l) {
        walls_[2 * mine_[g + l]] = wc[l].plate;
        walls_[2 * mine_[g + l] + 1] = wc[l].ceiling;
      }
    }
  });
  for (int f = 0; f < nf; ++f) for_my_cells([&](std::size_t c) { I[f][c] = (U[f][c] - I[f][c]) / h; });
  return mean_walls();
}

template <int D, class Model, SchemeStepper Stepper, simd::Lanes Width, class Policies>
template <class Gravity>
double MusclEngine<D, Model, Stepper, Width, Policies>::step_imex(double t_stop, const Gravity& gravity)
  requires imex
{
  using S = Stepper;
  static_assert(imex_detail::rates_available<S>(),
                "shaken::hydro: an IMEX stage without an implicit solve (diagonal 0) may not "
                "feed a later stage's implicit part");
  auto& U = st_.fields;
  const StepStart start = begin_step(t_stop);
  const double dt = start.dt, t = start.t;
  WallStress acc;
  for (int i = 0; i < stages; ++i) {
    const auto si = static_cast<std::size_t>(i);
    if (i > 0) imex_stage_value(i, dt);
    if (S::implicit_a[si][si] > 0.0) {
      const WallStress wi = imex_implicit_solve(i, dt);
      acc.plate += S::implicit_b[si] * wi.plate;
      acc.ceiling += S::implicit_b[si] * wi.ceiling;
    }
    // a first stage without a solve is U⁰ itself: floored, its primitives those of stable_dt
    const bool unchanged = i == 0 && S::implicit_a[0][0] == 0.0;
    if (!unchanged) apply_floors();
    if (!imex_detail::explicit_rate_used<S>(i)) continue;
    if (!unchanged) primitives(U);
    evaluate_rhs(gravity(S::c[si] == 0.0 ? t : t + S::c[si] * dt));
    std::swap(rhs_, erate_[si]);  // (evaluate_rhs refills rhs_ in this process's cells)
    acc.plate += S::explicit_b[si] * wall_now_.plate;
    acc.ceiling += S::explicit_b[si] * wall_now_.ceiling;
  }
  if constexpr (!imex_detail::stiffly_accurate<S>()) {
    for (int f = 0; f < nf; ++f)
      for_my_cells([&](std::size_t c) {
        double x = u0_[f][c];
        for (std::size_t j = 0; j < static_cast<std::size_t>(stages); ++j)
          x += dt * (S::explicit_b[j] * erate_[j][f][c] + S::implicit_b[j] * irate_[j][f][c]);
        U[f][c] = x;
      });
    apply_floors();
  }
  return end_step(start, t_stop, acc);
}

}  // namespace shaken::hydro::muscl
