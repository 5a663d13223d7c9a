// Closure golden values (physics.md §6.2), limits, sound speed (§6.10), and the SIMD
// path of the closure kernel against the scalar path.
#include <cmath>
#include <random>
#include <vector>

#include <doctest/doctest.h>

#include "shaken/hydro/model.hpp"

using namespace shaken::hydro;
using model::ContactValue;
using model::PressureFactor;
using model::Transport;

namespace {
constexpr double pi = 3.14159265358979323846;
// Relative agreement to 1e-6, but the golden tables print 7-8 significant figures: the
// tolerance is the larger of 1e-6 and half a unit of the last printed digit.
void check_golden(double computed, double printed, double half_ulp) {
  const double tol = std::max(1e-6 * std::abs(printed), half_ulp);
  CHECK(std::abs(computed - printed) <= tol);
}
}  // namespace

TEST_CASE("3-D reference closures match the golden table of physics.md 6.2") {
  struct Row {
    double nu, T, n, G, eT, p1, p2, mu, lam, kap, gam;
  };
  const Row rows[] = {
      {0.05, 0.25, 0.0954930, 0.0560719, 0.9405396, 0.0289600, 0.0292277, 0.0171542, 0.0040279,
       0.0907195, 0.0005229},
      {0.30, 1.00, 0.5729578, 0.6143242, 0.9, 1.9104887, 1.9808851, 0.5701749, 0.5295586,
       2.4482633, 0.4527726},
      {0.30, 4.00, 0.5729578, 0.6143242, 0.9, 7.6419549, 7.9235404, 1.1403498, 1.0591172,
       4.8965266, 3.6221809},
      {0.55, 2.00, 1.0504226, 4.0804953, 0.9, 34.676304, 36.390802, 7.3432581, 9.1198089,
       28.235193, 15.594873},
  };
  for (const Row& r : rows) {
    CAPTURE(r.nu);
    CAPTURE(r.T);
    const double n = 6.0 * r.nu / pi;
    check_golden(n, r.n, 5e-8);
    model::Spheres::Params prm;  // e = 0.9, factor two, reference transport, e_T on
    const auto c2 = model::Spheres::closures(n, r.T, prm);
    check_golden(c2.G, r.G, 5e-8);
    check_golden(model::Spheres::restitution(r.T, prm), r.eT, 5e-8);
    check_golden(c2.p, r.p2, 5e-8);
    check_golden(c2.mu, r.mu, 5e-8);
    check_golden(c2.lambda, r.lam, 5e-8);
    check_golden(c2.kappa, r.kap, 5e-8);
    check_golden(c2.gamma, r.gam, 5e-8);
    prm.pressure_factor = PressureFactor::one_plus_e;
    check_golden(model::Spheres::closures(n, r.T, prm).p, r.p1, 5e-8);
  }
}

