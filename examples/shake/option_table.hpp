#pragma once
// One table per options struct (options.hpp) drives the four places an option appears:
// the command line (CLI11, cli.hpp), run.json (to_json / from_json) and the manifest. An
// entry names the option once: its command-line name, its JSON key, the member it fills,
// its help text, its integer range and how an older run.json without it is read.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>
#include <shaken/core/error.hpp>

namespace shake {

enum OptionFlag : unsigned {
  no_json = 1u << 0,     ///< not in run.json: does not change the results (out, resume, ...)
  in_manifest = 1u << 1, ///< also an entry of the manifest (same key and value as run.json)
  no_default = 1u << 2,  ///< the help shows no default value
  is_flag = 1u << 3,     ///< a command-line flag (takes no value)
  scheme_r = 1u << 4,    ///< a control of continuum scheme R only (refused with --scheme M)
  nullable = 1u << 5,    ///< null or absent in run.json: the struct's default value
};

/// One option. `get(o)` returns a reference to the member in an options struct `o`.
template <class Get>
struct OptionEntry {
  const char* cli;          ///< long name without "--" (nullptr: not on the command line)
  const char* key;          ///< run.json and manifest key (nullptr: the same as cli)
  Get get;
  const char* help;         ///< nullptr: given when the table is registered (--out)
  unsigned flags = 0;
  std::int64_t lo = 0;      ///< integer options: the range the command line accepts
  std::uint64_t hi = 0;
  std::optional<nlohmann::json> absent{};  ///< the value of a key missing in an older run.json

  const char* json_key() const noexcept { return key ? key : cli; }
  bool has(OptionFlag f) const noexcept { return (flags & f) != 0; }
};

template <class Get>
OptionEntry<Get> option(const char* cli, const char* key, Get get, const char* help, unsigned flags = 0,
                        std::int64_t lo = 0, std::uint64_t hi = 0, std::optional<nlohmann::json> absent = {}) {
  return {cli, key, std::move(get), help, flags, lo, hi, std::move(absent)};
}

/// The member `m` of an options struct, as the `get` of an entry.
#define SHAKE_MEMBER(m) [](auto& o_) -> auto& { return o_.m; }

template <class Table, class F>
void for_each_option(const Table& table, F&& f) {
  std::apply([&](const auto&... entry) { (f(entry), ...); }, table);
}

namespace detail {
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

/// An integer field: a JSON integer that fits `Int`. nlohmann's get<int> would convert 1e20
/// or -1.5 with undefined behaviour and wrap 4294967299 to 3; those are refused.
template <class Int>
void get_integer(const nlohmann::json& j, const char* key, Int& out) {
  const nlohmann::json& v = j.at(key);
  if (v.is_number_unsigned() && std::in_range<Int>(v.get<std::uint64_t>())) {
    out = static_cast<Int>(v.get<std::uint64_t>());
  } else if (v.is_number_integer() && !v.is_number_unsigned() &&
             std::in_range<Int>(v.get<std::int64_t>())) {
    out = static_cast<Int>(v.get<std::int64_t>());
  } else {
    throw shaken::InvalidParameter(key, v.dump(),
                                   "an integer in [" +
                                       std::to_string(std::numeric_limits<Int>::min()) + ", " +
                                       std::to_string(std::numeric_limits<Int>::max()) + "]");
  }
}
}  // namespace detail

/// run.json: every entry without no_json, under its key (std::optional: null when empty).
template <class Options, class Table>
void table_to_json(nlohmann::json& j, const Options& o, const Table& table, unsigned only = 0) {
  for_each_option(table, [&](const auto& e) {
    if (e.has(no_json) || (only != 0 && (e.flags & only) == 0)) return;
    const auto& v = e.get(o);
    if constexpr (detail::is_optional<std::remove_cvref_t<decltype(v)>>::value)
      j[e.json_key()] = v ? nlohmann::json(*v) : nlohmann::json();
    else
      j[e.json_key()] = v;
  });
}

/// The manifest's entries of a table (those flagged in_manifest), as in run.json.
template <class Options, class Table>
void table_to_manifest(nlohmann::json& m, const Options& o, const Table& table) {
  table_to_json(m, o, table, in_manifest);
}

/// Reads run.json: integers strictly (detail::get_integer), std::optional from null, a
/// missing key as the entry's `absent` value (or, if it has none, a json::out_of_range).
template <class Options, class Table>
void table_from_json(const nlohmann::json& j, Options& o, const Table& table) {
  for_each_option(table, [&](const auto& e) {
    if (e.has(no_json)) return;
    auto& v = e.get(o);
    using T = std::remove_cvref_t<decltype(v)>;
    const auto it = j.find(e.json_key());
    if (e.has(nullable) && (it == j.end() || it->is_null())) {
      const Options defaults{};
      v = e.get(defaults);
    } else if constexpr (detail::is_optional<T>::value) {
      const nlohmann::json& x = j.at(e.json_key());
      v = x.is_null() ? T() : T(x.template get<typename T::value_type>());
    } else if (it == j.end() && e.absent) {
      v = e.absent->template get<T>();
    } else if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      detail::get_integer(j, e.json_key(), v);
    } else {
      j.at(e.json_key()).get_to(v);
    }
  });
}

}  // namespace shake
