#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include "shaken/io/csv.hpp"

using namespace shaken::io;

TEST_CASE("CSV round trip is exact, non-finite values become empty (masked) fields") {
  Table t;
  t.add("z", {0.0, 0.25, 1.0 / 3.0});
  t.add("nu", {0.1, std::numeric_limits<double>::quiet_NaN(), 6.02214076e23});
  t.add("T", {std::numeric_limits<double>::infinity(), -1e-300, 5.0});
  const std::string text = to_csv(t);
  CHECK(text.find("nan") == std::string::npos);
  CHECK(text.find("inf") == std::string::npos);
  const Table u = parse_csv(text);
  REQUIRE(u.names == t.names);
  REQUIRE(u.rows() == 3);
  CHECK(u.column("z")[2] == 1.0 / 3.0);  // bit-exact with 17 digits
  CHECK(u.column("nu")[2] == 6.02214076e23);
  CHECK(std::isnan(u.column("nu")[1]));
  CHECK(std::isnan(u.column("T")[0]));
  CHECK(u.column("T")[1] == -1e-300);
}

TEST_CASE("malformed tables are refused with file, line and column") {
  CHECK_THROWS_WITH_AS(parse_csv("", "p.csv"), "shaken: table p.csv is empty (no header line)", IoError);
  CHECK_THROWS_WITH_AS(parse_csv("z,nu\n1,2\n3\n", "p.csv"),
                       "shaken: malformed table p.csv, line 3: 1 fields, expected 2", IoError);
  CHECK_THROWS_WITH_AS(parse_csv("z,nu\n1,2,3\n", "p.csv"),
                       "shaken: malformed table p.csv, line 2: more than 2 fields", IoError);
  CHECK_THROWS_WITH_AS(parse_csv("z,nu\n1,abc\n", "p.csv"),
                       "shaken: malformed table p.csv, line 2: column 'nu': 'abc' is not a finite number",
                       IoError);
  CHECK_THROWS_WITH_AS(parse_csv("z,nu\n1,nan\n", "p.csv"),
                       doctest::Contains("'nan' is not a finite number"), IoError);
  CHECK_THROWS_WITH_AS(parse_csv("z,,nu\n", "p.csv"), doctest::Contains("empty column name"), IoError);
  // Found by fuzzing: a header of carriage returns used to parse as a name that could not
  // be written back.
  CHECK_THROWS_WITH_AS(parse_csv("\r\r", "p.csv"), doctest::Contains("control character"), IoError);
  Table bad;
  bad.add("a\tb", {1.0});
  CHECK_THROWS_AS(to_csv(bad), std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_csv("z\n1\n").column("nu"), "shaken: table has no column 'nu'", IoError);
  CHECK_THROWS_AS(read_csv("/nonexistent/dir/x.csv"), IoError);
  // Comments and blank lines are skipped; CRLF is accepted.
  const Table ok = parse_csv("# comment\n\nz,nu\r\n1,2\r\n\n");
  CHECK(ok.rows() == 1);
  CHECK(ok.column("nu")[0] == 2.0);
}
