// shake: the command line of the shaken library.
//   shake md        one MD point          shake hydro      one continuum point
//   shake sweep     continuum Γ sweep     shake reproduce  everything the paper shows
// Every run writes its own folder (manifest.json + CSV tables); see output.hpp.
//
// Exit status: 0 done (also --help, --version); 2 a bad parameter or command line (the
// message names the option and its allowed range); 3 a file problem (output folder, run.json,
// checkpoint); 4 the figure script failed (reproduce); 5 a run stopped by its watchdog (its
// clock no longer advanced; the message names the cause; core/stall.hpp); 130 stopped by SIGINT/SIGTERM with a
// checkpoint written; 1 anything else, which is a bug or a fault of the run itself.
// Under mpirun (ranks.hpp) `sweep` and `reproduce` spread their points over the ranks; rank
// 0 prints, and the job ends with rank 0's status.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>
#include <shaken/core/error.hpp>
#include <shaken/core/stall.hpp>
#include <shaken/io/atomic_file.hpp>
#include <shaken/version.hpp>

#include "cli.hpp"
#include "limits.hpp"
#include "output.hpp"
#include "ranks.hpp"
#include "resume.hpp"
#include "runs.hpp"

namespace {

/// The folder a point runs in (as run_md_impl / run_hydro_impl derive it), made ready up
/// front (output.hpp) and written into `given.out` so that the run uses exactly it.
template <class Options>
void prepare_point(Options& given, const Options& resolved, const char* method) {
  if (given.resume.empty() && given.out.empty()) {
    const shaken::Shaking s = resolved.shaking();
    given.out = (std::filesystem::path("out") / method / shake::case_name(s.S, s.Gamma)).string();
  }
  // one process prepares the folder (it checks, probes and cleans it): under mpirun rank 0,
  // while the others wait at the barrier after this (a failure there ends the job)
  if (shake::ranks().leader())
    shake::prepare_run_folder(given.resume.empty() ? given.out : given.resume, !given.resume.empty());
}

/// One point runs in one process: several ranks would run it into the same folder.
void refuse_ranks(const char* command) {
  if (shake::ranks().distributed())
    throw shaken::InvalidParameter("mpirun -np", std::to_string(shake::ranks().size),
                                   std::string("1 for shake ") + command +
                                       " (one point runs in one process; shake sweep and shake reproduce "
                                       "spread their points over the ranks)");
}

/// Under mpirun a continuum run is decomposed over the ranks (HydroRun): on a 2-D or 3-D grid
/// (either scheme, every stepper).
void refuse_undecomposable(const shake::HydroOptions& o) {
  if (!shake::ranks().distributed()) return;
  const std::string np = std::to_string(shake::ranks().size);
  if (o.grid_dim == 1)
    throw shaken::InvalidParameter("mpirun -np", np,
                                   "1 for shake hydro --grid-dim 1 (a column is not divided; "
                                   "mpirun -np K shake hydro divides a 2-D or 3-D grid)");
  // the solver's horizontal counts (hydro::Solver)
  const auto count = [](double L, double d) { return static_cast<int>(std::llround(L / d)); };
  shake::check_divisible({count(o.Lx, o.dx), o.grid_dim == 3 ? count(o.Ly, o.dx) : 1});
}

/// Under mpirun each rank runs one point at a time: more at once means more ranks.
void refuse_jobs(const CLI::App* cmd) {
  if (shake::ranks().distributed() && cmd->count("--jobs") > 0)
    throw shaken::InvalidParameter("jobs", cmd->get_option("--jobs")->as<std::string>(),
                                   "not with mpirun -np " + std::to_string(shake::ranks().size) +
                                       " (each rank runs one point at a time; start more ranks instead)");
}

int run(shake::CommandLine& cl) {
  if (*cl.md_cmd) {
    refuse_ranks("md");
    const shake::MdOptions o = shake::resolve_md_options(cl.md);  // resume.hpp
    shake::check_limits(o);                                         // options.hpp
    prepare_point(cl.md, o, "md");
    shake::run_md(cl.md);
  } else if (*cl.hy_cmd) {
    const shake::HydroOptions o = shake::resolve_hydro_options(cl.hy);
    shake::check_limits(o);
    refuse_undecomposable(o);
    prepare_point(cl.hy, o, "hydro");  // rank 0 prepares the folder
    shake::rank_barrier();             // the others wait for it
    shake::divide_the_run();           // under mpirun: one run, its grid over the ranks
    shake::run_hydro(cl.hy);
  } else if (*cl.sw_cmd) {
    refuse_jobs(cl.sw_cmd);
    shake::run_sweep(cl.sw);  // checks and prepares every point before running any
  } else if (*cl.rp_cmd) {
    refuse_jobs(cl.rp_cmd);
    return shake::run_reproduce(cl.rp);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // first of all: a stop signal during the set-up is then seen by the run's first poll
  shake::install_stop_handlers();
  shake::CommandLine cl;  // the app and its options (cli.hpp)
  cl.app.set_version_flag("--version", std::string("shake (shaken) ") + shaken::version_string +
                                           ", git " + shake::git_revision());
  try {
    cl.app.parse(argc, argv);
    cl.finish();  // flags applied, contradicting or ignored options refused
  } catch (const CLI::ParseError& e) {
    // prints the message; 0 for --help and --version. Every other parse error (unknown
    // option, malformed number, missing subcommand) is a bad parameter: exit 2.
    return cl.app.exit(e) == 0 ? 0 : 2;
  } catch (const shaken::InvalidParameter& e) {  // strict integers (cli.hpp), conflicts
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  // Messages of an MPI job: rank 0's; another rank speaks only of what went wrong on it
  // alone (a bad parameter is the same on every rank).
  auto say = [](const std::string& text, bool same_on_every_rank) {
    if (shake::ranks().leader())
      std::fprintf(stderr, "%s\n", text.c_str());
    else if (!same_on_every_rank)
      std::fprintf(stderr, "shake (rank %d of %d): %s\n", shake::ranks().rank, shake::ranks().size, text.c_str());
  };
  // MPI, if a launcher started this process (ranks.hpp). It ends after the messages below:
  // its end waits for every rank, and a rank that leaves first may have the job stopped.
  std::optional<shake::RankSession> session;
  try {
    session.emplace();
    try {
      const int status = run(cl);
      session->finish();
      return status;
    } catch (const shake::RankExit& e) {  // the job's status, which rank 0 reports
      return e.status;
    }
  } catch (const shake::Interrupted& e) {
    say(std::string("shake: ") + e.what(), true);
    if (shake::end_together()) session->finish();  // every rank is here
    return 130;
  } catch (const shaken::InvalidParameter& e) {  // the message starts with "shaken: "
    say(e.what(), true);
    if (shake::end_together()) session->finish();  // every rank is here
    return 2;
  } catch (const shaken::io::IoError& e) {
    say(e.what(), false);
    return 3;
  } catch (const shaken::Stalled& e) {  // the engines' watchdogs (core/stall.hpp)
    say(std::string("shake: stopped by the watchdog: ") + e.what(), shake::run_divided());
    if (shake::end_together()) session->finish();  // every rank is here
    return 5;
  } catch (const shake::RunFault& e) {  // the same on every rank of a divided run
    say(std::string("shake: error: ") + e.what(), shake::run_divided());
    if (shake::end_together()) session->finish();  // every rank is here
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {  // a file problem all the same
    say(std::string("shake: ") + e.what(), false);
    return 3;
  } catch (const std::exception& e) {
    say(std::string("shake: error: ") + e.what(), false);
    return 1;
  }
}
