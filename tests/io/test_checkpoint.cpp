#include <cmath>
#include <cstdint>

#include <doctest/doctest.h>

#include "shaken/io/checkpoint.hpp"

using namespace shaken::io;

namespace {
Checkpoint sample() {
  BinaryWriter w;
  w.put(3.25);
  w.put<std::uint64_t>(42);
  w.put(std::vector<double>{1.0 / 3.0, -0.0, 1e-310});
  w.put(std::string_view("rng state"));
  return Checkpoint{"md/3", "{\"S\":8,\"Gamma\":56.5}", w.take()};
}
}  // namespace

TEST_CASE("checkpoint round trip is bit-exact") {
  const std::string bytes = encode_checkpoint(sample());
  const Checkpoint c = decode_checkpoint(bytes, "ck", "md/3", "{\"S\":8,\"Gamma\":56.5}");
  BinaryReader r(c.payload, "ck");
  CHECK(r.get<double>() == 3.25);
  CHECK(r.get<std::uint64_t>() == 42);
  const auto v = r.get_vector<double>();
  REQUIRE(v.size() == 3);
  CHECK(v[0] == 1.0 / 3.0);
  CHECK(std::signbit(v[1]));
  CHECK(v[2] == 1e-310);
  CHECK(r.get_string() == "rng state");
  CHECK(r.at_end());
  CHECK_THROWS_AS(r.get<double>(), IoError);
}

TEST_CASE("checkpoints with the wrong version, kind, parameters, checksum or length are refused") {
  const std::string good = encode_checkpoint(sample());
  const std::string fp = "{\"S\":8,\"Gamma\":56.5}";
  CHECK_THROWS_WITH_AS(decode_checkpoint(good, "ck", "hydro/1/R", fp),
                       "shaken: checkpoint ck was written by a 'md/3' run, not 'hydro/1/R'", IoError);
  CHECK_THROWS_WITH_AS(decode_checkpoint(good, "ck", "md/3", "{\"S\":50}"),
                       doctest::Contains("written with different parameters"), IoError);
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  CHECK_THROWS_WITH_AS(decode_checkpoint(flipped, "ck", "md/3", fp),
                       "shaken: checkpoint ck has a bad checksum (corrupt or truncated)", IoError);
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, good.size() / 2, good.size() - 1})
    CHECK_THROWS_AS(decode_checkpoint(good.substr(0, cut), "ck", "md/3", fp), IoError);
  // A future version, with a valid checksum, is refused by name.
  std::string v2 = good.substr(0, good.size() - 8);
  v2[8] = 2;
  const std::uint64_t sum = fnv1a64(v2);
  v2.append(reinterpret_cast<const char*>(&sum), 8);
  CHECK_THROWS_WITH_AS(decode_checkpoint(v2, "ck", "md/3", fp),
                       "shaken: checkpoint ck has format version 2; this build reads version 1", IoError);
  CHECK_THROWS_WITH_AS(decode_checkpoint("not a checkpoint at all, really", "ck", "md/3", fp),
                       "shaken: checkpoint ck is not a shaken checkpoint", IoError);
}

TEST_CASE("empty vectors round-trip (no copy from or to a null pointer)") {
  BinaryWriter w;
  w.put(std::vector<double>{});
  w.put(std::vector<std::uint64_t>{});
  BinaryReader r(w.bytes(), "empty");
  CHECK(r.get_vector<double>().empty());
  CHECK(r.get_vector<std::uint64_t>().empty());
  CHECK(r.at_end());
}
