// libFuzzer harness: restored MD states (issue 26, item 6). The input is read as a 1-D
// state -- the clock, then (r, v, t) of up to 16 rods -- in a column of height 30 above a
// plate at rest. md::validate_start_state must refuse it (InvalidParameter) or accept it;
// an accepted state must build a simulator and run 2000 events without undefined
// behaviour and without an event-time regression (which would mean the check let through a
// state the simulator cannot continue); a stall is an allowed ending.
#include <cstdint>
#include <cstring>
#include <vector>

#include "shaken/core/stall.hpp"
#include "shaken/md/simulator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace md = shaken::md;
  std::vector<double> v(size / sizeof(double));
  if (!v.empty()) std::memcpy(v.data(), data, v.size() * sizeof(double));
  if (v.size() < 4) return 0;
  const std::size_t n = std::min<std::size_t>((v.size() - 1) / 3, 16);
  md::Params<1, md::restitution::Constant> p;
  p.layer = shaken::Layer<1>::with_particles({}, 30.0, static_cast<std::int64_t>(n));
  p.restitution = md::restitution::Constant{0.9, 1e-2};
  p.stall = shaken::StallRule{md::kPollEvents, 1e-6};
  md::State<1> s;
  s.time = v[0];
  s.particles.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.particles[i].r[0] = v[1 + 3 * i];
    s.particles[i].v[0] = v[2 + 3 * i];
    s.particles[i].t = v[3 + 3 * i];
  }
  try {
    md::validate_start_state<1>(s.particles, s.time, p.layer, p.plate, p.gravity, false);
  } catch (const shaken::InvalidParameter&) {
    return 0;  // refused: fine
  }
  try {
    md::EventDriven<1, md::restitution::Constant> sim(p, s);
    for (int k = 0; k < 2000 && sim.step(); ++k) {
    }
  } catch (const md::EventTimeRegression&) {
    __builtin_trap();  // an accepted state the simulator cannot continue
  } catch (const shaken::Stalled&) {
  }
  return 0;
}
