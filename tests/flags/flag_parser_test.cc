// The shared flag parser (flags/flag_parser.h) directly: numbers, 64-bit limits,
// rules, suggestions and config files. The programs' own tests check their flags.
#include "flags/flag_parser.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace microdex::flags {
namespace {

// The message of the UsageError that `call` throws, or "".
template <typename Call>
std::string ErrorOf(Call call) {
  try {
    call();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

// The message of the UsageError that parsing `args` with `parser` throws, or "".
std::string ParseError(const FlagParser& parser, std::vector<std::string> args) {
  return ErrorOf([&] { parser.Parse(args); });
}

TEST(FlagParserTest, ParsesWholeFiniteNumbers) {
  EXPECT_DOUBLE_EQ(ParseNumberFlag("rate-hz", "200"), 200.0);
  EXPECT_DOUBLE_EQ(ParseNumberFlag("rate-hz", "-2.5e-3"), -2.5e-3);
  EXPECT_DOUBLE_EQ(ParseNumberFlag("rate-hz", ".5"), 0.5);
  EXPECT_EQ(ParseIntegerFlag<int>("domain", "42"), 42);
  EXPECT_EQ(ParseIntegerFlag<int>("domain", "-7"), -7);
}

// One rule for every program: all of the text is the number, written in decimal.
TEST(FlagParserTest, RefusesNumbersNamingTheFlagAndTheText) {
  for (const std::string text : {"", "12x", "x", "nan", "inf", "-inf", "1 ", " 1", "+1", "0x10", "1e400"}) {
    EXPECT_EQ(ErrorOf([&] { ParseNumberFlag("rate-hz", text); }), "--rate-hz expects a number, got '" + text + "'");
  }
}

// The bug of issue 14: the server took `--workers 1e3`, the CLI refused `--threads 1e3`.
TEST(FlagParserTest, IntegersAreDigitsOnly) {
  for (const std::string text : {"1e3", "1.5", "1.0", "", " 5", "+5", "0x10", "5 ", "two"}) {
    EXPECT_EQ(ErrorOf([&] { ParseIntegerFlag<int>("workers", text); }),
              "--workers expects an integer, got '" + text + "'");
  }
}

TEST(FlagParserTest, UnsignedSixtyFourBitLimits) {
  EXPECT_EQ(ParseIntegerFlag<std::uint64_t>("seed", "18446744073709551615"), UINT64_MAX);
  EXPECT_EQ(ParseIntegerFlag<std::uint64_t>("seed", "0"), 0u);
  const std::string range = "--seed expects an integer in 0..18446744073709551615, got '";
  for (const std::string text : {"18446744073709551616", "-1", "-0"}) {
    EXPECT_EQ(ErrorOf([&] { ParseIntegerFlag<std::uint64_t>("seed", text); }), range + text + "'");
  }
  EXPECT_EQ(ParseIntegerFlag<std::int64_t>("n", "-9223372036854775808"), INT64_MIN);
  EXPECT_EQ(ErrorOf([] { ParseIntegerFlag<int>("workers", "2147483648"); }),
            "--workers expects an integer in -2147483648..2147483647, got '2147483648'");
}

TEST(FlagParserTest, SixtyFourBitFlagKeepsEveryDigit) {
  FlagParser parser;
  std::uint64_t expansions = 0;
  std::optional<std::uint64_t> seed;
  parser.AddInt("max-expansions", &expansions, "N", "most expansions", Positive());
  parser.AddInt("seed", &seed, "N", "seed");
  parser.Parse(std::vector<std::string>{"--max-expansions", "18446744073709551615", "--seed=9007199254740993"});
  EXPECT_EQ(expansions, UINT64_MAX);
  EXPECT_EQ(seed, 9007199254740993u);  // 2^53 + 1: a double would lose the 1
}

TEST(FlagParserTest, RulesNameTheValue) {
  FlagParser parser;
  int workers = 0, mb = 16;
  double rate = 1;
  parser.AddInt("workers", &workers, "N", "workers", NonNegative());
  parser.AddInt("max-message-mb", &mb, "N", "MiB", InRange(1, 1024));
  parser.AddDouble("rate-hz", &rate, "X", "rate", Positive());
  EXPECT_EQ(ParseError(parser, {"--workers", "-1"}), "--workers must not be negative, got '-1'");
  EXPECT_EQ(ParseError(parser, {"--max-message-mb=0"}), "--max-message-mb must be in 1..1024, got '0'");
  EXPECT_EQ(ParseError(parser, {"--max-message-mb", "1025"}), "--max-message-mb must be in 1..1024, got '1025'");
  EXPECT_EQ(ParseError(parser, {"--rate-hz", "0"}), "--rate-hz must be positive, got '0'");
  EXPECT_EQ(ParseError(parser, {"--rate-hz", "-0"}), "--rate-hz must be positive, got '-0'");
  EXPECT_EQ(ParseError(parser, {"--workers", "0", "--max-message-mb", "1024", "--rate-hz", "1e-9"}), "");
  EXPECT_EQ(workers, 0);
  EXPECT_EQ(mb, 1024);
  EXPECT_DOUBLE_EQ(rate, 1e-9);
}

TEST(FlagParserTest, SuggestsTheNearestFlag) {
  FlagParser parser;
  std::optional<double> rotate;
  std::optional<int> threads;
  parser.AddDouble("rotate", &rotate, "DEG", "rotation");
  parser.AddInt("threads", &threads, "N", "threads");
  EXPECT_EQ(ParseError(parser, {"--rotation", "90"}), "unknown flag --rotation (did you mean --rotate?)");
  EXPECT_EQ(ParseError(parser, {"--thread=2"}), "unknown flag --thread (did you mean --threads?)");
  EXPECT_EQ(ParseError(parser, {"--colour", "red"}), "unknown flag --colour");
}

TEST(FlagParserTest, ValuesAndPositionals) {
  FlagParser parser;
  std::string out;
  bool json = false;
  std::optional<int> sample;
  parser.AddString("out", &out, "DIR", "where");
  parser.AddBool("json", &json, "JSON");
  parser.AddInt("sample", &sample, "I", "sample");
  EXPECT_EQ(ParseError(parser, {"--out"}), "flag --out needs a value (DIR)");
  EXPECT_EQ(ParseError(parser, {"--out", "--json"}), "flag --out needs a value (DIR)");
  EXPECT_EQ(ParseError(parser, {"--json=yes"}), "flag --json takes no value, got 'yes'");
  EXPECT_EQ(ParseError(parser, {"--out", "\xff"}), "--out expects UTF-8 text, got '\\xff'");
  const std::vector<std::string> positional =
      parser.Parse(std::vector<std::string>{"a", "--sample", "-1", "--out=--odd", "--json", "--", "--b"});
  EXPECT_EQ(positional, (std::vector<std::string>{"a", "--b"}));
  EXPECT_EQ(sample, -1);
  EXPECT_EQ(out, "--odd");
  EXPECT_TRUE(json);
}

TEST(FlagParserTest, HelpAlignsOneLinePerFlag) {
  FlagParser parser;
  std::string listen;
  bool help = false;
  parser.AddString("listen", &listen, "HOST:PORT", "gRPC address");
  parser.AddBool("help", &help, "print this help");
  EXPECT_EQ(parser.Help(),
            "  --listen HOST:PORT  gRPC address\n"
            "  --help              print this help\n");
}

// A config file goes through the same definitions as the flags: the same numbers,
// rules and suggestions, applied where --config stands.
class ConfigFileTest : public ::testing::Test {
 protected:
  ConfigFileTest() {
    parser_.AddConfigFile("config", "JSON of the flags", "test config", [this](const std::string& path) {
      return nlohmann::json::parse(files_.at(path));
    });
    parser_.AddInt("workers", &workers_, "N", "workers", NonNegative());
    parser_.AddInt("max-expansions", &expansions_, "N", "expansions", Positive());
    parser_.AddString("cache-dir", &cache_dir_, "DIR", "cache");
    parser_.AddBool("verbose", &verbose_, "verbose");
  }

  std::map<std::string, std::string> files_;
  FlagParser parser_;
  int workers_ = 0;
  std::uint64_t expansions_ = 1;
  std::string cache_dir_;
  bool verbose_ = false;
};

TEST_F(ConfigFileTest, KeysAreFlagsAndLaterFlagsWin) {
  files_["a.json"] = R"({"workers": 3, "max_expansions": 18446744073709551615, "cache_dir": "/c", "verbose": true})";
  parser_.Parse(std::vector<std::string>{"--workers", "9", "--config", "a.json", "--cache-dir=/d"});
  EXPECT_EQ(workers_, 3);  // the file came after --workers 9
  EXPECT_EQ(expansions_, UINT64_MAX);
  EXPECT_EQ(cache_dir_, "/d");
  EXPECT_TRUE(verbose_);
}

TEST_F(ConfigFileTest, BadKeysAndValuesNameTheFile) {
  files_["typo.json"] = R"({"worker": 3})";
  EXPECT_EQ(ParseError(parser_, {"--config", "typo.json"}),
            "unknown key 'worker' in test config 'typo.json' (did you mean 'workers'?)");
  files_["nested.json"] = R"({"config": "typo.json"})";
  EXPECT_EQ(ParseError(parser_, {"--config", "nested.json"}), "unknown key 'config' in test config 'nested.json'");
  files_["float.json"] = R"({"workers": 1e3})";
  EXPECT_EQ(ParseError(parser_, {"--config", "float.json"}),
            "--workers expects an integer, got '1000.0' (key 'workers' of test config 'float.json')");
  files_["negative.json"] = R"({"workers": -2})";
  EXPECT_EQ(ParseError(parser_, {"--config", "negative.json"}),
            "--workers must not be negative, got '-2' (key 'workers' of test config 'negative.json')");
  files_["list.json"] = R"({"workers": [1]})";
  EXPECT_EQ(ParseError(parser_, {"--config", "list.json"}),
            "test config 'list.json' key 'workers' must be a string or number, got [1]");
  files_["flag.json"] = R"({"verbose": "yes"})";
  EXPECT_EQ(ParseError(parser_, {"--config", "flag.json"}),
            "test config 'flag.json' key 'verbose' must be true or false, got \"yes\"");
  files_["array.json"] = R"([1])";
  EXPECT_EQ(ParseError(parser_, {"--config", "array.json"}), "test config 'array.json' must be a JSON object");
}

}  // namespace
}  // namespace microdex::flags
