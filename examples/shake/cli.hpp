#pragma once
// The `shake` command line (CLI11): the app and the options it fills, built in one place so
// that the fuzz harness tests/fuzz/fuzz_options.cpp parses exactly what `shake` parses.
// The app binds the options by reference: a CommandLine is neither copied nor moved.

#include <string>

#include <CLI/CLI.hpp>
#include <shaken/core/error.hpp>

#include "runs.hpp"

namespace shake {

inline void add_point_options(CLI::App* app, PointOptions& o) {
  app->add_option("--S", o.S, "shaking strength S = Gamma A / sigma");
  app->add_option("--Gamma", o.Gamma, "peak plate acceleration / g");
  app->add_option("--fstar", o.fstar, "dimensionless frequency f sqrt(H/g)");
  app->add_option("--H", o.H, "poured depth H / sigma (also the length in f*)")
      ->capture_default_str();
  app->add_option("--e", o.e, "normal restitution coefficient, in (0, 1]")->capture_default_str();
  app->add_option("--transient", o.protocol.transient, "transient cycles before sampling")
      ->capture_default_str();
  app->add_option("--cycles", o.protocol.sampled, "sampled cycles")->capture_default_str();
  app->add_option("--phases", o.protocol.phases, "samples per cycle")->capture_default_str();
  app->add_flag(
      "--quick", o.quick,
      "short protocol: 20 sampled cycles after >= 30 transient cycles and >= 60 time units");
  app->add_option("--out", o.out, "output folder (default: out/<method>/<case>)");
  app->add_option("--seed", o.seed, "random seed")->capture_default_str();
  app->add_option("--resume", o.resume, "continue the killed run in this folder");
  app->add_option("--checkpoint-seconds", o.checkpoint_seconds, "wall seconds between checkpoints")
      ->capture_default_str();
}

inline void add_hydro_options(CLI::App* c, HydroOptions& h) {
  c->add_option("--grid-dim", h.grid_dim, "grid dimension 1 (column), 2 or 3")
      ->capture_default_str();
  c->add_option("--scheme", h.scheme, "R (reference) or M (finite volume)")->capture_default_str();
  c->add_option("--Lx", h.Lx, "box size along x")->capture_default_str();
  c->add_option("--Ly", h.Ly, "box size along y")->capture_default_str();
  c->add_option("--Lz", h.Lz, "plate-frame ceiling height")->capture_default_str();
  c->add_option("--dz", h.dz, "vertical grid spacing")->capture_default_str();
  c->add_option("--dx", h.dx, "horizontal grid spacing")->capture_default_str();
  c->add_option("--pressure-factor", h.pressure_factor, "two | one_plus_e")->capture_default_str();
  c->add_option("--transport", h.transport, "reference | enskog_full")->capture_default_str();
  c->add_option("--eT", h.e_T, "temperature-dependent restitution (1/0)")->capture_default_str();
  c->add_option("--horizontal-dissipation", h.horizontal_dissipation,
                "scheme R: horizontal density dissipation eps4 in [0, 0.25] (0 = off)")
      ->capture_default_str();
  c->add_option("--smoothing", h.smoothing,
                "low-density smoothing of u and T: default (R on, M off) | on | off")
      ->capture_default_str();
  c->add_option("--conservative-smoothing", h.conservative_smoothing,
                "scheme R: the smoothing of u in momentum-conserving flux form (1/0; 0 = [RC])")
      ->capture_default_str();
  c->add_option("--renormalise-mass", h.renormalise_mass,
                "scheme R: mass renormalisation of physics.md 4.4 (1/0)")
      ->capture_default_str();
  c->add_option("--dissipation-at-walls", h.dissipation_at_walls,
                "scheme R: density dissipation also at the wall faces (1/0; docs/hydro.md)")
      ->capture_default_str();
  c->add_option("--compact-diffusion", h.compact_diffusion,
                "scheme R: compact vertical viscous and heat fluxes instead of the wide stencil "
                "(1/0; docs/hydro.md)")
      ->capture_default_str();
  c->add_option("--ut-dissipation", h.ut_dissipation,
                "scheme R: vertical fourth-difference dissipation eps4 of u and T in [0, 0.25] "
                "(0 = off; docs/hydro.md)")
      ->capture_default_str();
  c->add_option("--t-sensor-dissipation", h.t_sensor_dissipation,
                "scheme R: kappa2 in [0, 0.5] of the sensor-switched second-difference "
                "dissipation of T (0 = off; docs/hydro.md)")
      ->capture_default_str();
  c->add_option("--threads", h.threads, "OpenMP threads over the columns of a 2-D/3-D grid")
      ->capture_default_str();
}

/// The scheme-R controls (`--renormalise-mass`, `--dissipation-at-walls`,
/// `--horizontal-dissipation`, `--compact-diffusion`, `--ut-dissipation`,
/// `--t-sensor-dissipation`, `--conservative-smoothing`) mean nothing to scheme M; given
/// with `--scheme M` they are refused rather than silently ignored.
inline void refuse_reference_only_options(const CLI::App* c, const HydroOptions& h) {
  if (h.scheme != "M") return;
  for (const std::string name :
       {"renormalise-mass", "dissipation-at-walls", "horizontal-dissipation", "compact-diffusion",
        "ut-dissipation", "t-sensor-dissipation", "conservative-smoothing"})
    if (c->count("--" + name) > 0)
      throw shaken::InvalidParameter(name, c->get_option("--" + name)->as<std::string>(),
                                     "only with --scheme R (scheme M has no such control)");
}

struct CommandLine {
  CLI::App app{
      "shake: vertically oscillated granular layers, event-driven MD and granular "
      "hydrodynamics (shaken library)"};
  MdOptions md;
  HydroOptions hy;
  SweepOptions sw;
  ReproduceOptions rp;
  bool full = false;  ///< reproduce --full (applied after parsing: rp.quick = false)
  CLI::App* md_cmd = nullptr;
  CLI::App* hy_cmd = nullptr;
  CLI::App* sw_cmd = nullptr;
  CLI::App* rp_cmd = nullptr;

