#pragma once
// Column tables as CSV: one header line of column names, then one row per line of
// numbers. Written with 17 significant digits (round-trip exact); a non-finite value is
// written as an empty field, meaning "masked" (e.g. T where ν < 0.01), so no results
// file ever holds nan or inf. Reading refuses malformed input with a message naming the
// file, the line and the column.

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "shaken/io/atomic_file.hpp"

namespace shaken::io {

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  ///< columns[c][row]; NaN = masked

  std::size_t rows() const noexcept { return columns.empty() ? 0 : columns.front().size(); }

  void add(std::string name, std::vector<double> values) {
    if (!columns.empty() && values.size() != rows())
      throw std::invalid_argument("shaken: column " + name + " has " + std::to_string(values.size()) +
                                  " rows, the table has " + std::to_string(rows()));
    names.push_back(std::move(name));
    columns.push_back(std::move(values));
  }

  /// Column by name; throws IoError naming the missing column.
  const std::vector<double>& column(std::string_view name) const {
    for (std::size_t c = 0; c < names.size(); ++c)
      if (names[c] == name) return columns[c];
    throw IoError("shaken: table has no column '" + std::string(name) + "'");
  }
};

/// A column name is non-empty and has no comma, quote, '#' at its start, or control
/// character (so that it survives a round trip through a CSV header line).
inline bool valid_column_name(std::string_view name) noexcept {
  if (name.empty() || name.front() == '#') return false;
  for (unsigned char c : name)
    if (c < 0x20 || c == 0x7f || c == ',' || c == '"') return false;
  return true;
}

inline std::string to_csv(const Table& t) {
  std::string out;
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    if (!valid_column_name(t.names[c]))
      throw std::invalid_argument("shaken: invalid CSV column name '" + t.names[c] +
                                  "' (empty, or with a comma, quote or control character)");
    out += (c ? "," : "") + t.names[c];
  }
  out += '\n';
  char buf[40];
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      if (c) out += ',';
      const double v = t.columns[c][r];
      if (std::isfinite(v)) {
        const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
        out.append(buf, res.ptr);
      }
    }
    out += '\n';
  }
  return out;
}

inline void write_csv(const std::filesystem::path& path, const Table& t) {
  write_file_atomically(path, to_csv(t));
}

/// Parses CSV text (as written by to_csv). `source` names the input in error messages.
inline Table parse_csv(std::string_view text, const std::string& source = "<csv>") {
  Table t;
  std::size_t line_no = 0, pos = 0;
  auto next_line = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    const auto end = text.find('\n', pos);
    line = text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    pos = end == std::string_view::npos ? text.size() : end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++line_no;
    return true;
  };
  auto fail = [&](const std::string& why) -> IoError {
    return IoError("shaken: malformed table " + source + ", line " + std::to_string(line_no) + ": " + why);
  };
  std::string_view line;
  do {
    if (!next_line(line)) throw IoError("shaken: table " + source + " is empty (no header line)");
  } while (line.empty() || line.front() == '#');
  for (std::size_t b = 0;;) {
    const auto e = line.find(',', b);
    std::string name(line.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b));
    if (name.empty()) throw fail("empty column name");
    if (!valid_column_name(name)) throw fail("column name with a quote or control character");
    t.names.push_back(std::move(name));
    if (e == std::string_view::npos) break;
    b = e + 1;
  }
  t.columns.assign(t.names.size(), {});
  while (next_line(line)) {
    if (line.empty() || line.front() == '#') continue;
    std::size_t c = 0, b = 0;
    for (;; ++c) {
      const auto e = line.find(',', b);
      const auto field = line.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b);
      if (c >= t.names.size())
        throw fail("more than " + std::to_string(t.names.size()) + " fields");
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!field.empty()) {
        const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
        if (r.ec != std::errc() || r.ptr != field.data() + field.size() || !std::isfinite(v))
          throw fail("column '" + t.names[c] + "': '" + std::string(field) + "' is not a finite number");
      }
      t.columns[c].push_back(v);
      if (e == std::string_view::npos) break;
      b = e + 1;
    }
    if (c + 1 != t.names.size())
      throw fail(std::to_string(c + 1) + " fields, expected " + std::to_string(t.names.size()));
  }
  return t;
}

inline Table read_csv(const std::filesystem::path& path) {
  return parse_csv(read_file(path), path.string());
}

}  // namespace shaken::io
