// io/md_state.hpp and io/hydro_state.hpp: the engines' states through a checkpoint payload,
// bit for bit, in the byte layout the command line wrote field by field before (so that the
// checkpoints of older runs still load).
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

#include <doctest/doctest.h>

#include "shaken/hydro.hpp"
#include "shaken/io/hydro_state.hpp"
#include "shaken/io/md_state.hpp"
#include "shaken/md.hpp"

using namespace shaken::io;

template <int D>
using Dim = std::integral_constant<int, D>;
TYPE_TO_STRING_AS("1D", Dim<1>);
TYPE_TO_STRING_AS("2D", Dim<2>);
TYPE_TO_STRING_AS("3D", Dim<3>);

namespace {
// Distinct values everywhere (a swapped pair of fields must show).
template <int D>
shaken::md::State<D> md_state() {
  shaken::md::State<D> st;
  st.time = 12.375;
  st.particles.resize(3);
  double x = 0.5;
  for (auto& q : st.particles) {
    for (int a = 0; a < D; ++a) q.r[a] = (x += 1.25);
    for (int a = 0; a < D; ++a) q.v[a] = -(x += 0.0625);
    q.t = (x += 1.0 / 3.0);
  }
  st.particles[1].v[0] = -0.0;
  st.counters.pair = 11;
  st.counters.plate = 12;
  st.counters.ceiling = 13;
  st.counters.cell = 14;
  st.counters.sample = 15;
  st.counters.cycle = 16;
  st.counters.stale = 17;
  st.counters.same_time = 18;
  st.counters.not_approaching = 19;
  st.counters.syncs = 20;
  st.counters.hash = 0x0123456789abcdefull;
  st.diagnostics.plate_impulse = 1.5;
  st.diagnostics.ceiling_impulse = 2.5;
  st.diagnostics.plate_work = 3.5;
  st.diagnostics.dissipated_pair = 4.5;
  st.diagnostics.dissipated_wall = 5.5;
  st.diagnostics.virial = 6.5;
  st.next_sample = 21;
  st.next_cycle = 22;
  st.initial_energy = 1e-310;
  st.budget = {{1, 0.25, 3.0, 4.0, 5.0}, {2, 0.5, 6.0, 7.0, 8.0}};
  return st;
}
}  // namespace

TEST_CASE_TEMPLATE("md::State through a payload: the old layout, read back bit for bit", D, Dim<1>, Dim<2>,
                   Dim<3>) {
  constexpr int dim = D::value;
  const auto st = md_state<dim>();
  BinaryWriter w;
  put_md_state<dim>(w, st);

  // The layout as the command line wrote it field by field (examples/shake before issue 25).
  BinaryWriter old;
  old.put(st.time);
  std::vector<double> raw;
  for (const auto& q : st.particles) {
    for (int a = 0; a < dim; ++a) raw.push_back(q.r[a]);
    for (int a = 0; a < dim; ++a) raw.push_back(q.v[a]);
    raw.push_back(q.t);
  }
  old.put(raw);
  old.put(st.counters);
  old.put(st.diagnostics);
  old.put(st.next_sample);
  old.put(st.next_cycle);
  old.put(st.initial_energy);
  old.put(st.budget);
  CHECK(w.bytes() == old.bytes());

  const std::string bytes = w.bytes();
  BinaryReader r(bytes, "ck");
  shaken::md::State<dim> back;
  get_md_state<dim>(r, back, 3, "ck");
  CHECK(r.at_end());
  CHECK(back.time == st.time);
  REQUIRE(back.particles.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    for (int a = 0; a < dim; ++a) {
      CHECK(back.particles[i].r[a] == st.particles[i].r[a]);
      CHECK(back.particles[i].v[a] == st.particles[i].v[a]);
    }
    CHECK(back.particles[i].t == st.particles[i].t);
  }
  CHECK(std::signbit(back.particles[1].v[0]));
  CHECK(back.counters.pair == 11);
  CHECK(back.counters.syncs == 20);
  CHECK(back.counters.hash == 0x0123456789abcdefull);
  CHECK(back.diagnostics.plate_impulse == 1.5);
  CHECK(back.diagnostics.virial == 6.5);
  CHECK(back.next_sample == 21);
  CHECK(back.next_cycle == 22);
  CHECK(back.initial_energy == 1e-310);
  REQUIRE(back.budget.size() == 2);
  CHECK(back.budget[1].cycle == 2);
  CHECK(back.budget[1].dissipated == 8.0);

  // another particle count, and a payload cut short, are refused naming the file
  BinaryReader r2(bytes, "ck");
  CHECK_THROWS_WITH_AS(get_md_state<dim>(r2, back, 4, "run/checkpoint.bin"),
                       "shaken: checkpoint run/checkpoint.bin has the wrong particle count", IoError);
  const std::string cut = bytes.substr(0, bytes.size() - 9);
  BinaryReader r3(cut, "ck");
  CHECK_THROWS_AS(get_md_state<dim>(r3, back, 3, "ck"), IoError);
}

