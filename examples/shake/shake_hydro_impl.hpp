#pragma once
// `shake hydro`: one continuum run under the study protocol on a 1-D (column), 2-D or
// 3-D grid with the 3-D Jenkins–Richman sphere model. Included by shake_hydro<D>.cpp
// (generated from shake_hydro_dim.cpp.in).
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
#include <shaken/hydro.hpp>
#include <shaken/io/hydro_state.hpp>

#include "cycle_driver.hpp"
#include "hydro_params.hpp"
#include "fields.hpp"
#include "output.hpp"
#include "ranks.hpp"
#include "resume.hpp"
#include "runs.hpp"

namespace shake {

/// The command line has no flux or limiter option: scheme M runs the defaults of
/// hydro::MusclControls, HLL with the monotonized-central limiter, named at compile time so
/// that only that pair is compiled (scheme::Muscl would compile all six; the two give the
/// same bits, tests/hydro/test_policies.cpp).
using MusclCli = shaken::hydro::scheme::MusclWith<shaken::hydro::flux::Hll,
                                                  shaken::hydro::limiter::MonotonizedCentral>;

template <int GD, class Scheme, class Stepper>
class HydroRun {
  using Solver = shaken::hydro::Solver<GD, shaken::hydro::model::Spheres, Scheme, Stepper>;
  using Clock = std::chrono::steady_clock;
  // Column-mode check (physics.md §4.7), per sample j: rms_max = the largest horizontal
  // r.m.s. of n relative to the horizontal mean over the layer (heights with ν̄ >= 0.05),
  // z_rms_max its plate-frame height, rms_layer = Σ_k rms_k / Σ_k n̄_k (the mass-weighted
  // mean of the relative r.m.s. over the whole column), and the dominant horizontal Fourier
  // mode of n at z_rms_max with its share of the variance (analysis/lateral.hpp; -1, -1,
  // NaN when rms_max is NaN). Written to horizontal_rms.csv.
  // The series, in the column order of the CSV (ft follows j) and of the checkpoint.
  enum Series { s_j, s_rms_max, s_z, s_layer, s_kx, s_ky, s_share, n_series };
  static constexpr const char* series_names[n_series] = {"j",       "rms_max", "z_rms_max", "rms_layer",
                                                         "mode_kx", "mode_ky", "mode_share"};

 public:
  explicit HydroRun(const HydroOptions& o)
      : o_(o), s_(o.shaking()), p_(hydro_params_of<GD, typename Solver::ParamsType>(o, s_)),
        dir_(o.out.empty() ? std::filesystem::path("out/hydro") / case_name(s_.S, s_.Gamma)
                           : std::filesystem::path(o.out)),
        // The payload layout is part of the kind: "/2" added the per-sample horizontal
        // r.m.s. series, "/3" the dominant lateral mode per sample, "/4" the step count at
        // the start of sampling and the diagnostic counters (so that a resumed run's
        // manifest equals an uninterrupted run's), "/5" the steps counted by their limit.
        sink_{dir_, "hydro/" + std::to_string(GD) + "/" + o.scheme + "/5", nlohmann::json(o).dump(), writes_},
        solver_(p_), plate_grid_{solver_.grid().z0, solver_.grid().dz(), static_cast<std::size_t>(solver_.grid().nz())},
        lab_grid_{0.0, o.lab_dz,
                  static_cast<std::size_t>(std::floor((o.Lz + 2.0 * s_.amplitude) / o.lab_dz + 1e-9)) + 1},
        heights_(heights_of(lab_grid_)), rec_(o.protocol, heights_) {}

  nlohmann::json run(bool show_progress) {
    start_or_resume();
    decompose();
    show_progress = show_progress && writes_;
    run_cycles(*this, cycles_done_,
               {"hydro " + case_name(s_.S, s_.Gamma), o_.protocol.transient + o_.protocol.sampled,
                o_.checkpoint_seconds, !o_.resume.empty(), show_progress},
               sink_);
    nlohmann::json m = manifest();
    m["wall_time_s"] = wall_seconds();
    if (writes_) {
      m["summary"] = write_run_tables(dir_, profiles(), rec_, s_);
      write_json(dir_ / "manifest.json", m);
      std::error_code ec;
      std::filesystem::remove(checkpoint_path(dir_), ec);
    }
    if (show_progress) report(m);
    return m;
  }
  /// The decisions of run_cycles that every rank of a decomposed run takes together.
  bool agree(bool b) { return solver_.agree(b); }

