#pragma once
// The `shake` command line (CLI11): the app and the options it fills, built in one place so
// that the fuzz harness tests/fuzz/fuzz_options.cpp parses exactly what `shake` parses.
// The app binds the options by reference: a CommandLine is neither copied nor moved.
//
// Integer and boolean options are read strictly (strict_integer, strict_bool below): CLI11
// alone reads "010" as octal 8, "0x10" as 16, wraps "-1" into 2^64 - 1 for the unsigned seed,
// clamps digit strings beyond 2^64, and takes any non-zero number as true. Such values throw
// shaken::InvalidParameter from inside CLI::App::parse (shake: exit 2).

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include <CLI/CLI.hpp>
#include <shaken/core/error.hpp>

#include "runs.hpp"

namespace shake {

/// A decimal integer in [lo, hi] (optional sign, leading zeros read as decimal), rewritten
/// in canonical form for CLI11's conversion; anything else is InvalidParameter naming `name`.
template <class Int>
CLI::Validator strict_integer(std::string name, Int lo, Int hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [name, lo, hi, range](std::string& s) -> std::string {
        const char* b = s.data();
        const char* e = b + s.size();
        const bool neg = b != e && *b == '-';
        if (b != e && (*b == '-' || *b == '+')) ++b;
        if (b == e || !std::all_of(b, e, [](char c) { return c >= '0' && c <= '9'; }))
          throw shaken::InvalidParameter(name, s, "a decimal integer in " + range);
        std::uint64_t mag = 0;
        const auto r = std::from_chars(b, e, mag);  // base 10
        bool ok = r.ec == std::errc() && r.ptr == e;
        std::int64_t neg_value = 0;
        if (ok && neg && mag != 0) {
          ok = mag <= std::uint64_t{1} << 63;
          neg_value = mag == std::uint64_t{1} << 63 ? std::numeric_limits<std::int64_t>::min()
                                                   : -static_cast<std::int64_t>(mag);
          ok = ok && std::cmp_greater_equal(neg_value, lo) && std::cmp_less_equal(neg_value, hi);
        } else if (ok) {
          ok = std::cmp_greater_equal(mag, lo) && std::cmp_less_equal(mag, hi);
        }
        if (!ok) throw shaken::InvalidParameter(name, s, range);
        s = neg && mag != 0 ? std::to_string(neg_value) : std::to_string(mag);
        return {};
      },
      "INT in " + range);
}

/// 1/0 or true/false (CLI11 alone reads "2" or "-7" as true).
inline CLI::Validator strict_bool(std::string name) {
  return CLI::Validator(
      [name](std::string& s) -> std::string {
        if (s == "1" || s == "true") s = "1";
        else if (s == "0" || s == "false") s = "0";
        else throw shaken::InvalidParameter(name, s, "1 or 0 (true or false)");
        return {};
      },
      "1/0");
}

/// Registers the options of a table (option_table.hpp) with CLI11, in the table's order:
/// integers read by strict_integer in the entry's range, booleans by strict_bool, flags as
/// flags; `out_help` is the help of an entry that has none (--out).
template <class Options, class Table>
void add_table_options(CLI::App* app, Options& o, const Table& table, const std::string& out_help = {}) {
  for_each_option(table, [&](const auto& e) {
    if (!e.cli) return;
    auto& v = e.get(o);
    using T = std::remove_cvref_t<decltype(v)>;
    const std::string name = std::string("--") + e.cli, help = e.help ? e.help : out_help;
    if constexpr (std::is_same_v<T, bool>) {
      if (e.has(is_flag)) {
        app->add_flag(name, v, help);
        return;
      }
    }
    CLI::Option* c = app->add_option(name, v, help);
    if (!e.has(no_default)) c->capture_default_str();
    if constexpr (std::is_same_v<T, bool>)
      c->transform(strict_bool(e.cli));
    else if constexpr (std::is_integral_v<T>)
      c->transform(strict_integer<T>(e.cli, static_cast<T>(e.lo), static_cast<T>(e.hi)));
  });
}

/// The scheme-R controls (the hydro table's entries flagged scheme_r: --horizontal-dissipation,
/// --conservative-smoothing, --renormalise-mass, ...) mean nothing to scheme M; given with
/// `--scheme M` they are refused rather than silently ignored.
inline void refuse_reference_only_options(const CLI::App* c, const HydroOptions& h) {
  if (h.scheme != "M") return;
  for_each_option(hydro_table(), [&](const auto& e) {
    const std::string name = e.cli ? e.cli : "";
    if (e.has(scheme_r) && c->count("--" + name) > 0)
      throw shaken::InvalidParameter(name, c->get_option("--" + name)->as<std::string>(),
                                     "only with --scheme R (scheme M has no such control)");
  });
}

