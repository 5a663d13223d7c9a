#pragma once
// `shake hydro`: one continuum run under the study protocol on a 1-D (column), 2-D or
// 3-D grid with the 3-D Jenkins–Richman sphere model. Included by shake_hydro<D>.cpp (generated from shake_hydro_dim.cpp.in).
//
// Per sample: the horizontally averaged plate-frame profile; z_max from the plate-frame
// ν on the native grid plus z_p(t_j) (physics.md §5.3); ν and T mapped to the lab grid
// Z_k = k lab_dz (§5.2) and recorded, T weighted by n (docs/choices.md).

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>

#include <shaken/analysis/lab_frame.hpp>
#include <shaken/analysis/lateral.hpp>
#include <shaken/analysis/zmax.hpp>
#include <shaken/core/layer.hpp>
#include <shaken/hydro.hpp>

#include "output.hpp"
#include "progress.hpp"
#include "resume.hpp"
#include "runs.hpp"

namespace shake {

/// Column mass M = N/(Lx Ly) of the MD layer with the same box and poured depth, so that
/// both methods simulate the same amount of material (4.7748 for the reference layer).
inline double column_mass_of(const HydroOptions& o) {
  return shaken::Layer<3>::from_poured_depth({o.Lx, o.Ly}, o.Lz, o.H).column_density();
}

template <int GD, class Scheme, class Stepper>
nlohmann::json run_hydro_impl(const HydroOptions& o, bool show_progress) {
  namespace fs = std::filesystem;
  namespace hy = shaken::hydro;
  using Model = hy::model::Spheres;
  using Solver = hy::Solver<GD, Model, Scheme, Stepper>;
  const auto wall_start = std::chrono::steady_clock::now();

  const shaken::Shaking s = o.shaking();
  typename Solver::ParamsType p;
  p.shaking = s;
  p.column_mass = column_mass_of(o);
  p.Lz = o.Lz;
  p.dz = o.dz;
  if constexpr (GD >= 2) {
    p.box[0] = o.Lx;
    p.dx[0] = o.dx;
  }
  if constexpr (GD >= 3) {
    p.box[1] = o.Ly;
    p.dx[1] = o.dx;
  }
  p.model.e = o.e;
  p.model.pressure_factor =
      o.pressure_factor == "two" ? hy::model::PressureFactor::two : hy::model::PressureFactor::one_plus_e;
  p.model.transport = o.transport == "reference" ? hy::model::Transport::reference : hy::model::Transport::enskog_full;
  p.model.restitution_T_dependence = o.e_T;
  p.reference.horizontal_density_dissipation = o.horizontal_dissipation;
  if (o.smoothing != "default") p.reference.smoothing = p.muscl.smoothing = o.smoothing == "on";
  p.reference.momentum_conserving_smoothing = o.conservative_smoothing;
  p.reference.renormalise_mass = o.renormalise_mass;
  p.reference.density_dissipation_at_walls = o.dissipation_at_walls;
  p.reference.compact_vertical_diffusion = o.compact_diffusion;
  p.reference.velocity_temperature_dissipation = o.ut_dissipation;
  p.reference.temperature_sensor_dissipation = o.t_sensor_dissipation;
  p.seed = o.seed;
  p.ft0 = -0.25;  // physics.md §4.6: a quarter period before a plate minimum
  p.threads = o.threads;

  const fs::path dir = o.out.empty() ? fs::path("out/hydro") / case_name(s.S, s.Gamma) : fs::path(o.out);
  // The payload layout is part of the kind: "/2" added the per-sample horizontal r.m.s.
  // series, "/3" the dominant lateral mode per sample.
  // "/4": the payload carries the step count at the start of sampling and the diagnostic
  // counters, so that a resumed run's manifest equals an uninterrupted run's
  const std::string kind = "hydro/" + std::to_string(GD) + "/" + o.scheme + "/4";
  std::uint64_t steps_at_sampling = 0;
  const std::string fingerprint = nlohmann::json(o).dump();

  Solver solver(p);
  const auto& grid = solver.grid();
  const shaken::analysis::UniformGrid plate_grid{grid.z0, grid.dz(), static_cast<std::size_t>(grid.nz())};
  const shaken::analysis::UniformGrid lab_grid{
      0.0, o.lab_dz, static_cast<std::size_t>(std::floor((o.Lz + 2.0 * s.amplitude) / o.lab_dz + 1e-9)) + 1};
  std::vector<double> heights(lab_grid.n);
  for (std::size_t k = 0; k < lab_grid.n; ++k) heights[k] = lab_grid.z(k);
  StudyRecorder rec(o.protocol, heights);

  std::int64_t cycles_done = 0;
  double wall_before = 0.0;
  // Column-mode check (physics.md §4.7), per sample j: rms_max = the largest horizontal
  // r.m.s. of n relative to the horizontal mean over the layer (heights with ν̄ >= 0.05),
  // z_rms_max its plate-frame height, rms_layer = Σ_k rms_k / Σ_k n̄_k (the mass-weighted
  // mean of the relative r.m.s. over the whole column), and the dominant horizontal Fourier
  // mode of n at z_rms_max with its share of the variance (analysis/lateral.hpp; -1, -1,
  // NaN when rms_max is NaN). Written to horizontal_rms.csv.
  // The series, in the column order of the CSV (ft follows j) and of the checkpoint.
  enum Series { s_j, s_rms_max, s_z, s_layer, s_kx, s_ky, s_share, n_series };
  static constexpr const char* series_names[n_series] = {"j",         "rms_max", "z_rms_max", "rms_layer",
                                                         "mode_kx",   "mode_ky", "mode_share"};
  std::array<std::vector<double>, n_series> lateral;
  if (!o.resume.empty()) {
    const auto ck = shaken::io::read_checkpoint(checkpoint_path(dir), kind, fingerprint);
    shaken::io::BinaryReader r(ck.payload, checkpoint_path(dir).string());
    typename Solver::StateType st = solver.state();
    for (auto& f : st.fields) {
      const auto v = r.get_vector<double>();
      f.assign(v.begin(), v.end());
    }
    st.time = r.get<double>();
    st.dt = r.get<double>();
    st.steps = r.get<std::uint64_t>();
    st.mass_target = r.get<double>();
    st.plate_stress_integral = r.get<double>();
    st.ceiling_stress_integral = r.get<double>();
    st.stress_time = r.get<double>();
    cycles_done = r.get<std::int64_t>();
    wall_before = r.get<double>();
    steps_at_sampling = r.get<std::uint64_t>();
    hy::Diagnostics dg;  // the counters the manifest reports
    dg.max_abs_mass_correction = r.get<double>();
    dg.last_mass_correction = r.get<double>();
    dg.negative_T = r.get<hy::Event>();
    dg.density_floor = r.get<hy::Event>();
    for (auto& v : lateral) v = r.get_vector<double>();
    rec.load(r);
    // the state is checked as strictly as a new one, and its clock against its cycle
    restore_checked(dir, st.time, static_cast<double>(cycles_done) / s.frequency,
                    [&] { solver.restore(st); });
    auto& d = solver.engine().diagnostics();
    d.max_abs_mass_correction = dg.max_abs_mass_correction;
    d.last_mass_correction = dg.last_mass_correction;
    d.negative_T = dg.negative_T;
    d.density_floor = dg.density_floor;
  } else {
    fs::create_directories(dir);
    write_json(dir / "run.json", nlohmann::json(o));
  }
  auto checkpoint_payload = [&] {
    shaken::io::BinaryWriter w;
    const auto& st = solver.state();
    for (const auto& f : st.fields) w.put(std::vector<double>(f.begin(), f.end()));
    w.put(st.time);
    w.put(st.dt);
    w.put(st.steps);
    w.put(st.mass_target);
    w.put(st.plate_stress_integral);
    w.put(st.ceiling_stress_integral);
    w.put(st.stress_time);
    w.put(cycles_done);
    w.put(wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
    w.put(steps_at_sampling);
    const auto& d = solver.diagnostics();
    w.put(d.max_abs_mass_correction);
    w.put(d.last_mass_correction);
    w.put(d.negative_T);
    w.put(d.density_floor);
    for (const auto& v : lateral) w.put(v);
    rec.save(w);
    return w.take();
  };
  auto write_checkpoint = [&](std::string payload) {
    shaken::io::write_checkpoint(checkpoint_path(dir), {kind, fingerprint, std::move(payload)});
  };
  // The state at the last cycle end, kept in memory: a stop signal in the middle of a long
  // cycle, or a stall, writes it (resume.hpp).
  LastGood last_good(o.resume.empty() ? -1 : cycles_done);
  StopGrace grace;  // a signal waits for the cycle's end at most StopGrace::seconds
  auto advance = [&](double t) {
    try {
      if (!solver.advance_to(t, [&] { return grace.expired(); }))
        throw Interrupted(Interrupted::MidCycle{},
                          last_good.write(write_checkpoint, dir, LastGood::continue_with(dir)));
    } catch (const shaken::Stalled& e) {
      throw shaken::Stalled(std::string(e.what()) + "; " +
                            last_good.write(write_checkpoint, dir, LastGood::replays(dir)));
    } catch (const hy::SolverFault& e) {
      // The one known cause on a grid finer than the paper's 0.25, the production 0.125 among
      // them (docs/hydro.md, known open problems): the odd-even pattern at the walls that
      // only the wall closure damps.
      const bool hint = o.scheme == "R" && o.dz < 0.25 && !o.dissipation_at_walls;
      throw std::runtime_error(
          std::string("continuum fault: ") + e.what() + " (last good checkpoint: " +
          (fs::exists(checkpoint_path(dir)) ? checkpoint_path(dir).string() : "none") + ")" +
          (hint ? "; scheme R on grids finer than dz = 0.25 needs --dissipation-at-walls 1 "
                  "at low Gamma (docs/hydro.md, known open problems)"
                : ""));
    }
  };

  install_stop_handlers();
  const std::int64_t total = o.protocol.transient + o.protocol.sampled;
  const std::size_t n_samples = o.protocol.samples();
  std::size_t next_sample = rec.zmax().size();
  Progress bar("hydro " + case_name(s.S, s.Gamma), static_cast<double>(total), show_progress);
  auto last_checkpoint = std::chrono::steady_clock::now();
  for (std::int64_t c = cycles_done + 1; c <= total; ++c) {
    const double t_end = static_cast<double>(c) / s.frequency;
    for (; next_sample < n_samples && o.protocol.sample_time(next_sample, s.frequency) <= t_end; ++next_sample) {
      const double t = o.protocol.sample_time(next_sample, s.frequency);
      advance(t);
      if (next_sample == 0) {
        solver.reset_stress_average();  // §6.11: stresses averaged over the sampled cycles
        steps_at_sampling = solver.steps();
      }
      const auto h = solver.profile();
      const double zmax = shaken::analysis::height_of_maximum(plate_grid, h.nu) + h.plate_z;
      const auto nu_lab = shaken::analysis::to_lab_frame(plate_grid, h.nu, h.plate_z, lab_grid);
      const auto n_lab = shaken::analysis::to_lab_frame(plate_grid, h.n, h.plate_z, lab_grid);
      const auto T_lab = shaken::analysis::to_lab_frame(plate_grid, h.T, h.plate_z, lab_grid);
      rec.add_sample(next_sample, nu_lab, zmax, h.plate_z);
      if constexpr (GD > 1) {
        const std::span<const double> n_field(solver.state().fields[0].data(), grid.size());
        const auto spread = shaken::analysis::lateral_spread(n_field, grid.columns(), plate_grid, h.n, h.nu);
        shaken::analysis::LateralMode mode{-1, -1, std::numeric_limits<double>::quiet_NaN()};
        if (!std::isnan(spread.rms_max))
          mode = shaken::analysis::dominant_mode(n_field, static_cast<std::size_t>(grid.count[0]),
                                                 GD == 3 ? static_cast<std::size_t>(grid.count[1]) : 1,
                                                 plate_grid.n, spread.k_rms_max);
        const double row[n_series] = {static_cast<double>(next_sample), spread.rms_max, spread.z_rms_max,
                                      spread.rms_layer, static_cast<double>(mode.kx), static_cast<double>(mode.ky),
                                      mode.share};
        for (int c = 0; c < n_series; ++c) lateral[c].push_back(row[c]);
      }
      rec.add_field(next_sample, "T", T_lab, n_lab);
    }
    advance(t_end);
    cycles_done = c;
    bar.update(static_cast<double>(c));
    const bool stop = stop_requested();
    if (stop || (c < total && std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count() >
                                  o.checkpoint_seconds)) {
      write_checkpoint(checkpoint_payload());
      last_good.written(c);
      last_checkpoint = std::chrono::steady_clock::now();
      if (stop) throw Interrupted(dir.string());
    } else if (c < total && last_good.due()) {
      last_good.keep(c, checkpoint_payload());
    }
  }
  bar.finish();

  RunProfiles prof;
  prof.z = heights;
  prof.nu = rec.nu().mean();
  prof.T = rec.field("T").mean();
  mask_temperature(prof.T, prof.nu);
  for (int ph = 0; ph < o.protocol.phases; ++ph) {
    prof.nu_phase.push_back(rec.nu().mean(ph));
    auto T = rec.field("T").mean(ph);
    mask_temperature(T, prof.nu_phase.back());
    prof.T_phase.push_back(T);
  }

  nlohmann::json m = base_manifest("hydro", s, o.protocol);
  const auto stress = solver.stress_average();
  const auto& dg = solver.diagnostics();
  m["grid_dim"] = GD;
  m["scheme"] = o.scheme;
  m["column_mass"] = p.column_mass;
  m["Lz"] = o.Lz;
  m["dz"] = o.dz;
  m["dx"] = o.dx;
  m["e"] = o.e;
  m["pressure_factor"] = o.pressure_factor;
  m["transport"] = o.transport;
  m["e_T"] = o.e_T;
  m["seed"] = o.seed;
  m["steps"] = solver.steps();
  m["steps_per_cycle_sampled"] =
      static_cast<double>(solver.steps() - steps_at_sampling) / o.protocol.sampled;
  m["checks"] = {
      {"stress_balance_over_weight", (stress.plate - stress.ceiling) / p.column_mass},
      {"column_mass_relative_error", (solver.column_mass() - p.column_mass) / p.column_mass},
      {"max_abs_mass_correction", dg.max_abs_mass_correction},
      {"negative_T_steps", dg.negative_T.count},
      {"density_floor_hits", dg.density_floor.count}};
  if constexpr (GD > 1) {
    shaken::io::Table t;
    std::vector<double> ft;
    for (double j : lateral[s_j]) ft.push_back(o.protocol.transient + j / o.protocol.phases);
    t.add(series_names[s_j], lateral[s_j]);
    t.add("ft", ft);
    for (int c = s_j + 1; c < n_series; ++c) t.add(series_names[c], lateral[c]);
    shaken::io::write_csv(dir / "horizontal_rms.csv", t);
    const auto last_cycle = [&](const std::vector<double>& v) {
      const std::size_t n = std::min<std::size_t>(v.size(), static_cast<std::size_t>(o.protocol.phases));
      return series_stat(v.end() - static_cast<std::ptrdiff_t>(n), v.end(), true);
    };
    m["horizontal_rms_nu"] = {
        {"definition",
         "rms_max: max over heights with mean nu >= 0.05 of rms_xy(n)/mean_xy(n) (none: empty); rms_layer: sum_k rms_xy(n_k) / "
         "sum_k mean_xy(n_k); mode_kx, mode_ky, mode_share: the horizontal Fourier mode of n holding the largest share "
         "of its lateral variance at z_rms_max; per sample, series in horizontal_rms.csv"},
        {"max_over_samples", series_stat(lateral[s_rms_max].begin(), lateral[s_rms_max].end(), true)},
        {"mean_over_samples", series_stat(lateral[s_rms_max].begin(), lateral[s_rms_max].end(), false)},
        {"max_last_cycle", last_cycle(lateral[s_rms_max])},
        {"layer_mean_over_samples", series_stat(lateral[s_layer].begin(), lateral[s_layer].end(), false)},
        {"layer_max_last_cycle", last_cycle(lateral[s_layer])}};
  }
  m["summary"] = write_run_tables(dir, prof, rec, s);
  m["wall_time_s"] = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_json(dir / "manifest.json", m);
  std::error_code ec;
  fs::remove(checkpoint_path(dir), ec);
  if (show_progress)
    std::fprintf(stderr,
                 "shake hydro: %s: %llu steps, z_max = %.2f +- %.2f, stress/weight = %.4f, %.0f s "
                 "(%.3g cell updates/s) -> %s\n",
                 case_name(s.S, s.Gamma).c_str(), static_cast<unsigned long long>(solver.steps()),
                 m["summary"]["zmax_mean"].get<double>(), m["summary"]["zmax_std"].get<double>(),
                 m["checks"]["stress_balance_over_weight"].get<double>(), m["wall_time_s"].get<double>(),
                 static_cast<double>(solver.steps()) * static_cast<double>(grid.size()) /
                     std::max(1e-9, m["wall_time_s"].get<double>()),
                 dir.c_str());
  return m;
}

}  // namespace shake
