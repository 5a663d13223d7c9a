#pragma once
// Phase-resolved and time-averaged profiles (physics.md §5.1–5.2).
// Samples arrive with a phase index p in [0, n_phases) (8 per cycle in [P12]: f t mod 1 =
// p/8). For each phase and over all samples the accumulator returns the mean
//     X̄_k = Σ_s w_{s,k} X_{s,k} / Σ_s w_{s,k}
// with weights w = 1 (ν: a plain mean, including the zeros below a raised plate) or
// w = n (continuum T: density-weighted, so that the time average of T weights hot dilute
// instants as the MD's pooled estimator does [CHOSEN, docs/choices.md]). A bin whose
// total weight is zero has no mean: it is NaN ("masked") in the result.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "shaken/core/error.hpp"

namespace shaken::analysis {

class PhaseAccumulator {
 public:
  PhaseAccumulator(std::size_t n_phases, std::size_t n_bins)
      : n_phases_(n_phases), n_bins_(n_bins),
        sum_(n_phases * n_bins, 0.0), weight_(n_phases * n_bins, 0.0), samples_(n_phases, 0) {
    if (n_phases == 0) throw InvalidParameter("n_phases", "0", "[1, inf)");
    if (n_bins == 0) throw InvalidParameter("n_bins", "0", "[1, inf)");
  }

  std::size_t n_phases() const noexcept { return n_phases_; }
  std::size_t n_bins() const noexcept { return n_bins_; }
  std::size_t samples(std::size_t phase) const { return samples_.at(phase); }
  std::size_t samples() const noexcept {
    std::size_t s = 0;
    for (auto c : samples_) s += c;
    return s;
  }

  /// Adds one sample at `phase`; `weights` may be empty (all weights 1).
  void add(std::size_t phase, const std::vector<double>& values,
           const std::vector<double>& weights = {}) {
    if (phase >= n_phases_)
      throw InvalidParameter("phase", std::to_string(phase),
                             "[0, " + std::to_string(n_phases_ - 1) + "]");
    if (values.size() != n_bins_ || (!weights.empty() && weights.size() != n_bins_))
      throw InvalidParameter("profile length", std::to_string(values.size()),
                             "exactly " + std::to_string(n_bins_) + " bins");
    double* s = &sum_[phase * n_bins_];
    double* w = &weight_[phase * n_bins_];
    for (std::size_t k = 0; k < n_bins_; ++k) {
      const double wk = weights.empty() ? 1.0 : weights[k];
      s[k] += wk * values[k];
      w[k] += wk;
    }
    ++samples_[phase];
  }

  /// Raw accumulator state (Σ w x, Σ w per phase and bin, samples per phase), e.g. for
  /// a checkpoint; `restore` puts it back exactly.
  const std::vector<double>& raw_sums() const noexcept { return sum_; }
  const std::vector<double>& raw_weights() const noexcept { return weight_; }
  const std::vector<std::size_t>& raw_samples() const noexcept { return samples_; }
  void restore(std::vector<double> sums, std::vector<double> weights,
               std::vector<std::size_t> samples) {
    if (sums.size() != sum_.size() || weights.size() != weight_.size() ||
        samples.size() != samples_.size())
      throw InvalidParameter("accumulator state", std::to_string(sums.size()) + " values",
                             "exactly " + std::to_string(sum_.size()) + " values");
    sum_ = std::move(sums);
    weight_ = std::move(weights);
    samples_ = std::move(samples);
  }

  /// Mean at one phase.
  std::vector<double> mean(std::size_t phase) const {
    if (phase >= n_phases_)
      throw InvalidParameter("phase", std::to_string(phase),
                             "[0, " + std::to_string(n_phases_ - 1) + "]");
    std::vector<double> out(n_bins_);
    for (std::size_t k = 0; k < n_bins_; ++k)
      out[k] = ratio(sum_[phase * n_bins_ + k], weight_[phase * n_bins_ + k]);
    return out;
  }

  /// Mean over all samples of all phases (the time average).
  std::vector<double> mean() const {
    std::vector<double> out(n_bins_);
    for (std::size_t k = 0; k < n_bins_; ++k) {
      double s = 0.0, w = 0.0;
      for (std::size_t p = 0; p < n_phases_; ++p) {
        s += sum_[p * n_bins_ + k];
        w += weight_[p * n_bins_ + k];
      }
      out[k] = ratio(s, w);
    }
    return out;
  }

 private:
  static double ratio(double s, double w) {
    return w > 0.0 ? s / w : std::numeric_limits<double>::quiet_NaN();
  }
  std::size_t n_phases_, n_bins_;
  std::vector<double> sum_, weight_;
  std::vector<std::size_t> samples_;
};

}  // namespace shaken::analysis
