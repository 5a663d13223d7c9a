#include <cmath>
#include <string>

#include <doctest/doctest.h>

#include "shaken/core/shaking.hpp"
#include "shaken/version.hpp"

using shaken::Shaking;

namespace {
// `computed` agrees with a table entry to every digit the table prints: within half a
// unit of the entry's last printed digit. (The table prints most columns to 4-5
// significant figures, and the plate travel and run length to 3 decimals or 1 decimal.)
bool matches_printed(double computed, const std::string& printed) {
  const auto dot = printed.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
  return std::abs(computed - std::stod(printed)) <= 0.5 * std::pow(10.0, -decimals);
}
// Number of significant figures printed (leading zeros do not count).
int sig_figs(const std::string& printed) {
  int n = 0;
  bool leading = true;
  for (char c : printed) {
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++n;
  }
  return n;
}

// physics.md §1.3, the parameter sets of the reference study (H = 4.30), as printed.
struct Row {
  double S, Gamma;
  std::string fstar, f, A, travel, period, run250;
};
const Row table[] = {
    {8, 2.84, "0.3314", "0.15981", "2.8169", "5.634", "6.2576", "1564.4"},
    {8, 5.68, "0.6628", "0.31961", "1.4085", "2.817", "3.1288", "782.2"},
    {8, 28.3, "3.3021", "1.59243", "0.2827", "0.565", "0.6280", "157.0"},
    {8, 56.5, "6.5926", "3.17924", "0.1416", "0.283", "0.3145", "78.6"},
    {50, 2.84, "0.1326", "0.06392", "17.606", "35.211", "15.644", "3911.0"},
    {50, 5.68, "0.2651", "0.12784", "8.8028", "17.606", "7.8220", "1955.5"},
    {50, 28.3, "1.3209", "0.63697", "1.7668", "3.534", "1.5699", "392.5"},
    {50, 56.5, "2.6370", "1.27170", "0.8850", "1.770", "0.7864", "196.6"},
};
}  // namespace

TEST_CASE("parameter table of the reference study to every printed digit (>= 4 s.f.)") {
  for (const Row& r : table) {
    CAPTURE(r.S);
    CAPTURE(r.Gamma);
    const Shaking p = Shaking::from_S_Gamma(r.S, r.Gamma, 4.30);
    // f*, f, A and the period are printed to at least 4 significant figures.
    for (const std::string* s : {&r.fstar, &r.f, &r.A, &r.period}) CHECK(sig_figs(*s) >= 4);
    CHECK(matches_printed(p.fstar, r.fstar));
    CHECK(matches_printed(p.frequency, r.f));
    CHECK(matches_printed(p.amplitude, r.A));
    CHECK(matches_printed(2.0 * p.amplitude, r.travel));
    CHECK(matches_printed(p.period(), r.period));
    CHECK(matches_printed(250.0 * p.period(), r.run250));
    CHECK(p.Vb() == doctest::Approx(std::sqrt(r.S / 2.0)).epsilon(1e-14));
    CHECK(p.plate_velocity_amplitude() == doctest::Approx(std::sqrt(r.S)).epsilon(1e-14));
  }
}

TEST_CASE("S, Gamma and f* convert both ways") {
  const Shaking a = Shaking::from_S_Gamma(8.0, 56.5, 4.30);
  const Shaking b = Shaking::from_Gamma_fstar(a.Gamma, a.fstar, 4.30);
  CHECK(b.S == doctest::Approx(8.0).epsilon(1e-13));
  CHECK(b.amplitude == doctest::Approx(a.amplitude).epsilon(1e-13));
  CHECK(b.frequency == doctest::Approx(a.frequency).epsilon(1e-13));
  const Shaking c = Shaking::from_amplitude_frequency(a.amplitude, a.frequency, 4.30);
  CHECK(c.Gamma == doctest::Approx(56.5).epsilon(1e-13));
  CHECK(c.S == doctest::Approx(8.0).epsilon(1e-13));
  // S = (Γ/f*)² H/(4π²): the definition, checked independently of the constructors.
  CHECK((a.Gamma / a.fstar) * (a.Gamma / a.fstar) * 4.30 / (4.0 * M_PI * M_PI) ==
        doctest::Approx(8.0).epsilon(1e-13));
  // Γ = A ω²
  CHECK(a.amplitude * a.omega * a.omega == doctest::Approx(56.5).epsilon(1e-13));
}

TEST_CASE("from S and f*: Gamma = f* sqrt(4 pi^2 S / H) (physics.md §1.2)") {
  // physics.md §1.3 as printed: (S, f*) = (8, 0.6628) and (50, 2.6370) are Γ = 5.68 and 56.5.
  CHECK(Shaking::from_S_fstar(8.0, 0.6628, 4.30).Gamma == doctest::Approx(5.68).epsilon(1e-4));
  CHECK(Shaking::from_S_fstar(50.0, 2.6370, 4.30).Gamma == doctest::Approx(56.5).epsilon(1e-4));
  for (const double S : {0.37, 8.0, 50.0})
    for (const double fstar : {0.1, 0.6628, 1.3}) {
      CAPTURE(S);
      CAPTURE(fstar);
      const Shaking p = Shaking::from_S_fstar(S, fstar, 4.30);
      // S = (Γ/f*)² H/(4π²), the definition, and the given f* back
      CHECK((p.Gamma / fstar) * (p.Gamma / fstar) * 4.30 / (4.0 * M_PI * M_PI) ==
            doctest::Approx(S).epsilon(1e-13));
      CHECK(p.S == S);
      CHECK(p.fstar == doctest::Approx(fstar).epsilon(1e-13));
      CHECK(p.amplitude * p.omega * p.omega == doctest::Approx(p.Gamma).epsilon(1e-13));
    }
  CHECK_THROWS_AS(Shaking::from_S_fstar(0.0, 0.5, 4.30), shaken::InvalidParameter);
  CHECK_THROWS_AS(Shaking::from_S_fstar(8.0, -0.5, 4.30), shaken::InvalidParameter);
  CHECK_THROWS_AS(Shaking::from_S_fstar(8.0, 0.5, 0.0), shaken::InvalidParameter);
}

TEST_CASE("the column-mass convention for f* realises a larger S (physics.md §7.3)") {
  // f = f*/sqrt(H/0.9): fed the paper's f* = 0.6628 at Γ = 5.68, S becomes 8/0.9 ≈ 8.89.
  const Shaking p = Shaking::from_Gamma_fstar(5.68, 0.66277, 4.30 / 0.9);
  CHECK(p.S == doctest::Approx(8.0 / 0.9).epsilon(2e-4));
}

TEST_CASE("library version agrees with the CMake project version") {
  CHECK(std::string(shaken::version_string) == SHAKEN_CMAKE_VERSION);
}
