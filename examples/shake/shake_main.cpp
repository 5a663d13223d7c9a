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

#include "cli.hpp"
#include "resume.hpp"
#include "runs.hpp"

int main(int argc, char** argv) {
  shake::CommandLine cl;  // the app and its options (cli.hpp)
  try {
    cl.app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cl.app.exit(e);  // prints the message; non-zero for errors, zero for --help
  }
  try {
    if (*cl.md_cmd) {
      shake::run_md(cl.md);
    } else if (*cl.hy_cmd) {
      shake::refuse_reference_only_options(cl.hy_cmd, cl.hy);
      shake::run_hydro(cl.hy);
    } else if (*cl.sw_cmd) {
      shake::refuse_reference_only_options(cl.sw_cmd, cl.sw.point);
      shake::run_sweep(cl.sw);
    } else if (*cl.rp_cmd) {
      if (cl.full) cl.rp.quick = false;
      return shake::run_reproduce(cl.rp);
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
