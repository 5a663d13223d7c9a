#pragma once
// A run's output folder: manifest.json and CSV tables, each written atomically.
//   profile_mean.csv   z, nu, T (+ extra columns), time-averaged over all samples
//   profile_phase.csv  z, nu_p<k>, T_p<k> for every phase k (f t mod 1 = k/phases)
//   zmax.csv           j, t, ft, plate_z, z_max for every sample
//   spectrum.csv       k, f_r, fstar_r, P (physics.md §5.4)
//   horizontal_rms.csv j, ft, rms_max, z_rms_max, rms_layer (2-D/3-D continuum runs only,
//                      written by shake_hydro_impl.hpp; physics.md §4.7)
// Masked values (T where ν < 0.01, heights no sample reached) are empty fields.

#include <fcntl.h>
#include <limits.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <shaken/core/shaking.hpp>
#include <shaken/io/atomic_file.hpp>
#include <shaken/io/csv.hpp>
#include <shaken/version.hpp>

#include "study.hpp"

namespace shake {

struct RunProfiles {
  std::vector<double> z;
  std::vector<double> nu, T;
  std::vector<std::vector<double>> nu_phase, T_phase;
  std::map<std::string, std::vector<double>> extra_mean;  ///< more time-averaged columns
};

/// ν below which T is not reported (physics.md §2.7, [P12]).
inline constexpr double temperature_mask_nu = 0.01;

/// Mean or maximum of a per-sample series over the samples that have a value (NaN entries
/// skipped); null in the manifest when there is none.
template <class It>
nlohmann::json series_stat(It first, It last, bool want_max) {
  double acc = 0.0;
  std::size_t n = 0;
  for (auto it = first; it != last; ++it) {
    if (std::isnan(*it)) continue;
    acc = want_max ? (n ? std::max(acc, *it) : *it) : acc + *it;
    ++n;
  }
  if (n == 0) return nullptr;
  return want_max ? acc : acc / static_cast<double>(n);
}

inline void mask_temperature(std::vector<double>& T, const std::vector<double>& nu) {
  for (std::size_t k = 0; k < T.size(); ++k)
    if (!(nu[k] >= temperature_mask_nu)) T[k] = std::nan("");
}

const char* git_revision();  // defined in revision.cpp (generated at configure time)

inline nlohmann::json base_manifest(const std::string& method, const shaken::Shaking& s,
                                    const Protocol& p) {
  nlohmann::json m;
  m["method"] = method;
  m["S"] = s.S;
  m["Gamma"] = s.Gamma;
  m["fstar"] = s.fstar;
  m["H"] = s.length;
  m["frequency"] = s.frequency;
  m["amplitude"] = s.amplitude;
  m["protocol"] = {{"transient_cycles", p.transient}, {"sampled_cycles", p.sampled},
                   {"phases", p.phases}};
  m["shaken_version"] = shaken::version_string;
  m["git_revision"] = git_revision();
  return m;
}

inline void write_json(const std::filesystem::path& path, const nlohmann::json& j) {
  shaken::io::write_file_atomically(path, j.dump(2) + "\n");
}

/// Writes the tables and returns the summary block for the manifest.
inline nlohmann::json write_run_tables(const std::filesystem::path& dir, const RunProfiles& prof,
                                       const StudyRecorder& rec, const shaken::Shaking& s) {
  using shaken::io::Table;
  const Protocol& p = rec.protocol();
  {
    Table t;
    t.add("z", prof.z);
    t.add("nu", prof.nu);
    t.add("T", prof.T);
    for (const auto& [name, col] : prof.extra_mean) t.add(name, col);
    shaken::io::write_csv(dir / "profile_mean.csv", t);
  }
  {
    Table t;
    t.add("z", prof.z);
    for (int k = 0; k < p.phases; ++k) t.add("nu_p" + std::to_string(k), prof.nu_phase[k]);
    for (int k = 0; k < p.phases; ++k) t.add("T_p" + std::to_string(k), prof.T_phase[k]);
    shaken::io::write_csv(dir / "profile_phase.csv", t);
  }
  const ZmaxSummary zs = summarise_zmax(rec.zmax(), s.frequency, s.length, p.phases);
  {
    Table t;
    std::vector<double> j, time, ft;
    for (auto idx : rec.sample_index()) {
      j.push_back(static_cast<double>(idx));
      time.push_back(p.sample_time(idx, s.frequency));
      ft.push_back(p.transient + static_cast<double>(idx) / p.phases);
    }
    t.add("j", j);
    t.add("t", time);
    t.add("ft", ft);
    t.add("plate_z", rec.plate());
    t.add("z_max", rec.zmax());
    shaken::io::write_csv(dir / "zmax.csv", t);
  }
  {
    Table t;
    std::vector<double> k, fr, fsr;
    for (std::size_t i = 0; i < zs.spectrum.power.size(); ++i) {
      k.push_back(static_cast<double>(zs.spectrum.k_lo + i));
      fr.push_back(zs.spectrum.frequency(i));
      fsr.push_back(zs.spectrum.frequency(i) * std::sqrt(s.length));
    }
    t.add("k", k);
    t.add("f_r", fr);
    t.add("fstar_r", fsr);
    t.add("P", zs.spectrum.power);
    shaken::io::write_csv(dir / "spectrum.csv", t);
  }
  return {{"zmax_mean", zs.mean}, {"zmax_std", zs.stddev}, {"Pstar_max", zs.Pstar_max},
          {"fstar_r_max", zs.fstar_r_max}, {"k_max", zs.k_max}, {"samples", rec.zmax().size()}};
}

/// Makes `dir` ready for a run, or throws shaken::io::IoError (shake: exit 3) naming it:
///  * every name in the path at most NAME_MAX bytes, the whole at most PATH_MAX;
///  * a fresh run (resume = false) needs a folder that does not exist or is empty: a run's
///    folder holds one run's files only, so rerunning into a used folder is refused rather
///    than leaving the older run's tables beside the new ones (continue it with --resume, or
///    remove it, or choose another --out);
///  * the folder is created (a file in its place or above it, no permission, a read-only
///    file system: refused) and must take a new file;
///  * temporaries of killed writers in it are removed (atomic_file.hpp).
inline void prepare_run_folder(const std::filesystem::path& dir, bool resume) {
  namespace fs = std::filesystem;
  using shaken::io::IoError;
  const std::string d = dir.string();
  if (d.empty()) throw IoError("shaken: empty output folder name");
  if (d.size() >= PATH_MAX)
    throw IoError("shaken: output folder " + d.substr(0, 60) + "...: path of " +
                  std::to_string(d.size()) + " bytes, at most " + std::to_string(PATH_MAX - 1));
  for (const auto& part : dir)
    if (part.string().size() > NAME_MAX)
      throw IoError("shaken: output folder " + d.substr(0, 60) + "...: the name " + part.string().substr(0, 40) +
                    "... has " + std::to_string(part.string().size()) + " bytes, at most " +
                    std::to_string(NAME_MAX));
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw IoError("shaken: output folder " + d + " exists and is not a folder");
  if (!resume && fs::is_directory(st)) {
    fs::directory_iterator it(dir, ec);
    if (ec) throw IoError("shaken: cannot read output folder " + d + ": " + ec.message());
    if (it != fs::directory_iterator()) {
      const std::string what =
          fs::exists(dir / "checkpoint.bin")  ? "a killed run (continue it with --resume " + d + ")"
          : fs::exists(dir / "manifest.json") ? std::string("a finished run")
                                              : "files (" + it->path().filename().string() + ", ...)";
      throw IoError("shaken: output folder " + d + " already holds " + what +
                    "; a run's folder holds one run only: remove it or choose another --out");
    }
  }
  fs::create_directories(dir, ec);
  if (ec) throw IoError("shaken: cannot create output folder " + d + ": " + ec.message());
  const std::string probe = (dir / (".shake_probe." + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
    throw IoError("shaken: output folder " + d + " does not take new files: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
  shaken::io::remove_stale_temporaries(dir);
}

}  // namespace shake