/// The text of an option as given (for messages).
inline std::string given_text(const CLI::App* c, const std::string& name) {
  const CLI::Option* o = c->get_option("--" + name);
  return o->get_items_expected_max() == 0 ? "true" : o->as<std::string>();
}
/// Throws InvalidParameter if `--a` was given together with `--b` (the message names both).
inline void refuse_together(const CLI::App* c, const std::string& a, const std::string& b,
                            const std::string& why) {
  if (c->count("--" + a) > 0 && c->count("--" + b) > 0)
    throw shaken::InvalidParameter(a, given_text(c, a), "only without --" + b + " (" + why + ")");
}
/// With --resume, a run takes its parameters from DIR/run.json: any other option but those
/// in `allowed` would be silently ignored, so it is refused.
inline void refuse_with_resume(const CLI::App* c, std::initializer_list<const char*> allowed) {
  if (c->count("--resume") == 0) return;
  for (const CLI::Option* o : c->get_options()) {
    if (o->count() == 0 || o->get_lnames().empty()) continue;
    const std::string name = o->get_lnames().front();
    if (name == "resume" || std::any_of(allowed.begin(), allowed.end(),
                                        [&](const char* a) { return name == a; }))
      continue;
    throw shaken::InvalidParameter(name, given_text(c, name),
                                   "only without --resume (a resumed run takes its parameters "
                                   "from DIR/run.json)");
  }
}
/// --quick sets the whole protocol: explicit --transient, --cycles or --phases would be ignored.
inline void refuse_with_quick(const CLI::App* c) {
  for (const char* name : {"transient", "cycles", "phases"})
    refuse_together(c, name, "quick", "--quick sets the protocol");
}

struct CommandLine {
  CLI::App app{
      "shake: vertically oscillated granular layers, event-driven MD and granular "
      "hydrodynamics (shaken library)"};
  MdOptions md;
  HydroOptions hy;
  SweepOptions sw;
  ReproduceOptions rp;
  bool full = false;  ///< reproduce --full (applied by finish: rp.quick = false)
  bool no_md = false, no_hydro = false, no_sweeps = false, no_figures = false;
  CLI::App* md_cmd = nullptr;
  CLI::App* hy_cmd = nullptr;
  CLI::App* sw_cmd = nullptr;
  CLI::App* rp_cmd = nullptr;