TEST_CASE("3-D reference contact value against the printed table") {
  const double nu[] = {0.01, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  const double ref[] = {1.027582, 1.246041, 1.562632, 2.047747, 2.911537, 4.916811, 14.921162};
  const double cs[] = {1.025457, 1.303155, 1.757812, 2.478134, 3.703704, 6.000000, 10.937500};
  model::Spheres::Params prm;
  for (int i = 0; i < 7; ++i) {
    CAPTURE(nu[i]);
    check_golden(model::Spheres::chi(nu[i], prm), ref[i], 5e-7);
    prm.chi = ContactValue::carnahan_starling;
    check_golden(model::Spheres::chi(nu[i], prm), cs[i], 5e-7);
    prm.chi = ContactValue::reference;
  }
}

TEST_CASE("2-D reference-style closures match physics.md 6.2") {
  model::Disks::Params prm;
  prm.pressure_factor = PressureFactor::one_plus_e;
  const double phi = 0.3, n = 4.0 * phi / pi;
  const auto c = model::Disks::closures(n, 1.0, prm);
  check_golden(model::Disks::chi(phi, prm), 1.780760, 5e-7);
  check_golden(c.G, 0.534228, 5e-7);
  check_golden(c.p, 0.769686, 5e-7);
  check_golden(c.mu, 0.329596, 5e-7);
  check_golden(c.lambda, 0.230257, 5e-7);
  check_golden(c.kappa, 1.652696, 5e-7);
  check_golden(c.gamma, 0.087498, 5e-7);
  // Henderson contact value (physics.md 3.5): 1.7730 at 0.3, 4.609 at 0.6.
  prm.chi = ContactValue::carnahan_starling;
  CHECK(model::Disks::chi(0.3, prm) == doctest::Approx(1.7730).epsilon(5e-5 / 1.773));
  CHECK(model::Disks::chi(0.6, prm) == doctest::Approx(4.609).epsilon(5e-4 / 4.609));
}

TEST_CASE("full Enskog transport adds exactly the dilute 1/G terms (physics.md 3.2 item 1)") {
  model::Spheres::Params ref, ens;
  ens.transport = Transport::enskog_full;
  const double nu = 0.3, n = 6.0 * nu / pi;
  const auto a = model::Spheres::closures(n, 1.0, ref);
  const auto b = model::Spheres::closures(n, 1.0, ens);
  // The document's worked example: mu_E = 0.6563, kappa_E = 2.7711 at nu = 0.3, T = 1.
  CHECK(b.mu == doctest::Approx(0.6563).epsilon(1e-4));
  CHECK(b.kappa == doctest::Approx(2.7711).epsilon(1e-4));
  const double chi = model::Spheres::chi(nu, ref);
  CHECK(b.mu - a.mu == doctest::Approx(5.0 / 16.0 / std::sqrt(pi) / chi).epsilon(1e-12));
  CHECK(b.kappa - a.kappa == doctest::Approx(75.0 / 64.0 / std::sqrt(pi) / chi).epsilon(1e-12));
  CHECK(b.lambda == a.lambda);
  // Enskog structure: the purely collisional shear part (the 12/π term) is (3/5) lambda.
  const double mu_coll = std::sqrt(pi) / 6.0 * n * 0.8 * (12.0 / pi) * a.G;
  CHECK(mu_coll == doctest::Approx(0.6 * a.lambda).epsilon(1e-12));
}

TEST_CASE_TEMPLATE("close-packing limit (Z-1)(1 - nu/nu_max) -> d", M, model::Spheres,
                   model::Disks) {
  typename M::Params prm;
  prm.pressure_factor = PressureFactor::two;  // the elastic 2^{d-1} factor of §3.7
  double prev = 0.0;
  for (double eps : {1e-3, 1e-4, 1e-5}) {
    const double nu = M::nu_max * (1.0 - eps);
    const double Z = M::compressibility(nu / M::volume, prm);
    const double lim = (Z - 1.0) * eps;
    CHECK(std::abs(lim - M::particle_dim) < 2.0 * M::particle_dim * eps * 10.0);
    if (prev != 0.0) CHECK(std::abs(lim - M::particle_dim) < std::abs(prev - M::particle_dim));
    prev = lim;
  }
}

TEST_CASE_TEMPLATE("dilute limit: mu/n, kappa/n, lambda/n finite and G -> 0", M, model::Spheres,
                   model::Disks) {
  typename M::Params prm;
  {
    const double t = 2.0;
    const auto a = M::closures(1e-10, t, prm);
    const auto b = M::closures(1e-14, t, prm);
    CHECK(std::isfinite(a.mu / 1e-10));
    CHECK(a.mu / 1e-10 == doctest::Approx(b.mu / 1e-14).epsilon(1e-6));
    CHECK(a.kappa / 1e-10 == doctest::Approx(b.kappa / 1e-14).epsilon(1e-6));
    CHECK(a.lambda / 1e-10 < 1e-8);
    CHECK(a.G < 1e-9);
    CHECK(a.p / 1e-10 == doctest::Approx(t).epsilon(1e-8));  // ideal gas p = nT
  }
  // With the full Enskog terms mu and kappa tend to the finite dilute-gas values instead
  // (so mu/n diverges, physics.md 7.2): (5/16)√(T/π) and (75/64)√(T/π) in 3-D,
  // (1/2)√(T/π) and 2√(T/π) in 2-D.
  prm.transport = Transport::enskog_full;
  const auto c = M::closures(1e-13, 2.0, prm);
  const double r = std::sqrt(2.0 / pi);
  CHECK(c.mu == doctest::Approx(M::particle_dim == 3 ? 5.0 / 16.0 * r : 0.5 * r).epsilon(1e-9));
  CHECK(c.kappa == doctest::Approx(M::particle_dim == 3 ? 75.0 / 64.0 * r : 2.0 * r).epsilon(1e-9));
  // Reference 3-D dilute diffusivity limits: (√π/6)√T and (15√π/16)√T.
  if constexpr (M::particle_dim == 3) {
    const auto c = M::closures(1e-12, 4.0, typename M::Params{});
    CHECK(c.mu / 1e-12 == doctest::Approx(std::sqrt(pi) / 6.0 * 2.0).epsilon(1e-9));
    CHECK(c.kappa / 1e-12 == doctest::Approx(15.0 * std::sqrt(pi) / 16.0 * 2.0).epsilon(1e-9));
  }
}

TEST_CASE("temperature-dependent restitution: continuous at T = 1, -> 1 as T -> 0, switchable") {
  model::Spheres::Params prm;
  CHECK(model::Spheres::restitution(1.0 - 1e-12, prm) == doctest::Approx(0.9).epsilon(1e-10));
  CHECK(model::Spheres::restitution(0.0, prm) == 1.0);
  CHECK(model::Spheres::restitution(5.0, prm) == 0.9);
  prm.restitution_T_dependence = false;
  CHECK(model::Spheres::restitution(0.25, prm) == 0.9);
  // Haff form of the cooling (3.2 item 4): (2/3) gamma / n = (8/√π)(1 - e_T²) G T^{3/2}.
  model::Spheres::Params p2;
  const double n = 0.4, t = 0.3, eT = model::Spheres::restitution(t, p2);
  const auto c = model::Spheres::closures(n, t, p2);
  CHECK(2.0 / 3.0 * c.gamma / n ==
        doctest::Approx(8.0 / std::sqrt(pi) * (1 - eT * eT) * c.G * t * std::sqrt(t)));
}

TEST_CASE("sound speed squared matches physics.md 6.10") {
  model::Spheres::Params prm;
  prm.e = 1.0;
  const double nus[] = {0.01, 0.1, 0.3};
  const double c2[] = {1.805786, 3.599947, 16.114536};
  for (int i = 0; i < 3; ++i)
    check_golden(model::Spheres::sound_speed2(6.0 * nus[i] / pi, 1.0, prm), c2[i], 5e-7);
  // Dilute limit 5/3, and the ideal gas gamma T.
  CHECK(model::Spheres::sound_speed2(1e-12, 1.0, prm) == doctest::Approx(5.0 / 3.0));
  CHECK(model::IdealGas::sound_speed2(1.0, 2.0, {1.4}) == doctest::Approx(2.8));
  // c² = (dp/dn)_s checked by a finite difference along an adiabat:
  // d s = 0 <=> c_v dT/T = (p/(nT)) dn/n, i.e. dT/dn = p/(n² c_v).
  for (auto chi : {ContactValue::reference, ContactValue::carnahan_starling}) {
    prm.chi = chi;
    const double n = 0.5, t = 1.3, h = 1e-5;
    auto p_at = [&](double dn) {
      const double pn = model::Spheres::closures(n, t, prm).p;
      const double tt = t + pn / (n * n * 1.5) * dn;  // first order is enough for O(h²)
      return model::Spheres::closures(n + dn, tt, prm).p;
    };
    // central difference of p along the adiabat (the O(dn²) T-correction cancels)
    const double fd = (p_at(h) - p_at(-h)) / (2 * h);
    CHECK(model::Spheres::sound_speed2(n, t, prm) == doctest::Approx(fd).epsilon(1e-6));
  }
}

TEST_CASE_TEMPLATE("SIMD closures equal the scalar path", M, model::Spheres, model::Disks) {
  using B = xsimd::batch<double>;
  typename M::Params prm;
  prm.transport = Transport::enskog_full;
  alignas(64) double n[B::size], t[B::size], out[6][B::size];
  for (std::size_t i = 0; i < B::size; ++i) {
    n[i] = 0.02 + 0.13 * static_cast<double>(i);
    t[i] = 0.05 + 0.37 * static_cast<double>(i);
  }
  const auto c = M::closures(B::load_aligned(n), B::load_aligned(t), prm);
  c.p.store_aligned(out[0]);
  c.mu.store_aligned(out[1]);
  c.lambda.store_aligned(out[2]);
  c.kappa.store_aligned(out[3]);
  c.gamma.store_aligned(out[4]);
  M::sound_speed2(B::load_aligned(n), B::load_aligned(t), prm).store_aligned(out[5]);
  for (std::size_t i = 0; i < B::size; ++i) {
    const auto s = M::closures(n[i], t[i], prm);
    // xsimd's exp/log are accurate to a few ulp; allow 1e-13 relative.
    CHECK(out[0][i] == doctest::Approx(s.p).epsilon(1e-13));
    CHECK(out[1][i] == doctest::Approx(s.mu).epsilon(1e-13));
    CHECK(out[2][i] == doctest::Approx(s.lambda).epsilon(1e-13));
    CHECK(out[3][i] == doctest::Approx(s.kappa).epsilon(1e-13));
    CHECK(out[4][i] == doctest::Approx(s.gamma).epsilon(1e-13));
    CHECK(out[5][i] == doctest::Approx(M::sound_speed2(n[i], t[i], prm)).epsilon(1e-13));
  }
}

TEST_CASE_TEMPLATE("closures_and_rates equals closures, sound_speed2 and cooling_rate_bound exactly", M,
                   model::Spheres, model::Disks, model::IdealGas) {
  typename M::Params prm;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> un(0.0, 1.3), ut(0.0, 3.0);
  for (int i = 0; i < 2000; ++i) {
    // include n = 0, T = 0 and T > gσ (e_T switches off), and negative inputs (clamped)
    const double n = i % 97 == 0 ? 0.0 : (i % 89 == 0 ? -0.1 : un(rng));
    const double t = i % 83 == 0 ? 0.0 : (i % 79 == 0 ? -0.2 : ut(rng));
    const auto ls = closures_and_rates<M>(n, t, prm);
    const auto c = M::closures(n, t, prm);
    CAPTURE(n);
    CAPTURE(t);
    REQUIRE(ls.cl.p == c.p);
    REQUIRE(ls.cl.mu == c.mu);
    REQUIRE(ls.cl.lambda == c.lambda);
    REQUIRE(ls.cl.kappa == c.kappa);
    REQUIRE(ls.cl.gamma == c.gamma);
    REQUIRE(ls.cl.G == c.G);
    REQUIRE(ls.c2 == M::sound_speed2(n, t, prm));
    REQUIRE(ls.cool == M::cooling_rate_bound(n, t, prm));
  }
}

TEST_CASE_TEMPLATE("pressure_and_sound_speed2 (scheme M's face states) equals closures_and_rates' p and c2 exactly",
                   M, model::Spheres, model::Disks) {
  using B = xsimd::batch<double>;
  typename M::Params prm;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> un(0.0, 1.3), ut(0.0, 3.0);
  alignas(64) double n[B::size], t[B::size], p[B::size], c2[B::size];
  for (int i = 0; i < 500; ++i) {
    for (std::size_t l = 0; l < B::size; ++l) {
      n[l] = (i + l) % 13 == 0 ? 0.0 : un(rng);
      t[l] = (i + l) % 11 == 0 ? 0.0 : ut(rng);
    }
    B pb, cb;
    M::pressure_and_sound_speed2(B::load_aligned(n), B::load_aligned(t), prm, pb, cb);
    const auto lb = M::closures_and_rates(B::load_aligned(n), B::load_aligned(t), prm);
    pb.store_aligned(p);
    cb.store_aligned(c2);
    alignas(64) double pw[B::size], cw[B::size];
    lb.cl.p.store_aligned(pw);
    lb.c2.store_aligned(cw);
    for (std::size_t l = 0; l < B::size; ++l) {
      CAPTURE(n[l]);
      CAPTURE(t[l]);
      REQUIRE(p[l] == pw[l]);
      REQUIRE(c2[l] == cw[l]);
      double ps = 0.0, cs = 0.0;
      M::pressure_and_sound_speed2(n[l], t[l], prm, ps, cs);
      const auto ls = M::closures_and_rates(n[l], t[l], prm);
      REQUIRE(ps == ls.cl.p);
      REQUIRE(cs == ls.c2);
    }
  }
}
