// io/fields.hpp, io/md_state.hpp and io/hydro_state.hpp: the engines' states through a
// checkpoint payload, bit for bit, in the byte layout the command line wrote field by field
// before (so that the checkpoints of older runs still load). The expected bytes are written
// out by hand here, value by value with its width, independently of BinaryWriter and of the
// field lists.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include <doctest/doctest.h>

#include "shaken/hydro.hpp"
#include "shaken/io/fields.hpp"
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
/// Appends the bytes of `v` (the expected layout, built without BinaryWriter).
template <class T>
void raw(std::string& bytes, const T& v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  bytes.append(b, sizeof v);
}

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
  Save save;
  md_state_fields<dim>(save, st, 3);

  // The layout as the command line wrote it (examples/shake before issue 25), then the
  // step-limit counts (checkpoint kind "hydro/<d>/<scheme>/5").
  std::string expect;
  raw(expect, 12.375);
  raw(expect, std::uint64_t{3 * (2 * dim + 1)});  // r[0..dim), v[0..dim), t of each particle
  for (const auto& q : st.particles) {
    for (int a = 0; a < dim; ++a) raw(expect, q.r[a]);
    for (int a = 0; a < dim; ++a) raw(expect, q.v[a]);
    raw(expect, q.t);
  }
  raw(expect, st.counters);
  raw(expect, st.diagnostics);
  raw(expect, std::int64_t{21});
  raw(expect, std::int64_t{22});
  raw(expect, 1e-310);
  raw(expect, std::uint64_t{2});
  raw(expect, st.budget[0]);
  raw(expect, st.budget[1]);
  CHECK(save.bytes() == expect);

  const std::string bytes = save.bytes();
  Load load(bytes, "ck");
  shaken::md::State<dim> back;
  md_state_fields<dim>(load, back, 3);
  CHECK(load.at_end());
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
  Load other(bytes, "run/checkpoint.bin");
  CHECK_THROWS_WITH_AS(md_state_fields<dim>(other, back, 4),
                       "shaken: checkpoint run/checkpoint.bin has the wrong particle count", IoError);
  const std::string cut = bytes.substr(0, bytes.size() - 9);
  Load short_load(cut, "ck");
  CHECK_THROWS_AS(md_state_fields<dim>(short_load, back, 3), IoError);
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
  for (int l = 0; l < shaken::hydro::step_limit_count; ++l) d.step_limits.steps[l] = 100 + l;
  d.dt_cooling = 9.0;  // not a counter: not saved

  Save save;
  hydro_state_fields(save, st);
  save(std::int64_t{5});  // what the caller puts between the two (the command line: its cycle)
  hydro_counter_fields(save, d);

  // The layout as the command line wrote it (examples/shake before issue 25), then the
  // step-limit counts (checkpoint kind "hydro/<d>/<scheme>/5").
  std::string expect;
  for (const auto& f : st.fields) {
    raw(expect, std::uint64_t{f.size()});
    for (const double v : f) raw(expect, v);
  }
  for (const double v : {3.25, 1e-5}) raw(expect, v);
  raw(expect, std::uint64_t{77});
  for (const double v : {4.7748, 0.5, 0.25, 1.75}) raw(expect, v);
  raw(expect, std::int64_t{5});
  for (const double v : {1e-12, -3e-13}) raw(expect, v);
  raw(expect, d.negative_T);
  raw(expect, d.density_floor);
  for (std::uint64_t l = 0; l < shaken::hydro::step_limit_count; ++l) raw(expect, std::uint64_t{100 + l});
  CHECK(save.bytes() == expect);

  const std::string bytes = save.bytes();
  Load load(bytes, "ck");
  shaken::hydro::State<gd> back;
  hydro_state_fields(load, back);
  std::int64_t between = 0;
  load(between);
  CHECK(between == 5);
  shaken::hydro::Diagnostics dback;
  hydro_counter_fields(load, dback);
  CHECK(load.at_end());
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
  CHECK(dback.step_limits.steps == d.step_limits.steps);
  CHECK(dback.dt_cooling == 0.0);

  shaken::hydro::Diagnostics to;
  to.dt_cooling = 2.0;
  copy_hydro_counters(d, to);
  CHECK(to.max_abs_mass_correction == 1e-12);
  CHECK(to.density_floor.count == 4);
  CHECK(to.step_limits[shaken::hydro::StepLimit::landing] == 106);
  CHECK(to.dt_cooling == 2.0);  // the others left as they were

  const std::string cut = bytes.substr(0, 20);
  Load short_load(cut, "ck");
  CHECK_THROWS_AS(hydro_state_fields(short_load, back), IoError);
}

TEST_CASE("Save and Load: strings, vectors, records as one flat vector, one list for both directions") {
  struct Record {
    double a = 0.0, b = 0.0;
  };
  struct Payload {
    std::string name;
    std::vector<std::size_t> index;
    std::vector<Record> records;
    std::int32_t tag = 0;
  };
  const auto fields = [](auto& io, auto& p, std::size_t n) {
    io(p.name);
    io(p.index);
    io.flat(p.records, n, "record count", [](auto& r, auto&& value) {
      value(r.b);  // in this order
      value(r.a);
    });
    io(p.tag);
  };
  const Payload p{"ab", {7, 9}, {{1.5, -2.5}, {3.5, 0.25}}, -4};
  Save save;
  fields(save, p, 2);
  std::string expect;
  raw(expect, std::uint64_t{2});
  expect += "ab";
  raw(expect, std::uint64_t{2});
  raw(expect, std::size_t{7});
  raw(expect, std::size_t{9});
  raw(expect, std::uint64_t{4});
  for (const double v : {-2.5, 1.5, 0.25, 3.5}) raw(expect, v);
  raw(expect, std::int32_t{-4});
  CHECK(save.bytes() == expect);

  Payload back;
  Load load(expect, "ck");
  fields(load, back, 2);
  CHECK(load.at_end());
  CHECK(back.name == "ab");
  CHECK(back.index == std::vector<std::size_t>{7, 9});
  REQUIRE(back.records.size() == 2);
  CHECK(back.records[1].a == 3.5);
  CHECK(back.records[1].b == 0.25);
  CHECK(back.tag == -4);
  Load wrong(expect, "dir/checkpoint.bin");
  CHECK_THROWS_WITH_AS(fields(wrong, back, 3), "shaken: checkpoint dir/checkpoint.bin has the wrong record count",
                       IoError);
}