TEST_CASE_TEMPLATE("hydro::State and counters through a payload: the old layout, read back bit for bit", D,
                   Dim<1>, Dim<2>, Dim<3>) {
  constexpr int gd = D::value;
  shaken::hydro::State<gd> st;
  double x = 0.125;
  for (std::size_t f = 0; f < st.fields.size(); ++f) {
    st.fields[f].resize(5 + f);
    for (auto& v : st.fields[f]) v = (x *= -1.5);
  }
  st.time = 3.25;
  st.dt = 1e-5;
  st.steps = 77;
  st.mass_target = 4.7748;
  st.plate_stress_integral = 0.5;
  st.ceiling_stress_integral = 0.25;
  st.stress_time = 1.75;
  shaken::hydro::Diagnostics d;
  d.max_abs_mass_correction = 1e-12;
  d.last_mass_correction = -3e-13;
  d.negative_T = {3, 0.5, 17};
  d.density_floor = {4, 0.75, 19};
  d.dt_cooling = 9.0;  // not a counter: not saved

  BinaryWriter w;
  put_hydro_state(w, st);
  w.put(std::int64_t{5});  // what the caller puts between the two (the command line: its cycle)
  put_hydro_counters(w, d);

  // The layout as the command line wrote it field by field (examples/shake before issue 25).
  BinaryWriter old;
  for (const auto& f : st.fields) old.put(std::vector<double>(f.begin(), f.end()));
  old.put(st.time);
  old.put(st.dt);
  old.put(st.steps);
  old.put(st.mass_target);
  old.put(st.plate_stress_integral);
  old.put(st.ceiling_stress_integral);
  old.put(st.stress_time);
  old.put(std::int64_t{5});
  old.put(d.max_abs_mass_correction);
  old.put(d.last_mass_correction);
  old.put(d.negative_T);
  old.put(d.density_floor);
  CHECK(w.bytes() == old.bytes());

  const std::string bytes = w.bytes();
  BinaryReader r(bytes, "ck");
  shaken::hydro::State<gd> back;
  get_hydro_state(r, back);
  CHECK(r.get<std::int64_t>() == 5);
  shaken::hydro::Diagnostics dback;
  get_hydro_counters(r, dback);
  CHECK(r.at_end());
  for (std::size_t f = 0; f < st.fields.size(); ++f) {
    REQUIRE(back.fields[f].size() == st.fields[f].size());
    for (std::size_t k = 0; k < st.fields[f].size(); ++k) CHECK(back.fields[f][k] == st.fields[f][k]);
  }
  CHECK(back.time == 3.25);
  CHECK(back.dt == 1e-5);
  CHECK(back.steps == 77);
  CHECK(back.mass_target == 4.7748);
  CHECK(back.plate_stress_integral == 0.5);
  CHECK(back.ceiling_stress_integral == 0.25);
  CHECK(back.stress_time == 1.75);
  CHECK(dback.max_abs_mass_correction == 1e-12);
  CHECK(dback.last_mass_correction == -3e-13);
  CHECK(dback.negative_T.count == 3);
  CHECK(dback.negative_T.first_cell == 17);
  CHECK(dback.density_floor.first_time == 0.75);
  CHECK(dback.dt_cooling == 0.0);

  shaken::hydro::Diagnostics to;
  to.dt_cooling = 2.0;
  copy_hydro_counters(d, to);
  CHECK(to.max_abs_mass_correction == 1e-12);
  CHECK(to.density_floor.count == 4);
  CHECK(to.dt_cooling == 2.0);  // the others left as they were

  const std::string cut = bytes.substr(0, 20);
  BinaryReader r2(cut, "ck");
  CHECK_THROWS_AS(get_hydro_state(r2, back), IoError);
}
