#pragma once
// Power spectrum of the z_max series (physics.md §5.4).
// An exact DFT (no FFT): P_k = |Σ_j x_j e^{-2πi jk/M}|², unnormalised, no window and no
// mean subtraction, for k = k_lo..k_hi. The twiddle e^{-2πi jk/M} is computed from the
// reduced index (jk mod M), so rounding does not grow with j k. For the protocol of
// [P12], M = 800 samples at Δt = 1/(8f), so bin k is the frequency f_k = k f/100 and
// f/100 <= f_r <= 4f is exactly k = 1..400 (k = 100 is the drive). Cost M (k_hi-k_lo+1)
// complex multiply-adds: 3.2e5 for the protocol, negligible.

#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include "shaken/core/error.hpp"

namespace shaken::analysis {

struct Spectrum {
  std::size_t k_lo = 1;
  std::vector<double> power;  ///< power[i] is P at bin k = k_lo + i
  double bin_frequency = 0.0; ///< frequency of bin 1 = 1/(M Δt)

  double frequency(std::size_t i) const noexcept {
    return bin_frequency * static_cast<double>(k_lo + i);
  }
};

/// Spectrum of x sampled at interval dt, over bins k_lo..k_hi (k_hi <= M/2).
inline Spectrum power_spectrum(const std::vector<double>& x, double dt, std::size_t k_lo,
                               std::size_t k_hi) {
  const std::size_t M = x.size();
  if (M < 2) throw InvalidParameter("samples", std::to_string(M), "[2, inf)");
  require_positive("dt", dt);
  if (k_lo > k_hi || k_hi > M / 2)
    throw InvalidParameter("k_hi", std::to_string(k_hi),
                           "[k_lo, M/2] = [" + std::to_string(k_lo) + ", " + std::to_string(M / 2) + "]");
  std::vector<std::complex<double>> twiddle(M);
  for (std::size_t r = 0; r < M; ++r) {
    const double a = -2.0 * std::numbers::pi * static_cast<double>(r) / static_cast<double>(M);
    twiddle[r] = {std::cos(a), std::sin(a)};
  }
  Spectrum s;
  s.k_lo = k_lo;
  s.bin_frequency = 1.0 / (static_cast<double>(M) * dt);
  s.power.resize(k_hi - k_lo + 1);
  for (std::size_t k = k_lo; k <= k_hi; ++k) {
    std::complex<double> sum = 0.0;
    std::size_t r = 0;  // (j k) mod M, updated incrementally
    for (std::size_t j = 0; j < M; ++j) {
      sum += x[j] * twiddle[r];
      r += k;
      if (r >= M) r -= M;
    }
    s.power[k - k_lo] = std::norm(sum);
  }
  return s;
}

struct SpectralPeak {
  std::size_t k = 0;        ///< bin of the maximum
  double power = 0.0;       ///< P_max
  double frequency = 0.0;   ///< f_{r,max}
};

/// Largest power and its bin (the first one if several are equal).
inline SpectralPeak spectral_peak(const Spectrum& s) {
  SpectralPeak p;
  for (std::size_t i = 0; i < s.power.size(); ++i)
    if (i == 0 || s.power[i] > p.power) {
      p.power = s.power[i];
      p.k = s.k_lo + i;
      p.frequency = s.frequency(i);
    }
  return p;
}

}  // namespace shaken::analysis
