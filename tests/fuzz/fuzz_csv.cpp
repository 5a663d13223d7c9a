// libFuzzer harness: the CSV table parser (profile tables given to --initial-profile etc.).
// Any input must either parse or throw shaken::io::IoError; a parsed table must write back
// and re-parse to the same table.
#include <cmath>
#include <cstdint>
#include <string_view>

#include "shaken/io/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  shaken::io::Table t;
  try {
    t = shaken::io::parse_csv(text, "fuzz");
  } catch (const shaken::io::IoError&) {
    return 0;
  }
  std::string again;
  try {
    again = shaken::io::to_csv(t);
  } catch (const std::invalid_argument&) {
    return 0;  // a column name with a quote cannot be written back: refused cleanly
  }
  const auto u = shaken::io::parse_csv(again, "fuzz-roundtrip");
  if (u.names != t.names || u.rows() != t.rows()) __builtin_trap();
  for (std::size_t c = 0; c < t.columns.size(); ++c)
    for (std::size_t r = 0; r < t.rows(); ++r) {
      const double a = t.columns[c][r], b = u.columns[c][r];
      if (!(a == b || (std::isnan(a) && std::isnan(b)))) __builtin_trap();
    }
  return 0;
}
