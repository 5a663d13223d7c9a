#pragma once
// `shake md`: one event-driven MD run under the study protocol, for Dim = 1, 2, 3.
// Included by shake_md<Dim>.cpp (generated from shake_md_dim.cpp.in), one translation unit per dimension.
//
// Lab-frame bins of width --bin on [0, ceiling], counted by particle centres. Per sample
// the recorder takes ν per bin (for z_max and the ν profiles) and, weighted by the bin's
// particle count, the means of v_a and v_a²; the pooled temperature of physics.md §2.7,
// T_a = Σ(v_a − ū_a)²/Σ1 with ū_a pooled over the same snapshots, is then
// ⟨v_a²⟩_w − ⟨v_a⟩_w², and T = (1/d) Σ_a T_a.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <shaken/analysis/lateral.hpp>
#include <shaken/analysis/zmax.hpp>
#include <shaken/md.hpp>

#include "output.hpp"
#include "progress.hpp"
#include "resume.hpp"
#include "runs.hpp"

namespace shake {

template <int Dim, class Law, class Queue>
nlohmann::json run_md_impl(MdOptions o, Law law, bool show_progress) {
  namespace fs = std::filesystem;
  namespace md = shaken::md;
  using Sim = md::EventDriven<Dim, Law, Queue>;
  const auto wall_start = std::chrono::steady_clock::now();

  const shaken::Shaking s = o.shaking();
  o.protocol.validate();
  shaken::require_positive("bin", o.bin);
  std::array<double, Dim - 1> box{};
  if constexpr (Dim >= 2) box[0] = o.Lx;
  if constexpr (Dim >= 3) box[1] = o.Ly;
  const auto layer = shaken::Layer<Dim>::from_poured_depth(box, o.ceiling, o.H);

  const fs::path dir = o.out.empty() ? fs::path("out/md") / case_name(s.S, s.Gamma) : fs::path(o.out);
  // "/2": the payload carries the per-sample lateral mode amplitudes (2-D/3-D)
  const std::string kind = "md/" + std::to_string(Dim) + "/2";
  const std::string fingerprint = nlohmann::json(o).dump();

  typename Sim::params_type p;
  p.layer = layer;
  p.restitution = law;
  p.plate = s.plate();
  p.gravity = 1.0;
  p.seed = o.seed;
  p.sample_start = o.protocol.transient / s.frequency;
  p.sample_interval = 1.0 / (o.protocol.phases * s.frequency);
  p.sample_count = static_cast<std::int64_t>(o.protocol.samples());
  // Deterministic rebuilds (synchronize()) every k cycles, k·period >= 5 time units: a
  // checkpoint taken right after one resumes bit-identically, and the rebuild costs little
  // next to the ~10^4 collisions per time unit of the layer.
  const int sync_every = static_cast<int>(std::clamp(std::ceil(5.0 * s.frequency), 1.0, 20.0));
  p.sync_every_cycles = sync_every;

  const md::BinGrid bins = md::BinGrid::covering(o.ceiling, o.bin);
  std::vector<double> centres(bins.n);
  for (int k = 0; k < bins.n; ++k) centres[k] = bins.centre(k);
  StudyRecorder rec(o.protocol, centres);
  const shaken::analysis::UniformGrid zgrid{bins.centre(0), bins.width, static_cast<std::size_t>(bins.n)};

  // --- state: fresh, or from the checkpoint of a killed run
  std::int64_t cycles_done = 0;
  double wall_before = 0.0;
  double impulse_at_sampling[2] = {0.0, 0.0};
  // Lateral structure (Dim >= 2), per sample: relative amplitudes a = 2|Σ exp(ik·x)|/N of
  // the box modes (1,0), (0,1), (1,1), (1,-1) over all particles (analysis/lateral.hpp;
  // noise floor 2/√N), the MD counterpart of the continuum's horizontal_rms.csv.
  constexpr std::array<std::array<int, 2>, 4> lateral_k{{{1, 0}, {0, 1}, {1, 1}, {1, -1}}};
  constexpr int n_modes = Dim >= 3 ? 4 : 1;
  std::array<std::vector<double>, n_modes> lateral;
  std::optional<Sim> sim;
  if (!o.resume.empty()) {
    const auto ck = shaken::io::read_checkpoint(checkpoint_path(dir), kind, fingerprint);
    shaken::io::BinaryReader r(ck.payload, checkpoint_path(dir).string());
    typename Sim::state_type st;
    st.time = r.get<double>();
    const auto raw = r.get_vector<double>();
    if (raw.size() != static_cast<std::size_t>(layer.N) * (2 * Dim + 1))
      throw shaken::io::IoError("shaken: checkpoint " + checkpoint_path(dir).string() + " has the wrong particle count");
    st.particles.resize(layer.N);
    for (std::size_t i = 0, q = 0; i < st.particles.size(); ++i) {
      for (int a = 0; a < Dim; ++a) st.particles[i].r[a] = raw[q++];
      for (int a = 0; a < Dim; ++a) st.particles[i].v[a] = raw[q++];
      st.particles[i].t = raw[q++];
    }
    st.counters = r.get<md::Counters>();
    st.diagnostics = r.get<md::Diagnostics>();
    st.next_sample = r.get<std::int64_t>();
    st.next_cycle = r.get<std::int64_t>();
    st.initial_energy = r.get<double>();
    st.budget = r.get_vector<md::CycleBudget>();
    cycles_done = r.get<std::int64_t>();
    wall_before = r.get<double>();
    impulse_at_sampling[0] = r.get<double>();
    impulse_at_sampling[1] = r.get<double>();
    for (auto& v : lateral) v = r.get_vector<double>();
    rec.load(r);
    // the state is checked as strictly as a new one, and its clock against its cycle
    restore_checked(dir, st.time, static_cast<double>(cycles_done) / s.frequency,
                    [&] { sim.emplace(p, std::move(st)); });
  } else {
    sim.emplace(p);
    fs::create_directories(dir);
    write_json(dir / "run.json", nlohmann::json(o));
  }

  auto checkpoint_payload = [&] {
    shaken::io::BinaryWriter w;
    const auto st = sim->state();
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
    w.put(cycles_done);
    w.put(wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
    w.put(impulse_at_sampling[0]);
    w.put(impulse_at_sampling[1]);
    for (const auto& v : lateral) w.put(v);
    rec.save(w);
    return w.take();
  };
  auto write_checkpoint = [&](std::string payload) {
    shaken::io::write_checkpoint(checkpoint_path(dir), {kind, fingerprint, std::move(payload)});
  };

  // --- sampling
  std::vector<double> count(bins.n), nu(bins.n);
  std::array<std::vector<double>, Dim> mv, mvv;
  for (auto& x : mv) x.resize(bins.n);
  for (auto& x : mvv) x.resize(bins.n);
  const double to_nu = shaken::DimTraits<Dim>::particle_volume() / (layer.cross_section() * bins.width);
  sim->add_observer([&](const md::Snapshot<Dim>& snap) {
    std::fill(count.begin(), count.end(), 0.0);
    for (int a = 0; a < Dim; ++a) {
      std::fill(mv[a].begin(), mv[a].end(), 0.0);
      std::fill(mvv[a].begin(), mvv[a].end(), 0.0);
    }
    for (const auto& q : snap.particles) {  // advanced to snap.time by the simulator
      const int k = bins.bin(q.r[Dim - 1]);
      if (k < 0) continue;
      count[k] += 1.0;
      for (int a = 0; a < Dim; ++a) {
        mv[a][k] += q.v[a];
        mvv[a][k] += q.v[a] * q.v[a];
      }
    }
    for (int k = 0; k < bins.n; ++k) {
      nu[k] = to_nu * count[k];
      if (count[k] > 0)
        for (int a = 0; a < Dim; ++a) {
          mv[a][k] /= count[k];
          mvv[a][k] /= count[k];
        }
    }
    const std::size_t j = static_cast<std::size_t>(snap.index);
    if constexpr (Dim >= 2) {
      const auto xy = [](const md::ParticleState<Dim>& q) {
        return std::array<double, 2>{q.r[0], Dim >= 3 ? q.r[1] : 0.0};
      };
      for (int m = 0; m < n_modes; ++m)
        lateral[m].push_back(shaken::analysis::point_mode_amplitude(
            snap.particles, xy, o.Lx, o.Ly, lateral_k[m][0], lateral_k[m][1]));
    }
    rec.add_sample(j, nu, shaken::analysis::height_of_maximum(zgrid, nu), sim->plate().position(snap.time));
    for (int a = 0; a < Dim; ++a) {
      rec.add_field(j, "v" + std::to_string(a), mv[a], count);
      rec.add_field(j, "vv" + std::to_string(a), mvv[a], count);
    }
  });

  // --- the run, cycle by cycle
  install_stop_handlers();
  const std::int64_t total = o.protocol.transient + o.protocol.sampled;
  Progress bar("md " + case_name(s.S, s.Gamma), static_cast<double>(total), show_progress);
  auto last_checkpoint = std::chrono::steady_clock::now();
  auto check = [&](const char* when) {
    const auto rep = md::check_configuration<Dim>(sim->particles(), sim->time(), layer, sim->plate(),
                                                  sim->gravity(), false);
    if (!rep.ok(1e-9)) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "MD fault %s at t = %.9g: max overlap %.3g sigma, below plate %.3g, above "
                    "ceiling %.3g (last good checkpoint: %s)",
                    when, sim->time(), rep.max_overlap, rep.max_below_plate, rep.max_above_ceiling,
                    fs::exists(checkpoint_path(dir)) ? checkpoint_path(dir).c_str() : "none");
      throw std::runtime_error(buf);
    }
  };
  // The state of the last cycle end that a checkpoint can be taken at (a synchronisation),
  // kept in memory: a stop signal in the middle of a long cycle, or a stall, writes it.
  LastGood last_good(o.resume.empty() ? -1 : cycles_done);
  StopGrace grace;  // a signal waits for the cycle's end at most StopGrace::seconds
  for (std::int64_t c = cycles_done + 1; c <= total; ++c) {
    try {
      if (sim->run_until(static_cast<double>(c) * sim->period(), [&] { return grace.expired(); }) ==
          md::RunEnd::stopped)
        throw Interrupted(Interrupted::MidCycle{},
                          last_good.write(write_checkpoint, dir, LastGood::continue_with(dir)));
    } catch (const shaken::Stalled& e) {
      throw shaken::Stalled(std::string(e.what()) + "; " +
                            last_good.write(write_checkpoint, dir, LastGood::replays(dir)));
    }
    cycles_done = c;
    if (c == o.protocol.transient) {
      impulse_at_sampling[0] = sim->diagnostics().plate_impulse;
      impulse_at_sampling[1] = sim->diagnostics().ceiling_impulse;
    }
    if (c % 10 == 0) check("during the run");
    bar.update(static_cast<double>(c));
    // Checkpoints only right after a synchronisation (c a multiple of sync_every).
    const bool stop = stop_requested();
    if (c % sync_every == 0 && c < total) {
      if (stop || std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count() >
                      o.checkpoint_seconds) {
        write_checkpoint(checkpoint_payload());
        last_good.written(c);
        last_checkpoint = std::chrono::steady_clock::now();
        if (stop) throw Interrupted(dir.string());
      } else if (last_good.due()) {
        last_good.keep(c, checkpoint_payload());
      }
    }
  }
  bar.finish();
  check("at the end of the run");