  CommandLine() {
    app.require_subcommand(1);

    md_cmd = app.add_subcommand("md", "one event-driven MD run");
    add_point_options(md_cmd, md);
    md_cmd->add_option("--dim", md.dim, "particle dimension 1, 2 or 3")->capture_default_str();
    md_cmd->add_option("--Lx", md.Lx, "box size along x")->capture_default_str();
    md_cmd->add_option("--Ly", md.Ly, "box size along y")->capture_default_str();
    md_cmd->add_option("--ceiling", md.ceiling, "lab-frame ceiling height")->capture_default_str();
    md_cmd->add_option("--bin", md.bin, "histogram bin width")->capture_default_str();
    md_cmd->add_option("--restitution", md.restitution, "velocity | constant | elastic")
        ->capture_default_str();
    md_cmd->add_option("--queue", md.queue, "calendar | heap")->capture_default_str();

    hy_cmd = app.add_subcommand("hydro", "one granular-hydrodynamics run");
    add_point_options(hy_cmd, hy);
    add_hydro_options(hy_cmd, hy);

    sw_cmd = app.add_subcommand("sweep", "continuum sweep over Gamma at fixed S");
    add_point_options(sw_cmd, sw.point);
    add_hydro_options(sw_cmd, sw.point);
    sw_cmd->add_option("--Gammas", sw.gammas, "list of Gamma values")->required()->expected(1, -1);
    sw_cmd->add_option("--jobs", sw.jobs, "points run at once")->capture_default_str();

    rp_cmd = app.add_subcommand("reproduce", "every result of the reference study");
    rp_cmd->add_option("--out", rp.out, "output folder")->capture_default_str();
    rp_cmd->add_flag("--quick", rp.quick, "short protocol (the default)");
    rp_cmd->add_flag("--full", full, "the paper's protocol: 150 transient + 100 sampled cycles");
    rp_cmd->add_option("--jobs", rp.jobs, "runs at once")->capture_default_str();
    rp_cmd->add_option("--seed", rp.seed, "random seed of the MD runs")->capture_default_str();
    rp_cmd->add_flag("!--no-md", rp.md, "skip the MD runs");
    rp_cmd->add_flag("!--no-hydro", rp.hydro, "skip the continuum runs of Figs. 1-2");
    rp_cmd->add_flag("!--no-sweeps", rp.sweeps, "skip the continuum sweeps of Figs. 3-4");
    rp_cmd->add_flag("!--no-figures", rp.figures, "do not draw the figures");
    rp_cmd->add_flag(
        "--analyse-only", rp.analyse_only,
        "run nothing: rebuild tables, claims and figures from the run folders in --out");
  }
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;
};

}  // namespace shake
