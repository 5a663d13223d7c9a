// shake: the command line of the shaken library.
//   shake md        one MD point          shake hydro      one continuum point
//   shake sweep     continuum Γ sweep     shake reproduce  everything the paper shows
// Every run writes its own folder (manifest.json + CSV tables); see output.hpp.
#include <cstdio>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>
#include <shaken/core/error.hpp>
#include <shaken/io/atomic_file.hpp>

#include "resume.hpp"
#include "runs.hpp"

namespace {

void add_point_options(CLI::App* app, shake::PointOptions& o) {
  app->add_option("--S", o.S, "shaking strength S = Gamma A / sigma");
  app->add_option("--Gamma", o.Gamma, "peak plate acceleration / g");
  app->add_option("--fstar", o.fstar, "dimensionless frequency f sqrt(H/g)");
  app->add_option("--H", o.H, "poured depth H / sigma (also the length in f*)")->capture_default_str();
  app->add_option("--e", o.e, "normal restitution coefficient, in (0, 1]")->capture_default_str();
  app->add_option("--transient", o.protocol.transient, "transient cycles before sampling")
      ->capture_default_str();
  app->add_option("--cycles", o.protocol.sampled, "sampled cycles")->capture_default_str();
  app->add_option("--phases", o.protocol.phases, "samples per cycle")->capture_default_str();
  app->add_flag("--quick", o.quick, "short protocol: 20 sampled cycles after >= 30 transient cycles and >= 60 time units");
  app->add_option("--out", o.out, "output folder (default: out/<method>/<case>)");
  app->add_option("--seed", o.seed, "random seed")->capture_default_str();
  app->add_option("--resume", o.resume, "continue the killed run in this folder");
  app->add_option("--checkpoint-seconds", o.checkpoint_seconds,
                  "wall seconds between checkpoints")->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shake: vertically oscillated granular layers, event-driven MD and granular "
               "hydrodynamics (shaken library)"};
  app.require_subcommand(1);

  shake::MdOptions md;
  auto* md_cmd = app.add_subcommand("md", "one event-driven MD run");
  add_point_options(md_cmd, md);
  md_cmd->add_option("--dim", md.dim, "particle dimension 1, 2 or 3")->capture_default_str();
  md_cmd->add_option("--Lx", md.Lx, "box size along x")->capture_default_str();
  md_cmd->add_option("--Ly", md.Ly, "box size along y")->capture_default_str();
  md_cmd->add_option("--ceiling", md.ceiling, "lab-frame ceiling height")->capture_default_str();
  md_cmd->add_option("--bin", md.bin, "histogram bin width")->capture_default_str();
  md_cmd->add_option("--restitution", md.restitution, "velocity | constant | elastic")
      ->capture_default_str();
  md_cmd->add_option("--queue", md.queue, "calendar | heap")->capture_default_str();

  shake::HydroOptions hy;
  auto* hy_cmd = app.add_subcommand("hydro", "one granular-hydrodynamics run");
  add_point_options(hy_cmd, hy);
  auto add_hydro_options = [](CLI::App* c, shake::HydroOptions& h) {
    c->add_option("--grid-dim", h.grid_dim, "grid dimension 1 (column), 2 or 3")->capture_default_str();
    c->add_option("--scheme", h.scheme, "R (reference) or M (finite volume)")->capture_default_str();
    c->add_option("--Lx", h.Lx, "box size along x")->capture_default_str();
    c->add_option("--Ly", h.Ly, "box size along y")->capture_default_str();
    c->add_option("--Lz", h.Lz, "plate-frame ceiling height")->capture_default_str();
    c->add_option("--dz", h.dz, "vertical grid spacing")->capture_default_str();
    c->add_option("--dx", h.dx, "horizontal grid spacing")->capture_default_str();
    c->add_option("--pressure-factor", h.pressure_factor, "two | one_plus_e")->capture_default_str();
    c->add_option("--transport", h.transport, "reference | enskog_full")->capture_default_str();
    c->add_option("--eT", h.e_T, "temperature-dependent restitution (1/0)")->capture_default_str();
  };
  add_hydro_options(hy_cmd, hy);

  shake::SweepOptions sw;
  auto* sw_cmd = app.add_subcommand("sweep", "continuum sweep over Gamma at fixed S");
  add_point_options(sw_cmd, sw.point);
  add_hydro_options(sw_cmd, sw.point);
  sw_cmd->add_option("--Gammas", sw.gammas, "list of Gamma values")->required()->expected(1, -1);
  sw_cmd->add_option("--jobs", sw.jobs, "points run at once")->capture_default_str();

  shake::ReproduceOptions rp;
  bool full = false;
  auto* rp_cmd = app.add_subcommand("reproduce", "every result of the reference study");
  rp_cmd->add_option("--out", rp.out, "output folder")->capture_default_str();
  rp_cmd->add_flag("--quick", rp.quick, "short protocol (the default)");
  rp_cmd->add_flag("--full", full, "the paper's protocol: 150 transient + 100 sampled cycles");
  rp_cmd->add_option("--jobs", rp.jobs, "runs at once")->capture_default_str();
  rp_cmd->add_option("--seed", rp.seed, "random seed of the MD runs")->capture_default_str();
  rp_cmd->add_flag("!--no-md", rp.md, "skip the MD runs");
  rp_cmd->add_flag("!--no-hydro", rp.hydro, "skip the continuum runs of Figs. 1-2");
  rp_cmd->add_flag("!--no-sweeps", rp.sweeps, "skip the continuum sweeps of Figs. 3-4");
  rp_cmd->add_flag("!--no-figures", rp.figures, "do not draw the figures");
  rp_cmd->add_flag("--analyse-only", rp.analyse_only,
                   "run nothing: rebuild tables, claims and figures from the run folders in --out");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // prints the message; non-zero for errors, zero for --help
  }

  try {
    if (*md_cmd) {
      shake::run_md(md);
    } else if (*hy_cmd) {
      shake::run_hydro(hy);
    } else if (*sw_cmd) {
      shake::run_sweep(sw);
    } else if (*rp_cmd) {
      if (full) rp.quick = false;
      return shake::run_reproduce(rp);
    }
  } catch (const shake::Interrupted& e) {
    std::fprintf(stderr, "shake: %s\n", e.what());
    return 130;
  } catch (const shaken::InvalidParameter& e) {  // the message starts with "shaken: "
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const shaken::io::IoError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shake: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