  // --- the hooks of run_cycles (cycle_driver.hpp)
  /// Cycle c: the samples that fall in it, then its end.
  void run_cycle(std::int64_t c, Advance& advance) {
    const double t_end = static_cast<double>(c) / s_.frequency;
    for (; next_sample_ < o_.protocol.samples() && o_.protocol.sample_time(next_sample_, s_.frequency) <= t_end;
         ++next_sample_) {
      advance_to(o_.protocol.sample_time(next_sample_, s_.frequency), advance);
      if (next_sample_ == 0) {
        solver_.reset_stress_average();  // §6.11: stresses averaged over the sampled cycles
        steps_at_sampling_ = solver_.steps();
      }
      sample(next_sample_);
    }
    advance_to(t_end, advance);
  }
  /// Any cycle end (the continuum state is whole after every step).
  bool checkpoint_allowed(std::int64_t) const { return true; }
  std::string checkpoint_payload() const {
    shaken::io::Save io;
    const double wall = wall_seconds();
    payload_fields(*this, io, solver_.state(), wall, solver_.diagnostics());
    return io.take();
  }

 private:
  static std::vector<double> heights_of(const shaken::analysis::UniformGrid& g) {
    std::vector<double> h(g.n);
    for (std::size_t k = 0; k < g.n; ++k) h[k] = g.z(k);
    return h;
  }
  double wall_seconds() const {
    return wall_before_ + std::chrono::duration<double>(Clock::now() - wall_start_).count();
  }

  void start_or_resume() {
    if (o_.resume.empty()) {
      if (writes_) {
        std::filesystem::create_directories(dir_);
        write_json(dir_ / "run.json", nlohmann::json(o_));
      }
      return;
    }
    const auto ck = shaken::io::read_checkpoint(checkpoint_path(dir_), sink_.kind, sink_.fingerprint);
    shaken::io::Load io(ck.payload, checkpoint_path(dir_).string());
    typename Solver::StateType st = solver_.state();
    shaken::hydro::Diagnostics dg;  // the counters the manifest reports
    payload_fields(*this, io, st, wall_before_, dg);
    next_sample_ = rec_.zmax().size();
    // the state is checked as strictly as a new one, and its clock against its cycle
    restore_checked(dir_, st.time, static_cast<double>(cycles_done_) / s_.frequency,
                    [&] { solver_.restore(st); });
    shaken::io::copy_hydro_counters(dg, solver_.engine().diagnostics());
  }

  /// Under `mpirun -np K` (K > 1), the grid's columns divided over the ranks (ranks.hpp):
  /// each computes its block, and the state is whole on every rank after each advance, so
  /// that every rank runs the rest of this class alike; rank 0 alone writes (writes_).
  void decompose() {
    auto x = grid_exchange(shaken::hydro::horizontal_counts(solver_.grid()), solver_.grid().nz());
    if (!x) return;
    solver_.decompose(std::move(x));  // (both schemes' engines divide their grids)
    decomposed_ = true;
  }
  /// The checkpoint payload, in order, through io::Save (Self const: this run, `st` its
  /// solver's state, `wall` its wall time so far, `dg` its diagnostics) or io::Load (into them).
  template <class Self, class Io, class State, class Wall, class Diagnostics>
  static void payload_fields(Self& self, Io& io, State& st, Wall& wall, Diagnostics& dg) {
    shaken::io::hydro_state_fields(io, st);
    io(self.cycles_done_);
    io(wall);
    io(self.steps_at_sampling_);
    shaken::io::hydro_counter_fields(io, dg);
    for (auto& v : self.lateral_) io(v);
    StudyRecorder::fields(io, self.rec_);
  }

  /// The solver to time t through `advance`; a solver fault says which checkpoint is left.
  void advance_to(double t, Advance& advance) {
    advance([&](const auto& stop) {
      try {
        return solver_.advance_to(t, stop);
      } catch (const shaken::hydro::SolverFault& e) {
        fault(e);
      }
    });
  }
  [[noreturn]] void fault(const shaken::hydro::SolverFault& e) const {
    // The one known cause on a grid finer than the paper's 0.25, the production 0.125 among
    // them (docs/hydro.md, known open problems): the odd-even pattern at the walls that
    // only the wall closure damps.
    const bool hint = o_.scheme == "R" && o_.dz < 0.25 && !o_.dissipation_at_walls;
    throw RunFault(
        std::string("continuum fault: ") + e.what() + " (last good checkpoint: " +
        (std::filesystem::exists(checkpoint_path(dir_)) ? checkpoint_path(dir_).string() : "none") + ")" +
        (hint ? "; scheme R on grids finer than dz = 0.25 needs --dissipation-at-walls 1 "
                "at low Gamma (docs/hydro.md, known open problems)"
              : ""));
  }

