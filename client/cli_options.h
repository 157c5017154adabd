#pragma once

#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace microdex::cli {

/// A command-line usage error: an unknown flag, a missing or malformed value. The
/// message names the flag and the value. Derives from std::invalid_argument, so that
/// the client reports every bad input the same way (exit status 2).
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A small reusable flag parser. Flags are `--name value` or `--name=value`; boolean
/// flags are `--name` alone; `--` ends the flags; other arguments are positional.
/// Each flag writes its value into a variable that the caller owns; an optional
/// variable stays empty unless the flag is given. The last occurrence of a flag wins.
class FlagParser {
 public:
  void AddString(std::string name, std::string* out, std::string value_name, std::string help);
  void AddString(std::string name, std::optional<std::string>* out, std::string value_name,
                 std::string help);
  void AddInt(std::string name, std::optional<int>* out, std::string value_name, std::string help);
  void AddDouble(std::string name, std::optional<double>* out, std::string value_name,
                 std::string help);
  void AddBool(std::string name, bool* out, std::string help);

  /// Parses `args` (the arguments after the command name) and returns the positional
  /// ones.
  /// @throws UsageError naming an unknown flag (with the nearest known one, "did you
  /// mean --rotate?"), a flag without its value, a boolean
  /// flag given a value, or a value that is not a number (or not an integer, or not
  /// finite) for a numeric flag.
  std::vector<std::string> Parse(std::span<const std::string> args) const;

  /// One line per flag, "  --name VALUE  help", in the order the flags were added.
  std::string Help() const;

 private:
  struct Flag {
    std::string name;
    std::string value_name;  // empty for a boolean flag
    std::string help;
    std::function<void(const std::string& value)> set;
  };
  const Flag* Find(const std::string& name) const;
  // The known flag nearest to the unknown `name`, or "" when none is near.
  std::string Suggest(const std::string& name) const;

  std::vector<Flag> flags_;
};

/// `text` as an integer. @throws UsageError "--<flag> expects an integer, got '<text>'".
int ParseIntFlag(const std::string& flag, const std::string& text);
/// `text` as a finite number. @throws UsageError "--<flag> expects a number, got '<text>'".
double ParseDoubleFlag(const std::string& flag, const std::string& text);

}  // namespace microdex::cli
