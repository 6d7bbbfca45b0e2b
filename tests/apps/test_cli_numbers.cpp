// Unit tier: the numeric checks every app's command line gets (apps/common/cli_options.hpp),
// called directly on a CLI11 parser: NaN and inf refused for FLOAT options (they passed the range
// validators), integers read in decimal and refused past int64 (CLI11 reads base 0 and clamps).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_options.hpp"

namespace {

struct Parsed {
  std::optional<int> rc;
  double x = -1;
  long long n = -1;
  std::uint64_t u = 7;
  std::vector<double> list;
  std::string text;
};

Parsed parse(std::vector<std::string> args) {
  Parsed p;
  CLI::App cli{"test"};
  cli.add_option("--x", p.x)->check(CLI::Range(0.0, 10.0));
  cli.add_option("--n", p.n)->check(CLI::Range(0LL, 1000LL));
  cli.add_option("--u", p.u);
  cli.add_option("--list", p.list)->delimiter(',');
  cli.add_option("--text", p.text);
  args.insert(args.begin(), "test");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  p.rc = sedrock::app::parse_command_line(cli, int(argv.size()), argv.data());
  testing::internal::GetCapturedStdout();
  testing::internal::GetCapturedStderr();
  return p;
}

}  // namespace

TEST(CliNumbers, NanAndInfinityAreRefusedWhereRangesLetThemThrough) {
  EXPECT_FALSE(parse({"--x", "2.5"}).rc);
  EXPECT_DOUBLE_EQ(parse({"--x", "2.5"}).x, 2.5);
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e999"}) {
    const Parsed p = parse({"--x", bad});
    ASSERT_TRUE(p.rc.has_value()) << bad;
    EXPECT_NE(*p.rc, 0) << bad;
  }
  // Each element of a list option.
  EXPECT_FALSE(parse({"--list", "1,2,3"}).rc);
  EXPECT_TRUE(parse({"--list", "1,nan,3"}).rc.has_value());
  // A text option named "nan" is not a number.
  const Parsed t = parse({"--text", "nan"});
  EXPECT_FALSE(t.rc);
  EXPECT_EQ(t.text, "nan");
}

TEST(CliNumbers, IntegersAreDecimalAndNeverClamped) {
  EXPECT_EQ(parse({"--n", "10"}).n, 10);
  // CLI11 alone reads "010" as octal 8; here it is ten.
  EXPECT_EQ(parse({"--n", "010"}).n, 10);
  EXPECT_EQ(parse({"--n", "+7"}).n, 7);
  for (const char* bad : {"0x10", "1e3", "2.5", "99999999999999999999", "-99999999999999999999", "12abc", "", "-"}) {
    const Parsed p = parse({"--n", bad});
    ASSERT_TRUE(p.rc.has_value()) << bad;
    EXPECT_NE(*p.rc, 0) << bad;
  }
  EXPECT_EQ(parse({"--u", "18446744073709551615"}).rc.has_value(), true);  // above int64: refused
  EXPECT_TRUE(parse({"--u", "-5"}).rc.has_value());  // strtoull would wrap it to 2^64 - 5
  EXPECT_EQ(parse({"--u", "5"}).u, 5u);
  EXPECT_TRUE(parse({"--n", "2000"}).rc.has_value());  // the range check still applies
}

TEST(CliNumbers, GivenOrTellsGivenFromDefault) {
  CLI::App cli{"test"};
  double x = -1;
  cli.add_option("--x", x);
  std::vector<std::string> args = {"test", "--x", "-1"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  ASSERT_FALSE(sedrock::app::parse_command_line(cli, 3, argv.data()));
  // -1 given is -1, not "not given" (the sentinel rule `x > 0 ? x : config` would take 5).
  EXPECT_DOUBLE_EQ(sedrock::app::given_or(cli, "--x", x, 5.0), -1.0);
}