  /// Sample j, the solver at its time.
  void sample(std::size_t j) {
    const auto& grid = solver_.grid();
    const auto h = solver_.profile();
    const double zmax = shaken::analysis::height_of_maximum(plate_grid_, h.nu) + h.plate_z;
    const auto nu_lab = shaken::analysis::to_lab_frame(plate_grid_, h.nu, h.plate_z, lab_grid_);
    const auto n_lab = shaken::analysis::to_lab_frame(plate_grid_, h.n, h.plate_z, lab_grid_);
    const auto T_lab = shaken::analysis::to_lab_frame(plate_grid_, h.T, h.plate_z, lab_grid_);
    rec_.add_sample(j, nu_lab, zmax, h.plate_z);
    if constexpr (GD > 1) {
      const std::span<const double> n_field(solver_.state().fields[0].data(), grid.size());
      const auto spread = shaken::analysis::lateral_spread(n_field, grid.columns(), plate_grid_, h.n, h.nu);
      shaken::analysis::LateralMode mode{-1, -1, std::numeric_limits<double>::quiet_NaN()};
      if (!std::isnan(spread.rms_max))
        mode = shaken::analysis::dominant_mode(n_field, static_cast<std::size_t>(grid.count[0]),
                                               GD == 3 ? static_cast<std::size_t>(grid.count[1]) : 1,
                                               plate_grid_.n, spread.k_rms_max);
      const double row[n_series] = {static_cast<double>(j), spread.rms_max, spread.z_rms_max,
                                    spread.rms_layer,       static_cast<double>(mode.kx),
                                    static_cast<double>(mode.ky), mode.share};
      for (int c = 0; c < n_series; ++c) lateral_[c].push_back(row[c]);
      if (writes_ && o_.fields_every > 0 && j % static_cast<std::size_t>(o_.fields_every) == 0) write_fields(j);
    }
    rec_.add_field(j, "T", T_lab, n_lab);
  }

  /// Sample j's snapshot of every point (fields.hpp), and the index of all so far.
  void write_fields(std::size_t j) const {
    using Fi = shaken::hydro::FieldIndex<GD>;
    const auto& g = solver_.grid();
    FieldSnapshot f;
    f.sample = j;
    f.phase = static_cast<int>(j % static_cast<std::size_t>(o_.protocol.phases));
    f.time = solver_.time();
    f.plate_z = solver_.plate_position(f.time);
    f.scheme = o_.scheme;
    auto axis = [&](int a) {  // horizontal point i at i dx; vertical at z0 + k dz
      std::vector<double> c(static_cast<std::size_t>(g.count[a]));
      for (std::size_t i = 0; i < c.size(); ++i)
        c[i] = (a == g.vertical ? g.z0 : 0.0) + static_cast<double>(i) * g.spacing[a];
      return c;
    };
    f.x = axis(0);
    if constexpr (GD == 3) f.y = axis(1);
    f.z = axis(g.vertical);
    static constexpr const char* u_names[] = {"u_x", "u_y", "u_z"};
    f.fields.emplace_back("n", solver_.primitive_field(Fi::n));
    for (int a = 0; a < GD; ++a)
      f.fields.emplace_back(u_names[a == GD - 1 ? 2 : a], solver_.primitive_field(Fi::u0 + a));
    f.fields.emplace_back("T", solver_.primitive_field(Fi::T));
    write_snapshot(dir_, f);
    std::vector<SnapshotEntry> all;
    for (std::size_t i = 0; i <= j; i += static_cast<std::size_t>(o_.fields_every))
      all.push_back({i, o_.protocol.sample_time(i, s_.frequency)});
    write_snapshot_index(dir_, f, all);
  }

  RunProfiles profiles() const {
    RunProfiles prof;
    prof.z = heights_;
    prof.nu = rec_.nu().mean();
    prof.T = rec_.field("T").mean();
    mask_temperature(prof.T, prof.nu);
    for (int ph = 0; ph < o_.protocol.phases; ++ph) {
      prof.nu_phase.push_back(rec_.nu().mean(ph));
      auto T = rec_.field("T").mean(ph);
      mask_temperature(T, prof.nu_phase.back());
      prof.T_phase.push_back(T);
    }
    return prof;
  }

