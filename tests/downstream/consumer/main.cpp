#include <cstdio>

#include <shaken/shaken.hpp>

int main() {
  const auto layer = shaken::Layer<3>::from_poured_depth({22.0, 22.0}, 320.0, 4.30);
  const auto s = shaken::Shaking::from_S_Gamma(8.0, 56.5, 4.30);
  std::printf("consumer: N = %lld via %s (f* = %.4f, shaken %s)\n",
              static_cast<long long>(layer.N), CONSUME_VIA, s.fstar, shaken::version_string);
  return layer.N == 2311 ? 0 : 1;
}
