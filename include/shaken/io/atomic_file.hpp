#pragma once
// Atomic file output: the content goes to a temporary file next to the target, is flushed
// to disk (fsync), and is then renamed over the target. rename(2) within one directory is
// atomic, so a reader (or a run killed at any moment) sees either the previous complete
// file or the new complete file, never a truncated one.

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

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
}  // namespace detail

/// Replaces `path` atomically with `content`. Throws IoError; on failure the previous
/// file (if any) is untouched and the temporary file is removed.
inline void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::string target = path.string();
  const std::string tmp = target + ".tmp." + std::to_string(::getpid());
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