  nlohmann::json manifest() const {
    nlohmann::json m = base_manifest("hydro", s_, o_.protocol);
    const auto stress = solver_.stress_average();
    const auto& dg = solver_.diagnostics();
    // grid_dim, scheme, Lz, dz, dx, e, pressure_factor, transport, e_T, seed
    options_to_manifest(m, o_);
    m["column_mass"] = p_.column_mass;
    m["steps"] = solver_.steps();
    m["steps_per_cycle_sampled"] = static_cast<double>(solver_.steps() - steps_at_sampling_) / o_.protocol.sampled;
    m["checks"] = {{"stress_balance_over_weight", (stress.plate - stress.ceiling) / p_.column_mass},
                   {"column_mass_relative_error", (solver_.column_mass() - p_.column_mass) / p_.column_mass},
                   {"max_abs_mass_correction", dg.max_abs_mass_correction},
                   {"negative_T_steps", dg.negative_T.count},
                   {"density_floor_hits", dg.density_floor.count}};
    m["step_limits"] = step_limits_of(dg.step_limits);
    if (decomposed_) m["ranks"] = ranks().size;  // the grid divided over them
    if constexpr (GD > 1)
      if (writes_) m["horizontal_rms_nu"] = write_horizontal_rms();
    return m;
  }
  /// Every step of the run by the bound that set its Δt: counts and shares.
  static nlohmann::json step_limits_of(const shaken::hydro::StepLimitCounts& c) {
    nlohmann::json counts, shares;
    const double total = static_cast<double>(std::max<std::uint64_t>(c.total(), 1));
    for (int l = 0; l < shaken::hydro::step_limit_count; ++l) {
      counts[shaken::hydro::step_limit_names[l]] = c.steps[l];
      shares[shaken::hydro::step_limit_names[l]] = static_cast<double>(c.steps[l]) / total;
    }
    return {{"definition",
             "every step of the run by the bound that set its dt (docs/hydro.md, \"What limits the step\"): "
             "advective, diffusive or cooling limit, the cap dt_max, scheme R's growth limit or dt_min "
             "(floor), or landing on a sample or cycle time"},
            {"counts", counts},
            {"shares", shares}};
  }
  nlohmann::json write_horizontal_rms() const {
    shaken::io::Table t;
    std::vector<double> ft;
    for (double j : lateral_[s_j]) ft.push_back(o_.protocol.transient + j / o_.protocol.phases);
    t.add(series_names[s_j], lateral_[s_j]);
    t.add("ft", ft);
    for (int c = s_j + 1; c < n_series; ++c) t.add(series_names[c], lateral_[c]);
    shaken::io::write_csv(dir_ / "horizontal_rms.csv", t);
    const auto last_cycle = [&](const std::vector<double>& v) {
      const std::size_t n = std::min<std::size_t>(v.size(), static_cast<std::size_t>(o_.protocol.phases));
      return series_stat(v.end() - static_cast<std::ptrdiff_t>(n), v.end(), true);
    };
    const auto& rms = lateral_[s_rms_max];
    const auto& layer = lateral_[s_layer];
    return {{"definition",
             "rms_max: max over heights with mean nu >= 0.05 of rms_xy(n)/mean_xy(n) (none: empty); rms_layer: sum_k "
             "rms_xy(n_k) / sum_k mean_xy(n_k); mode_kx, mode_ky, mode_share: the horizontal Fourier mode of n holding "
             "the largest share of its lateral variance at z_rms_max; per sample, series in horizontal_rms.csv"},
            {"max_over_samples", series_stat(rms.begin(), rms.end(), true)},
            {"mean_over_samples", series_stat(rms.begin(), rms.end(), false)},
            {"max_last_cycle", last_cycle(rms)},
            {"layer_mean_over_samples", series_stat(layer.begin(), layer.end(), false)},
            {"layer_max_last_cycle", last_cycle(layer)}};
  }
  void report(const nlohmann::json& m) const {
    std::fprintf(stderr,
                 "shake hydro: %s: %llu steps, z_max = %.2f +- %.2f, stress/weight = %.4f, %.0f s "
                 "(%.3g cell updates/s) -> %s\n",
                 case_name(s_.S, s_.Gamma).c_str(), static_cast<unsigned long long>(solver_.steps()),
                 m["summary"]["zmax_mean"].get<double>(), m["summary"]["zmax_std"].get<double>(),
                 m["checks"]["stress_balance_over_weight"].get<double>(), m["wall_time_s"].get<double>(),
                 static_cast<double>(solver_.steps()) * static_cast<double>(solver_.grid().size()) /
                     std::max(1e-9, m["wall_time_s"].get<double>()),
                 dir_.c_str());
  }

  const Clock::time_point wall_start_ = Clock::now();
  const bool writes_ = writes_run_files();  ///< a divided run: rank 0 writes (all compute them)
  const HydroOptions o_;
  const shaken::Shaking s_;
  const typename Solver::ParamsType p_;
  const std::filesystem::path dir_;
  const CheckpointSink sink_;
  Solver solver_;
  const shaken::analysis::UniformGrid plate_grid_, lab_grid_;
  const std::vector<double> heights_;
  StudyRecorder rec_;
  std::int64_t cycles_done_ = 0;
  double wall_before_ = 0.0;
  std::uint64_t steps_at_sampling_ = 0;
  std::size_t next_sample_ = 0;  // the next sample to take
  bool decomposed_ = false;      // the grid divided over the ranks (decompose)
  std::array<std::vector<double>, n_series> lateral_;
};

template <int GD, class Scheme, class Stepper>
nlohmann::json run_hydro_impl(const HydroOptions& o, bool show_progress) {
  return HydroRun<GD, Scheme, Stepper>(o).run(show_progress);
}

}  // namespace shake
