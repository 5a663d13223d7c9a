#pragma once
// Save/load of an event-driven MD state (md::State<Dim>: everything a run needs to continue
// bit for bit after a synchronisation) in a checkpoint payload (io/checkpoint.hpp).
//
// Layout, in this order (part of every "md/<Dim>/..." checkpoint kind: changing it means a
// new kind, or old checkpoints stop loading):
//   time            double
//   particles       vector<double> of N (2 Dim + 1) values: r[0..Dim), v[0..Dim), t per particle
//   counters        the raw bytes of md::Counters
//   diagnostics     the raw bytes of md::Diagnostics
//   next_sample     int64
//   next_cycle      int64
//   initial_energy  double
//   budget          vector<md::CycleBudget>
//
// Written over the state's public members only (no md header is included here), so any type
// with those members works; the counters, diagnostics and budget entries must be trivially
// copyable (BinaryWriter refuses anything else at compile time).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shaken/io/checkpoint.hpp"

namespace shaken::io {

template <int Dim, class State>
void put_md_state(BinaryWriter& w, const State& st) {
  w.put(st.time);
  std::vector<double> raw;
  raw.reserve(st.particles.size() * (2 * Dim + 1));
  for (const auto& q : st.particles) {
    for (int a = 0; a < Dim; ++a) raw.push_back(q.r[a]);
    for (int a = 0; a < Dim; ++a) raw.push_back(q.v[a]);
    raw.push_back(q.t);
  }
  w.put(raw);
  w.put(st.counters);
  w.put(st.diagnostics);
  w.put(st.next_sample);
  w.put(st.next_cycle);
  w.put(st.initial_energy);
  w.put(st.budget);
}

/// Reads what put_md_state wrote into `st`; IoError naming `source` if the payload does not
/// hold `n_particles` particles (or is truncated).
template <int Dim, class State>
void get_md_state(BinaryReader& r, State& st, std::size_t n_particles, const std::string& source) {
  st.time = r.get<double>();
  const auto raw = r.get_vector<double>();
  if (raw.size() != n_particles * (2 * Dim + 1))
    throw IoError("shaken: checkpoint " + source + " has the wrong particle count");
  st.particles.resize(n_particles);
  for (std::size_t i = 0, q = 0; i < st.particles.size(); ++i) {
    for (int a = 0; a < Dim; ++a) st.particles[i].r[a] = raw[q++];
    for (int a = 0; a < Dim; ++a) st.particles[i].v[a] = raw[q++];
    st.particles[i].t = raw[q++];
  }
  st.counters = r.get<decltype(st.counters)>();
  st.diagnostics = r.get<decltype(st.diagnostics)>();
  st.next_sample = r.get<std::int64_t>();
  st.next_cycle = r.get<std::int64_t>();
  st.initial_energy = r.get<double>();
  st.budget = r.get_vector<typename decltype(st.budget)::value_type>();
}

}  // namespace shaken::io
