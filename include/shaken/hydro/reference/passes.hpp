#pragma once
// Scheme R's passes (reference/engine.hpp): pass A (closures, τ_ab, q_a, the energy
// source, the time-step reductions) and pass B (divergences, advection, the forward-Euler
// update), and the dissipations of n, u and T added to the update (physics.md §4.2-§4.5).

#include "shaken/hydro/reference/engine.hpp"

namespace shaken::hydro::detail {

#define SHAKEN_REF_TEMPLATE template <int D, class Model, simd::Lanes Width>
#define SHAKEN_REF ReferenceEngine<D, Model, Width>

SHAKEN_REF_TEMPLATE
void SHAKEN_REF::init(const P& prm, const Grid<D>& g) {
  prm_ = prm;
  grid_ = g;
  cols_ = make_columns(g);
  const std::size_t N = g.size();
  for (auto& f : st_.fields) f.assign(N, 0.0);
  for (auto& f : next_) f.assign(N, 0.0);
  p_.assign(N, 0.0);
  src_.assign(N, 0.0);
  for (auto& t : tau_) t.assign(N, 0.0);
  for (auto& q : q_) q.assign(N, 0.0);
  compact_ = prm.reference.compact_vertical_diffusion;
  for (auto& c : cz_) c.assign(compact_ ? N : 0, 0.0);
  kap_.assign(compact_ ? N : 0, 0.0);
  eps4_ = prm.reference.density_dissipation;
  eps4_walls_ = prm.reference.density_dissipation_at_walls;
  eps4v_ = prm.reference.velocity_temperature_dissipation;
  eps2t_ = prm.reference.temperature_sensor_dissipation;
  lam_.assign(eps4_ > 0.0 || eps4v_ > 0.0 || eps2t_ > 0.0 ? N : 0, 0.0);
  eps4h_ = D > 1 ? prm.reference.horizontal_density_dissipation : 0.0;
  lamh_.assign(eps4h_ > 0.0 ? N : 0, 0.0);
  if constexpr (D > 1)
    for (auto& r : rz_) r.assign(compact_ ? N : 0, 0.0);
  tmp1_.assign(N, 0.0);
  s_.assign(N, 0.0);
  a_.assign(prm.reference.momentum_conserving_smoothing ? N : 0, 0.0);
  for (auto& u : su_) u.assign(prm.reference.momentum_conserving_smoothing && D > 1 ? N : 0, 0.0);
  to_walls_.assign(cols_.size(), 0.0);
  negative_.assign(cols_.size(), 0);
  walls_.assign(2 * cols_.size(), 0.0);
  decompose(std::make_shared<Alone>(horizontal_counts(g), g.nz()));
  for (int a = 0; a < D; ++a) c2h_[a] = 0.5 / g.spacing[a];
  hmin_ = *std::min_element(g.spacing.begin(), g.spacing.end());
  cv_ = Model::cv(prm.model);
  area_ = 1.0;
  for (int a = 0; a < D - 1; ++a) area_ *= g.count[a] * g.spacing[a];
  team_ = Team(prm.threads);
  scratch_.assign(2 * static_cast<std::size_t>(g.nz()) * static_cast<std::size_t>(team_.size()), 0.0);
  st_.dt = prm.reference.dt_initial;
}

// ------------------------------------------------------------------- pass A
SHAKEN_REF_TEMPLATE
template <class T, int W>
void SHAKEN_REF::node_a(const Column<D>& col, std::size_t k, Red<T>& red) {
  using std::abs;
  using std::sqrt;
  const std::size_t i = col.base + k;
  const T n = simd::load<T>(st_.fields[Fi::n].data() + i);
  const T t = simd::load<T>(st_.fields[Fi::T].data() + i);
  const LocalState<T> ls = closures_and_rates<Model>(n, t, prm_.model);
  const Closures<T>& cl = ls.cl;
  T du[D][D];  // du[a][b] = ∂_b u_a
  static_for<D>([&](auto a) {
    static_for<D>([&](auto b) { du[a][b] = d<T, W, b>(st_.fields[Fi::u0 + a].data(), col, k); });
  });
  T div = du[0][0];
  for (int a = 1; a < D; ++a) div = div + du[a][a];
  const kernels::ViscousStress<T, Model::particle_dim> vs(cl.mu, cl.lambda);
  T phi = T(0.0);
  for (int a = 0; a < D; ++a) {
    const T taa = vs.diagonal(du[a][a], div);
    simd::store(tau_[a].data() + i, taa);
    phi = phi + taa * du[a][a];
  }
  for (int a = 0; a < D; ++a)
    for (int b = a + 1; b < D; ++b) {
      const T s = du[a][b] + du[b][a];
      const T tab = vs.shear(cl.mu, s);
      simd::store(tau_[sym<D>(a, b)].data() + i, tab);
      phi = phi + tab * s;
    }
  static_for<D>([&](auto a) {
    simd::store(q_[a].data() + i, -(cl.kappa * d<T, W, a>(st_.fields[Fi::T].data(), col, k)));
  });
  if (eps4_ > 0.0 || eps4v_ > 0.0 || eps2t_ > 0.0)
    simd::store(lam_.data() + i, abs(simd::load<T>(st_.fields[Fi::uz].data() + i)) + sqrt(ls.c2));
  if constexpr (D > 1) {
    if (eps4h_ > 0.0) {
      T umax = abs(simd::load<T>(st_.fields[Fi::u0].data() + i));
      for (int a = 1; a < vz; ++a)
        umax = simd::vmax(umax, abs(simd::load<T>(st_.fields[Fi::u0 + a].data() + i)));
      simd::store(lamh_.data() + i, umax + sqrt(ls.c2));
    }
  }
  if (compact_) {
    // coefficients of the vertical second-order terms, τ_az = c_a ∂_z u_a + r_a:
    // c_a = μ (a horizontal), c_z = 2μ + λ - 2μ/d; r_a collects the rest (cross terms)
    simd::store(kap_.data() + i, cl.kappa);
    static_for<D>([&](auto a) {
      const T c = a == vz ? vs.two_mu + vs.lam2 : cl.mu;
      simd::store(cz_[a].data() + i, c);
      if constexpr (D > 1)
        simd::store(rz_[a].data() + i,
                    simd::load<T>(tau_[sym<D>(a, vz)].data() + i) - c * du[a][vz]);
    });
  }
  simd::store(p_.data() + i, cl.p);
  simd::store(src_.data() + i, phi - cl.p * div - cl.gamma);
  // time-step reductions (n >= floor > 0 after every step)
  const T inv_n = T(1.0) / n;
  red.diff = simd::vmax(red.diff, simd::vmax(cl.kappa, simd::vmax(cl.lambda, cl.mu)) * inv_n);
  red.cool = simd::vmax(red.cool, ls.cool);
  T probe = n + t;
  for (int a = 0; a < D; ++a) {
    const T u = simd::load<T>(st_.fields[Fi::u0 + a].data() + i);
    red.umax = simd::vmax(red.umax, abs(u));
    probe = probe + u;
  }
  red.probe = red.probe + probe * T(0.0);  // NaN/inf anywhere -> NaN
}

SHAKEN_REF_TEMPLATE
auto SHAKEN_REF::pass_a() -> Reductions {
  // per column, combined per thread, then over threads (maxima and a NaN probe: the same
  // in any order and for any partition of the columns)
  std::vector<Reductions> part(static_cast<std::size_t>(team_.size()));
  for_columns_of_members([&](Team::Member& m, std::ptrdiff_t c) {
    const Column<D>& col = cols_[static_cast<std::size_t>(c)];
    Red<double> rs;
    Red<B> rb;
    column_loop([&](auto w, std::size_t k, auto x) {
      if constexpr (std::is_same_v<decltype(x), double>)
        node_a<double, decltype(w)::value>(col, k, rs);
      else
        node_a<B, decltype(w)::value>(col, k, rb);
    });
    Reductions local;
    fold(local, rs);
    if constexpr (!std::is_same_v<B, double>) fold(local, rb);  // Scalar: all in rs
    part[static_cast<std::size_t>(m.index())].combine(local);
  });
  Reductions total;
  for (const auto& p : part) total.combine(p);
  // over the processes: the maxima, and whether anything was not finite anywhere (then
  // every maximum is NaN on every process: a maximum with a NaN depends on the order)
  const bool finite = std::isfinite(total.probe) && std::isfinite(total.diff) &&
                      std::isfinite(total.cool) && std::isfinite(total.umax);
  double r[4] = {total.diff, total.cool, total.umax, finite ? 0.0 : 1.0};
  comm_->max(r);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool bad = r[3] > 0.0;
  total.diff = bad ? nan : r[0];
  total.cool = bad ? nan : r[1];
  total.umax = bad ? nan : r[2];
  total.probe = bad ? nan : 0.0;
  return total;
}

// ------------------------------------------------------------------- pass B
SHAKEN_REF_TEMPLATE
template <class T, int W>
void SHAKEN_REF::node_b(const Column<D>& col, std::size_t k, double dt, double geff) {
  const std::size_t i = col.base + k;
  const T n = simd::load<T>(st_.fields[Fi::n].data() + i);
  const T t = simd::load<T>(st_.fields[Fi::T].data() + i);
  T u[D];
  for (int a = 0; a < D; ++a) u[a] = simd::load<T>(st_.fields[Fi::u0 + a].data() + i);
  // advection operator u·∇X and divergences
  T adv_n = T(0.0), adv_T = T(0.0), div = T(0.0), divq = T(0.0);
  T adv_u[D], divtau[D];
  for (int a = 0; a < D; ++a) adv_u[a] = divtau[a] = T(0.0);
  const bool compact = W == kInterior && compact_;
  static_for<D>([&](auto b) {
    adv_n = adv_n + u[b] * d<T, W, b>(st_.fields[Fi::n].data(), col, k);
    adv_T = adv_T + u[b] * d<T, W, b>(st_.fields[Fi::T].data(), col, k);
    div = div + d<T, W, b>(st_.fields[Fi::u0 + b].data(), col, k);
    if (b != vz || !compact) divq = divq + d<T, W, b>(q_[b].data(), col, k);
    static_for<D>([&](auto a) {
      adv_u[a] = adv_u[a] + u[b] * d<T, W, b>(st_.fields[Fi::u0 + a].data(), col, k);
      if (b != vz || !compact)
        divtau[a] = divtau[a] + d<T, W, b>(tau_[sym<D>(a, b)].data(), col, k);
    });
  });
  if constexpr (W == kInterior) {
    if (compact) {
      // ∂_z of the vertical fluxes from face values (k ± 1/2): F = c̄ ΔX/Δz + r̄
      const double hz = 2.0 * c2h_[vz];  // 1/Δz
      const T hh = T(0.5 * hz * hz), half_h = T(0.5 * hz);
      const auto flux_div = [&](const double* c, const double* x) {
        const T cm = simd::load<T>(c + i - 1), c0 = simd::load<T>(c + i),
                cp = simd::load<T>(c + i + 1);
        const T xm = simd::load<T>(x + i - 1), x0 = simd::load<T>(x + i),
                xp = simd::load<T>(x + i + 1);
        return hh * ((c0 + cp) * (xp - x0) - (cm + c0) * (x0 - xm));
      };
      divq = divq - flux_div(kap_.data(), st_.fields[Fi::T].data());
      static_for<D>([&](auto a) {
        T r = flux_div(cz_[a].data(), st_.fields[Fi::u0 + a].data());
        if constexpr (D > 1) {
          const double* rr = rz_[a].data();
          r = r + half_h * (simd::load<T>(rr + i + 1) - simd::load<T>(rr + i - 1));
        }
        divtau[a] = divtau[a] + r;
      });
    }
  }
  const T inv_n = T(1.0) / n;
  const T tdt = T(dt);
  simd::store(next_[Fi::n].data() + i, n - tdt * (adv_n + n * div));
  static_for<D>([&](auto a) {
    T r = (divtau[a] - d<T, W, a>(p_.data(), col, k)) * inv_n - adv_u[a];
    if constexpr (a == vz) r = r - T(geff);
    T un = u[a] + tdt * r;
    if constexpr (a == vz && W != kInterior) un = T(0.0);  // impenetrable walls
    simd::store(next_[Fi::u0 + a].data() + i, un);
  });
  const T src = simd::load<T>(src_.data() + i);
  simd::store(next_[Fi::T].data() + i, t + tdt * ((src - divq) * inv_n * T(1.0 / cv_) - adv_T));
}

/// The tendencies and the Euler update, column by column; the density dissipation of a
/// column follows its update while the column is in cache. `parts` selects the node
/// update and the dissipations (all, except for the momentum budget).
SHAKEN_REF_TEMPLATE
void SHAKEN_REF::pass_b(double dt, double geff, unsigned parts) {
  for_columns([&](std::ptrdiff_t c) {
    const Column<D>& col = cols_[static_cast<std::size_t>(c)];
    if (parts & kNodes)
      column_loop([&](auto w, std::size_t k, auto x) {
        node_b<decltype(x), decltype(w)::value>(col, k, dt, geff);
      });
    if ((parts & kDensityDissipation) && eps4_ > 0.0) density_dissipation(col.base, dt);
    if (!(parts & kOtherDissipation)) return;
    if (eps4v_ > 0.0)
      for (int f = Fi::u0; f < Fi::T; ++f) vertical_dissipation(f, col.base, dt, eps4v_);
    if (eps4v_ > 0.0 || eps2t_ > 0.0)
      vertical_dissipation(Fi::T, col.base, dt, eps4v_, false, eps2t_);
    if constexpr (D > 1)
      if (eps4h_ > 0.0) horizontal_density_dissipation(col, dt);
  });
}

/// Fourth-difference dissipation of n along the horizontal axes
/// (ReferenceControls::horizontal_density_dissipation), added to the column's Euler
/// update: n_c -= Δt ε₄/Δx_a [d_{c+1/2} - d_{c-1/2}] at every height, with the face flux
/// d_{c+1/2} = λ̄ ((n_{c+2} - n_{c-1}) - 3 (n_{c+1} - n_c)), λ̄ the mean of λ_h on the
/// face's two columns. Each face's flux is computed by the same expression from the same
/// four columns by both of its columns, so the sum of n over every horizontal level (and
/// the mass) is conserved to round-off; the grouping makes d exactly 0 for a laterally
/// uniform field. Only old-state values are read and only this column's update written,
/// so columns can run on any thread. Mode k: decay rate 16 ε₄ λ sin⁴(kΔx/2)/Δx.
SHAKEN_REF_TEMPLATE
void SHAKEN_REF::horizontal_density_dissipation(const Column<D>& col, double dt) {
  const std::size_t nz = static_cast<std::size_t>(grid_.nz());
  const double* n = st_.fields[Fi::n].data();
  const double* l = lamh_.data();
  double* o = next_[Fi::n].data() + col.base;
  for (int a = 0; a < vz; ++a) {
    const double c = dt * eps4h_ / grid_.spacing[a];
    const double *xm2 = n + col.minus2[a], *xm = n + col.minus[a], *x0 = n + col.base,
                 *xp = n + col.plus[a], *xp2 = n + col.plus2[a];
    const double *lm = l + col.minus[a], *l0 = l + col.base, *lp = l + col.plus[a];
    for (std::size_t k = 0; k < nz; ++k) {
      const double fp = 0.5 * (l0[k] + lp[k]) * ((xp2[k] - xm[k]) - 3.0 * (xp[k] - x0[k]));
      const double fm = 0.5 * (lm[k] + l0[k]) * ((xp[k] - xm2[k]) - 3.0 * (x0[k] - xm[k]));
      o[k] -= c * (fp - fm);
    }
  }
}

/// The fourth-difference dissipation along z of field fi (coefficient eps) in the column
/// at `base`, added to its Euler update; with `walls`, also through the faces next to the
/// walls (the ghost closure below). With kappa2 > 0, the Jameson–Schmidt–Turkel switched
/// form instead (ReferenceControls::temperature_sensor_dissipation): face flux
/// λ̄ [ε₄ (X_{k+2} − 3X_{k+1} + 3X_k − X_{k−1}) − ε₂ (X_{k+1} − X_k)], ε₂ = κ₂ max(s_k,
/// s_{k+1}), s_k = |X_{k+1} − 2X_k + X_{k−1}|/(X_{k+1} + 2X_k + X_{k−1}) (≈ 1 on a 2Δz
/// ripple or a jump of a positive field, O(Δz²) where it is smooth), ε₄ = max(0, eps − ε₂):
/// monotone where the sensor fires, the fourth difference elsewhere.
SHAKEN_REF_TEMPLATE
void SHAKEN_REF::vertical_dissipation(int fi, std::size_t base, double dt, double eps, bool walls,
                                      double kappa2) {
  const int nz = grid_.nz();
  const double* x = st_.fields[fi].data() + base;
  const double* l = lam_.data() + base;
  double* f = tmp1_.data() + base;  // f[k]: face k + 1/2
  f[0] = 0.0;
  f[nz - 2] = 0.0;
  double* o = next_[fi].data() + base;
  // every loop on batches of consecutive faces or nodes (then a scalar tail): the arrays
  // are distinct, so each face and node is one expression of its neighbours
  const auto d3 = [&]<class T>(int k) {  // X_{k+2} − 3X_{k+1} + 3X_k − X_{k−1}
    return simd::load<T>(x + k + 2) - T(3.0) * simd::load<T>(x + k + 1) + T(3.0) * simd::load<T>(x + k) -
           simd::load<T>(x + k - 1);
  };
  const auto lbar = [&]<class T>(int k) { return T(0.5) * (simd::load<T>(l + k) + simd::load<T>(l + k + 1)); };
  const auto update = [&](double c) {
    simd::for_batches<Width>(1, nz - 1, [&](int k, auto v) {
      using T = decltype(v);
      simd::store(o + k, simd::load<T>(o + k) - T(c) * (simd::load<T>(f + k) - simd::load<T>(f + k - 1)));
    });
  };
  if (kappa2 > 0.0) {
    // The sensor s_k of nodes 1 ... nz-2, once per node, into f[k] (2X_k is exact, so the
    // sensor has the same value batched or scalar, fused or not); then each face flux
    // overwrites f[k] after reading s_k = f[k] and s_{k+1} = f[k+1]: a batch of faces loads
    // both before it stores, and the batches go up in k, so no s is read after its face
    // has overwritten it.
    simd::for_batches<Width>(1, nz - 1, [&](int k, auto v) {
      using T = decltype(v);
      using std::abs;
      const T xm = simd::load<T>(x + k - 1), x0 = simd::load<T>(x + k), xp = simd::load<T>(x + k + 1);
      const T den = xp + T(2.0) * x0 + xm, num = abs(xp - T(2.0) * x0 + xm);
      simd::store(f + k, simd::select(den > T(0.0), num / den, T(0.0)));
    });
    simd::for_batches<Width>(1, nz - 2, [&](int k, auto v) {
      using T = decltype(v);
      const T e2 = T(kappa2) * simd::vmax(simd::load<T>(f + k), simd::load<T>(f + k + 1));
      const T e4 = simd::vmax(T(0.0), T(eps) - e2);
      const T dx = simd::load<T>(x + k + 1) - simd::load<T>(x + k);
      simd::store(f + k, lbar.template operator()<T>(k) * (e4 * d3.template operator()<T>(k) - e2 * dx));
    });
    f[nz - 2] = 0.0;
    update(dt / grid_.dz());
    return;
  }
  const double c = dt * eps / grid_.dz();
  simd::for_batches<Width>(1, nz - 2, [&](int k, auto v) {
    using T = decltype(v);
    simd::store(f + k, lbar.template operator()<T>(k) * d3.template operator()<T>(k));
  });
  if (walls) {
    // Ghost x_{-1} = x_1 - 2Δz x'_0 with the wall slope from the even nodes alone,
    // x'_0 = (-3x_0 + 4x_2 - x_4)/(4Δz): the odd-even mode looks constant to it, so for
    // that mode the face flux is the interior one (8 per unit amplitude), while it is
    // O(Δz³) for a smooth profile (zero for quadratics), as in the interior. (A plain
    // mirror ghost, x_{-1} = x_1, gives 2Δz |x'_0| for a sloped profile such as the
    // hydrostatic one: a wall-node rate -4 ε₄ λ x'_0/x_0 that does not vanish with Δz.)
    // Mirrored at the ceiling (nz >= 5 is guaranteed by Solver::validate). The wall
    // node's control volume is half a cell and the wall face carries no flux, so the
    // wall node changes by 2c f.
    const int t = nz - 2;
    f[0] = 0.5 * (l[0] + l[1]) * (3.0 * x[2] - 4.0 * x[1] + 1.5 * x[0] - 0.5 * x[4]);
    f[t] =
        -0.5 * (l[t] + l[t + 1]) * (3.0 * x[t - 1] - 4.0 * x[t] + 1.5 * x[t + 1] - 0.5 * x[t - 3]);
    o[0] -= 2.0 * c * f[0];
    o[nz - 1] += 2.0 * c * f[t];
  }
  update(c);
}

SHAKEN_REF_TEMPLATE
template <int W>
double SHAKEN_REF::node_stress(const Column<D>& col, std::size_t k) const {
  const std::size_t i = col.base + k;
  const auto cl = Model::closures(st_.fields[Fi::n][i], st_.fields[Fi::T][i], prm_.model);
  double du[D][D];
  static_for<D>([&](auto a) {
    static_for<D>(
        [&](auto b) { du[a][b] = d<double, W, b>(st_.fields[Fi::u0 + a].data(), col, k); });
  });
  double div = 0.0;
  for (int a = 0; a < D; ++a) div += du[a][a];
  const double tzz = kernels::ViscousStress<double, Model::particle_dim>(cl.mu, cl.lambda)
                         .diagonal(du[vz][vz], div);
  return cl.p - tzz;
}

/// Returns dt (Π_zz(plate) - Π_zz(ceiling)).
SHAKEN_REF_TEMPLATE
double SHAKEN_REF::accumulate_stress(double dt) {
  // Π_zz = p - τ_zz at the wall nodes, from pass A's arrays (state at the step start)
  const std::size_t top = static_cast<std::size_t>(grid_.nz() - 1);
  for (std::size_t c : mine_) {
    const std::size_t b = cols_[c].base;
    walls_[2 * c] = p_[b] - tau_[vz][b];
    walls_[2 * c + 1] = p_[b + top] - tau_[vz][b + top];
  }
  const auto [pl, ce] = sum_walls();
  const double nc = static_cast<double>(cols_.size());
  st_.plate_stress_integral += dt * pl / nc;
  st_.ceiling_stress_integral += dt * ce / nc;
  st_.stress_time += dt;
  return dt * (pl - ce) / nc;
}

#undef SHAKEN_REF
#undef SHAKEN_REF_TEMPLATE

}  // namespace shaken::hydro::detail
