#pragma once

#include <charconv>
#include <concepts>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

// The one flag parser of every microdex program (the CLI, microdex-server,
// microdex-device, microdex-dashboard): one rule for numbers, one error style, one
// help layout, and config files read through the same flag definitions.
namespace microdex::flags {

/// A command-line usage error: an unknown flag or key, a missing or malformed value, a
/// value that breaks its flag's rule. The message names the flag and the value.
/// Derives from std::invalid_argument, so that every program reports bad input the
/// same way (exit status 2).
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A condition that a numeric flag's value must meet, with its words in the error:
/// "--NAME <must>, got 'TEXT'". The value is given as a long double, which holds every
/// 64-bit integer and every double exactly.
struct Rule {
  std::function<bool(long double)> holds;  ///< empty: every value passes
  std::string must;                        ///< "must be positive"
};
/// Values > 0.
Rule Positive();
/// Values >= 0.
Rule NonNegative();
/// Values in [low, high], "must be in LOW..HIGH".
Rule InRange(long long low, long long high);

/// Checks `value`, parsed from `text`, the value of `--flag`, against `rule`.
/// @throws UsageError "--<flag> <rule.must>, got '<text>'".
void CheckRule(const std::string& flag, const std::string& text, const Rule& rule, long double value);

/// `text`, the value of `--flag`, as a finite number: all of it must parse as a
/// decimal number (std::from_chars: no leading space, '+' or hex).
/// @throws UsageError "--<flag> expects a number, got '<text>'".
double ParseNumberFlag(const std::string& flag, const std::string& text);

namespace internal {
/// The number type that a flag's variable holds: T, or U of std::optional<U>.
template <typename T>
struct NumberOf {
  using type = T;
};
template <typename T>
struct NumberOf<std::optional<T>> {
  using type = T;
};

[[noreturn]] void ThrowNotAnInteger(const std::string& flag, const std::string& text, const std::string& low,
                                    const std::string& high);
}  // namespace internal

/// `text`, the value of `--flag`, as an integer of type T: decimal digits with an
/// optional '-' and nothing else (no fraction, exponent, space or '+').
/// @throws UsageError "--<flag> expects an integer, got '<text>'", or "--<flag> expects
/// an integer in MIN..MAX, got '<text>'" for one outside T's range.
template <std::integral T>
T ParseIntegerFlag(const std::string& flag, const std::string& text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (!text.empty() && ec == std::errc() && ptr == end) return value;
  internal::ThrowNotAnInteger(flag, text, std::to_string(std::numeric_limits<T>::min()),
                              std::to_string(std::numeric_limits<T>::max()));
}

/// A small reusable flag parser. Flags are `--name value` or `--name=value`; boolean
/// flags are `--name` alone; `--` ends the flags; other arguments are positional.
/// A value that starts with "--" must be given as `--name=value` (so that a flag
/// missing its value is an error, not a value). Each flag writes its value into a
/// variable that the caller owns; an optional variable stays empty unless the flag is
/// given. Flags are applied in order, so the last occurrence of a flag wins.
class FlagParser {
 public:
  /// A text flag; the value must be UTF-8 (names end up in JSON and figures).
  void AddString(std::string name, std::string* out, std::string value_name, std::string help);
  void AddString(std::string name, std::optional<std::string>* out, std::string value_name,
                 std::string help);

  /// An integer flag of any integral type (int, std::int64_t, std::uint64_t...), or an
  /// optional one; the value must fit the type and meet `rule`.
  template <typename T>
    requires std::integral<typename internal::NumberOf<T>::type>
  void AddInt(std::string name, T* out, std::string value_name, std::string help, Rule rule = {}) {
    using Integer = typename internal::NumberOf<T>::type;
    AddNumber<Integer>(std::move(name), out, std::move(value_name), std::move(help), std::move(rule),
                       &ParseIntegerFlag<Integer>);
  }

  /// A number flag (double or std::optional<double>); the value must be finite and
  /// meet `rule`.
  template <typename T>
    requires std::same_as<T, double> || std::same_as<T, std::optional<double>>
  void AddDouble(std::string name, T* out, std::string value_name, std::string help, Rule rule = {}) {
    AddNumber<double>(std::move(name), out, std::move(value_name), std::move(help), std::move(rule),
                      &ParseNumberFlag);
  }

  /// A flag without a value that sets `*out` to true.
  void AddBool(std::string name, bool* out, std::string help);

  /// A flag whose value `set` interprets, throwing a UsageError that names the value
  /// when it is bad. An empty `value_name` makes it a flag without a value (`set`
  /// gets "").
  void AddCustom(std::string name, std::string value_name, std::string help,
                 std::function<void(const std::string& value)> set);

  /// `--name FILE`: a config file whose keys are the other flags' names (dashes as
  /// underscores), applied where the flag stands, so that later flags win over it.
  /// `read` returns the file's JSON object (or throws naming the file); its values are
  /// strings or numbers (a boolean flag: true or false) and mean what the flag's
  /// value means. Errors name the file as "<what> 'FILE'" ("server config 'FILE'").
  void AddConfigFile(std::string name, std::string help, std::string what,
                     std::function<nlohmann::json(const std::string& path)> read);

  /// Parses `args` (the arguments after the program or command name) and returns the
  /// positional ones.
  /// @throws UsageError naming an unknown flag (with the nearest known one, "did you
  /// mean --rotate?"), a flag without its value, a boolean flag given a value, or a
  /// bad value.
  std::vector<std::string> Parse(std::span<const std::string> args) const;

  /// One line per flag, "  --name VALUE  help", aligned, in the order the flags were
  /// added.
  std::string Help() const;

 private:
  struct Flag {
    std::string name;
    std::string value_name;  // empty for a boolean flag
    std::string help;
    std::function<void(const std::string& value)> set;
    // A config-file flag (AddConfigFile): reads the file, whose keys Parse then applies.
    std::function<nlohmann::json(const std::string& path)> read_config = nullptr;
    std::string config_what = "";
  };

  // Adds a flag that parses its value with `parse`, checks `rule` and stores it.
  template <typename Number, typename Out>
  void AddNumber(std::string name, Out* out, std::string value_name, std::string help, Rule rule,
                 Number (*parse)(const std::string&, const std::string&)) {
    flags_.push_back({name, std::move(value_name), std::move(help),
                      [=, rule = std::move(rule)](const std::string& text) {
                        const Number value = parse(name, text);
                        CheckRule(name, text, rule, static_cast<long double>(value));
                        *out = value;
                      }});
  }

  // Gives `flag` its `value`; a config flag's file is read and its keys applied.
  void Apply(const Flag& flag, const std::string& value) const;
  // Sets the flags named by the keys of `object`, read from `source` ("server config 'FILE'").
  void ApplyConfig(const nlohmann::json& object, const std::string& source) const;
  const Flag* Find(const std::string& name) const;
  // The known flag nearest to the unknown `name`, or "" when none is near.
  std::string Suggest(const std::string& name) const;

  std::vector<Flag> flags_;
};

}  // namespace microdex::flags