  CommandLine() {
    app.require_subcommand(1);

    md_cmd = app.add_subcommand("md", "one event-driven MD run");
    add_table_options(md_cmd, md, point_table(), "output folder (default: out/md/<case>)");
    add_table_options(md_cmd, md, md_table());

    hy_cmd = app.add_subcommand("hydro", "one granular-hydrodynamics run");
    add_table_options(hy_cmd, hy, point_table(), "output folder (default: out/hydro/<case>)");
    add_table_options(hy_cmd, hy, hydro_table());

    sw_cmd = app.add_subcommand("sweep", "continuum sweep over Gamma at fixed S");
    add_table_options(sw_cmd, sw.point, point_table(),
                      "output folder, one subfolder G<Gamma> per point (default: out/sweep/S<S>)");
    add_table_options(sw_cmd, sw.point, hydro_table());
    sw_cmd->add_option("--Gammas", sw.gammas, "list of Gamma values (not with --resume)")
        ->expected(1, -1);
    sw_cmd->add_option("--jobs", sw.jobs, "points run at once")
        ->capture_default_str()
        ->transform(strict_integer<int>("jobs", 1, max_jobs));

    rp_cmd = app.add_subcommand("reproduce", "every result of the reference study");
    rp_cmd->add_option("--out", rp.out, "output folder")->capture_default_str();
    rp_cmd->add_flag("--quick", rp.quick, "short protocol (the default)");
    rp_cmd->add_flag("--full", full, "the paper's protocol: 150 transient + 100 sampled cycles");
    rp_cmd->add_option("--jobs", rp.jobs, "runs at once")
        ->capture_default_str()
        ->transform(strict_integer<int>("jobs", 1, max_jobs));
    rp_cmd->add_option("--seed", rp.seed, "random seed of the MD runs")
        ->capture_default_str()
        ->transform(strict_integer<std::uint64_t>("seed", 0, std::numeric_limits<std::uint64_t>::max()));
    rp_cmd->add_option("--scheme", rp.scheme, "continuum scheme: R (reference) or M (finite volume)")
        ->capture_default_str();
    rp_cmd->add_option("--stepper", rp.stepper,
                       "continuum time stepper: explicit | imex (scheme M only)")
        ->capture_default_str();
    rp_cmd->add_flag("--no-md", no_md, "skip the MD runs");
    rp_cmd->add_flag("--no-hydro", no_hydro, "skip the continuum runs of Figs. 1-2");
    rp_cmd->add_flag("--no-sweeps", no_sweeps, "skip the continuum sweeps of Figs. 3-4");
    rp_cmd->add_flag("--no-figures", no_figures, "do not draw the figures");
    rp_cmd->add_flag(
        "--analyse-only", rp.analyse_only,
        "run nothing: rebuild tables, claims and figures from the run folders in --out");
  }
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// After parse: applies the flags that set other fields and refuses options that would be
  /// ignored or that contradict each other (InvalidParameter naming both; shake: exit 2).
  void finish() {
    if (*md_cmd) {
      refuse_with_resume(md_cmd, {"checkpoint-seconds"});
      refuse_with_quick(md_cmd);
      const bool elastic = md.restitution == "elastic";
      if (elastic && md_cmd->count("--e") > 0 && md.e != 1.0)
        throw shaken::InvalidParameter("e", given_text(md_cmd, "e"),
                                       "only 1 with --restitution elastic");
      if (elastic) md.e = 1.0;  // what the run uses, so that run.json and the manifest say so
      check_queue(md);  // options.hpp
      if (md.restitution != "constant" && md_cmd->count("--collapse-speed") > 0)
        throw shaken::InvalidParameter("collapse-speed", given_text(md_cmd, "collapse-speed"),
                                       "only with --restitution constant (the other laws "
                                       "need no guard)");
      if (md.dim < 3 && md_cmd->count("--Ly") > 0)
        throw shaken::InvalidParameter("Ly", given_text(md_cmd, "Ly"), "only with --dim 3");
      if (md.dim < 2 && md_cmd->count("--Lx") > 0)
        throw shaken::InvalidParameter("Lx", given_text(md_cmd, "Lx"), "only with --dim 2 or 3");
    } else if (*hy_cmd) {
      refuse_with_resume(hy_cmd, {"checkpoint-seconds", "threads"});
      refuse_with_quick(hy_cmd);
      refuse_reference_only_options(hy_cmd, hy);
      if (hy.grid_dim == 1 && hy_cmd->count("--dx") > 0)
        throw shaken::InvalidParameter("dx", given_text(hy_cmd, "dx"),
                                       "only with --grid-dim 2 or 3 (a column has no dx)");
    } else if (*sw_cmd) {
      refuse_with_resume(sw_cmd, {"checkpoint-seconds", "threads", "jobs"});
      refuse_with_quick(sw_cmd);
      refuse_reference_only_options(sw_cmd, sw.point);
      refuse_together(sw_cmd, "Gamma", "Gammas", "a sweep takes its Gamma values from --Gammas");
      refuse_together(sw_cmd, "fstar", "Gammas", "a sweep runs at fixed S over --Gammas");
      if (sw_cmd->count("--resume") == 0 && sw.gammas.empty())
        throw shaken::InvalidParameter("Gammas", "(none)", "at least one value");
      if (sw.point.grid_dim == 1 && sw_cmd->count("--dx") > 0)
        throw shaken::InvalidParameter("dx", given_text(sw_cmd, "dx"),
                                       "only with --grid-dim 2 or 3 (a column has no dx)");
    } else if (*rp_cmd) {
      refuse_together(rp_cmd, "quick", "full", "one protocol");
      for (const char* name : {"jobs", "seed", "scheme", "stepper", "no-md", "no-hydro", "no-sweeps"})
        refuse_together(rp_cmd, name, "analyse-only", "--analyse-only runs nothing");
      check_scheme_and_stepper(rp.scheme, rp.stepper);
      if (full) rp.quick = false;
      rp.md = !no_md;
      rp.hydro = !no_hydro;
      rp.sweeps = !no_sweeps;
      rp.figures = !no_figures;
    }
  }
};

}  // namespace shake
