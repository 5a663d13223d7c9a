// Prints the parameter sets of the reference study (Bougie, Policht & Kreft Pearce 2012):
// for S = 8 and S = 50 and the four accelerations, the plate's frequency, amplitude and
// period, and the size of the layer.
#include <cstdio>

#include <shaken/core.hpp>

int main() {
  const double H = 4.30;
  const auto layer = shaken::Layer<3>::from_poured_depth({22.0, 22.0}, 320.0, H);
  std::printf("layer: %lld spheres in 22 x 22 x 320, hold-up m_t = %.4f, M = %.4f per sigma^2\n",
              static_cast<long long>(layer.N), layer.mass_holdup(), layer.column_density());
  std::printf("%5s %6s %8s %9s %9s %9s %9s\n", "S", "Gamma", "f*", "f", "A", "period",
              "250 per.");
  for (double S : {8.0, 50.0})
    for (double Gamma : {2.84, 5.68, 28.3, 56.5}) {
      const auto p = shaken::Shaking::from_S_Gamma(S, Gamma, H);
      std::printf("%5.0f %6.2f %8.4f %9.5f %9.4f %9.4f %9.1f\n", S, Gamma, p.fstar, p.frequency,
                  p.amplitude, p.period(), 250 * p.period());
    }
}
