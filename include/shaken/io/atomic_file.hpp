#pragma once
// Atomic file output: the content goes to a temporary file next to the target, is flushed
// to disk (fsync), and is then renamed over the target. rename(2) within one directory is
// atomic, so a reader (or a run killed at any moment) sees either the previous complete
// file or the new complete file, never a truncated one.
//
// The temporary is "<target>.tmp.<pid>". A writer killed between creating and renaming it
// leaves it behind; the next write of the same target, and remove_stale_temporaries() (which
// `shake` calls on every run folder it starts or resumes in), delete those whose writer
// process no longer exists. A temporary of a live process (or of a reused pid) is left alone.

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace shaken::io {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
inline void write_all(int fd, const char* p, std::size_t n, const std::string& path) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw IoError("shaken: cannot write " + path + ": " + std::strerror(errno));
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

/// The writer's pid in a temporary's file name "<target>.tmp.<pid>" (target non-empty, pid
/// decimal digits only), or -1 if `name` is no such name.
inline long temporary_writer(std::string_view name, std::string_view target = {}) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string_view::npos || at == 0) return -1;
  if (!target.empty() && name.substr(0, at) != target) return -1;
  const std::string_view digits = name.substr(at + 5);
  if (digits.empty() || digits.size() > 9) return -1;
  long pid = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return -1;
    pid = pid * 10 + (c - '0');
  }
  return pid;
}

/// Whether process `pid` exists (kill(pid, 0): EPERM means it exists but is not ours).
inline bool process_alive(long pid) {
  if (pid <= 0) return true;  // not a writer's pid: never treated as stale
  if (pid == static_cast<long>(::getpid())) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}
}  // namespace detail

/// Removes the temporaries "<name>.tmp.<pid>" in `dir` (only those of file `target` if it is
/// given) whose writer process no longer exists; returns how many were removed. Never throws:
/// a folder that cannot be listed is left as it is.
inline std::size_t remove_stale_temporaries(const std::filesystem::path& dir,
                                            std::string_view target = {}) {
  std::size_t removed = 0;
  std::error_code ec;
  std::filesystem::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const long pid = detail::temporary_writer(name, target);
    if (pid < 0 || detail::process_alive(pid)) continue;
    std::error_code rm;
    if (it->is_regular_file(rm) && std::filesystem::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

/// Replaces `path` atomically with `content`. Throws IoError; on failure the previous
/// file (if any) is untouched and the temporary file is removed.
inline void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::string target = path.string();
  const std::string tmp = target + ".tmp." + std::to_string(::getpid());
  // the temporaries of this target left by killed writers (see the top of this file)
  remove_stale_temporaries(path.has_parent_path() ? path.parent_path() : std::filesystem::path("."),
                           path.filename().string());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError("shaken: cannot create " + tmp + ": " + std::strerror(errno));
  try {
    detail::write_all(fd, content.data(), content.size(), tmp);
    if (::fsync(fd) != 0) throw IoError("shaken: cannot sync " + tmp + ": " + std::strerror(errno));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw IoError("shaken: cannot close " + tmp + ": " + std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw IoError("shaken: cannot rename " + tmp + " to " + target + ": " + why);
  }
  // Make the rename itself durable.
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

/// Whole file as a string; throws IoError naming the file.
inline std::string read_file(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw IoError("shaken: cannot open " + path.string() + ": " + std::strerror(errno));
  std::string s;
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw IoError("shaken: cannot read " + path.string());
  return s;
}

}  // namespace shaken::io