  // --- profiles
  RunProfiles prof;
  prof.z = centres;
  auto temperature = [&](auto mean_of) {
    std::vector<double> T(bins.n, 0.0);
    std::array<std::vector<double>, Dim> Ta;
    for (int a = 0; a < Dim; ++a) {
      const auto m1 = mean_of("v" + std::to_string(a)), m2 = mean_of("vv" + std::to_string(a));
      Ta[a].resize(bins.n);
      for (int k = 0; k < bins.n; ++k) {
        Ta[a][k] = std::max(0.0, m2[k] - m1[k] * m1[k]);
        T[k] += Ta[a][k] / Dim;
      }
    }
    return std::pair{T, Ta};
  };
  prof.nu = rec.nu().mean();
  auto [T, Ta] = temperature([&](const std::string& f) { return rec.field(f).mean(); });
  prof.T = T;
  mask_temperature(prof.T, prof.nu);
  const char* axis = Dim == 1 ? "z" : (Dim == 2 ? "xz" : "xyz");
  for (int a = 0; a < Dim; ++a) {
    mask_temperature(Ta[a], prof.nu);
    prof.extra_mean[std::string("T_") + axis[a]] = Ta[a];
  }
  for (int ph = 0; ph < o.protocol.phases; ++ph) {
    prof.nu_phase.push_back(rec.nu().mean(ph));
    auto Tp = temperature([&](const std::string& f) { return rec.field(f).mean(ph); }).first;
    mask_temperature(Tp, prof.nu_phase.back());
    prof.T_phase.push_back(Tp);
  }

  // --- manifest
  nlohmann::json m = base_manifest("md", s, o.protocol);
  const auto& cnt = sim->counters();
  const auto& dg = sim->diagnostics();
  const double t_sampled = sim->time() - o.protocol.transient * sim->period();
  const double force_ratio = ((dg.plate_impulse - impulse_at_sampling[0]) -
                              (dg.ceiling_impulse - impulse_at_sampling[1])) /
                             (static_cast<double>(layer.N) * sim->gravity() * t_sampled);
  double budget_residual = 0.0;
  for (const auto& b : sim->budget())
    budget_residual = std::max(budget_residual, std::abs(b.energy - sim->initial_energy() - b.plate_work + b.dissipated) /
                                                    std::max(1.0, std::abs(b.plate_work)));
  m["dim"] = Dim;
  m["N"] = layer.N;
  m["box"] = box;
  m["ceiling"] = o.ceiling;
  m["bin"] = o.bin;
  m["e"] = o.e;
  m["restitution"] = o.restitution;
  m["queue"] = o.queue;
  m["collapse_speed"] = o.restitution == "constant" ? nlohmann::json(o.collapse_speed) : nlohmann::json();
  m["seed"] = o.seed;
  m["sync_every_cycles"] = sync_every;
  m["events"] = {{"pair", cnt.pair}, {"plate", cnt.plate}, {"ceiling", cnt.ceiling},
                 {"cell", cnt.cell}, {"sample", cnt.sample}, {"cycle", cnt.cycle},
                 {"stale", cnt.stale}, {"same_time", cnt.same_time}};
  m["checks"] = {{"plate_force_over_weight", force_ratio},
                 {"energy_budget_max_relative_residual", budget_residual}};
  if constexpr (Dim >= 2) {
    shaken::io::Table t;
    std::vector<double> jj, ft;
    for (std::size_t j = 0; j < lateral[0].size(); ++j) {
      jj.push_back(static_cast<double>(j));
      ft.push_back(o.protocol.transient + static_cast<double>(j) / o.protocol.phases);
    }
    t.add("j", jj);
    t.add("ft", ft);
    const char* names[4] = {"a_10", "a_01", "a_11", "a_1m1"};
    nlohmann::json lj = {{"definition", "a_k = 2 |sum_j exp(i k.x_j)| / N over all particles, k = 2 pi (kx/Lx, ky/Ly); "
                                        "noise floor 2/sqrt(N); per sample, series in lateral_modes.csv"},
                         {"noise_floor", 2.0 / std::sqrt(static_cast<double>(layer.N))}};
    for (int m = 0; m < n_modes; ++m) {
      t.add(names[m], lateral[m]);
      const auto& v = lateral[m];
      lj[names[m]] = {{"mean", series_stat(v.begin(), v.end(), false)},
                      {"max", series_stat(v.begin(), v.end(), true)}};
    }
    shaken::io::write_csv(dir / "lateral_modes.csv", t);
    m["lateral_modes"] = lj;
  }
  m["summary"] = write_run_tables(dir, prof, rec, s);
  m["wall_time_s"] = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_json(dir / "manifest.json", m);
  std::error_code ec;
  fs::remove(checkpoint_path(dir), ec);  // the run is complete
  if (show_progress)
    std::fprintf(stderr,
                 "shake md: %s: %llu collisions, z_max = %.2f +- %.2f, plate force/weight = %.4f, %.0f s "
                 "(%.3g collisions/s) -> %s\n",
                 case_name(s.S, s.Gamma).c_str(), static_cast<unsigned long long>(cnt.collisions()),
                 m["summary"]["zmax_mean"].get<double>(), m["summary"]["zmax_std"].get<double>(), force_ratio,
                 m["wall_time_s"].get<double>(),
                 static_cast<double>(cnt.collisions()) / std::max(1e-9, m["wall_time_s"].get<double>()),
                 dir.c_str());
  return m;
}

}  // namespace shake
