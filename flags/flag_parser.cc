#include "flags/flag_parser.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include <nlohmann/json.hpp>

namespace microdex::flags {
namespace {

// The Levenshtein distance between `a` and `b`.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Whether `text` is well-formed UTF-8 (no stray continuation bytes, no truncated or
// over-long sequences, nothing past U+10FFFF).
bool IsUtf8(std::string_view text) {
  for (size_t i = 0; i < text.size();) {
    const unsigned char lead = static_cast<unsigned char>(text[i]);
    const int extra = lead < 0x80 ? 0 : lead >= 0xC2 && lead <= 0xDF ? 1 : lead >= 0xE0 && lead <= 0xEF ? 2
                                  : lead >= 0xF0 && lead <= 0xF4 ? 3 : -1;
    if (extra < 0 || text.size() - i <= static_cast<size_t>(extra)) return false;
    for (int k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return false;
    }
    i += static_cast<size_t>(extra) + 1;
  }
  return true;
}

// `text`, the value of `--flag`, when it is UTF-8: file and object names end up in the
// JSON and figures, which hold only UTF-8, so a bad one fails now, not after the work.
const std::string& RequireUtf8(const std::string& flag, const std::string& text) {
  if (IsUtf8(text)) return text;
  std::string shown;
  for (const char c : text) {
    const unsigned char byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7F) {
      shown += c;
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      shown += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 0xF];
    }
  }
  throw UsageError("--" + flag + " expects UTF-8 text, got '" + shown + "'");
}

}  // namespace

Rule Positive() {
  return {[](long double value) { return value > 0; }, "must be positive"};
}

Rule NonNegative() {
  return {[](long double value) { return value >= 0; }, "must not be negative"};
}

Rule InRange(long long low, long long high) {
  return {[low, high](long double value) { return value >= low && value <= high; },
          "must be in " + std::to_string(low) + ".." + std::to_string(high)};
}

double ParseNumberFlag(const std::string& flag, const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw UsageError("--" + flag + " expects a number, got '" + text + "'");
  }
  return value;
}

namespace internal {

void ThrowNotAnInteger(const std::string& flag, const std::string& text, const std::string& low,
                       const std::string& high) {
  // Digits (with a '-') that did not fit the type are out of its range.
  const std::size_t digits = text.rfind('-', 0) == 0 ? 1 : 0;
  const bool integer = text.size() > digits && std::all_of(text.begin() + digits, text.end(), [](char c) {
                         return c >= '0' && c <= '9';
                       });
  throw UsageError("--" + flag + " expects an integer" + (integer ? " in " + low + ".." + high : "") +
                   ", got '" + text + "'");
}

}  // namespace internal

void CheckRule(const std::string& flag, const std::string& text, const Rule& rule, long double value) {
  if (rule.holds && !rule.holds(value)) throw UsageError("--" + flag + " " + rule.must + ", got '" + text + "'");
}

void FlagParser::AddString(std::string name, std::string* out, std::string value_name,
                           std::string help) {
  auto set = [out, name](const std::string& value) { *out = RequireUtf8(name, value); };
  flags_.push_back({std::move(name), std::move(value_name), std::move(help), std::move(set)});
}

void FlagParser::AddString(std::string name, std::optional<std::string>* out,
                           std::string value_name, std::string help) {
  auto set = [out, name](const std::string& value) { *out = RequireUtf8(name, value); };
  flags_.push_back({std::move(name), std::move(value_name), std::move(help), std::move(set)});
}

void FlagParser::AddBool(std::string name, bool* out, std::string help) {
  flags_.push_back({std::move(name), "", std::move(help), [out](const std::string&) { *out = true; }});
}

void FlagParser::AddCustom(std::string name, std::string value_name, std::string help,
                           std::function<void(const std::string& value)> set) {
  flags_.push_back({std::move(name), std::move(value_name), std::move(help), std::move(set)});
}

void FlagParser::AddConfigFile(std::string name, std::string help, std::string what,
                               std::function<nlohmann::json(const std::string& path)> read) {
  flags_.push_back({std::move(name), "FILE", std::move(help), nullptr, std::move(read), std::move(what)});
}

void FlagParser::Apply(const Flag& flag, const std::string& value) const {
  if (flag.read_config) {
    ApplyConfig(flag.read_config(value), flag.config_what + " '" + value + "'");
  } else {
    flag.set(value);
  }
}

void FlagParser::ApplyConfig(const nlohmann::json& object, const std::string& source) const {
  if (!object.is_object()) throw UsageError(source + " must be a JSON object");
  for (const auto& [key, value] : object.items()) {
    std::string name = key;
    std::replace(name.begin(), name.end(), '_', '-');
    const Flag* flag = Find(name);
    if (flag == nullptr || flag->read_config) {
      std::string suggestion = flag == nullptr ? Suggest(name) : "";
      std::replace(suggestion.begin(), suggestion.end(), '-', '_');
      throw UsageError("unknown key '" + key + "' in " + source +
                       (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
    }
    const bool boolean = flag->value_name.empty();
    if (boolean ? !value.is_boolean() : !value.is_string() && !value.is_number()) {
      throw UsageError(source + " key '" + key + "' must be " + (boolean ? "true or false" : "a string or number") +
                       ", got " + value.dump());
    }
    if (boolean) {
      if (value.get<bool>()) flag->set("");
    } else {
      try {
        flag->set(value.is_string() ? value.get<std::string>() : value.dump());
      } catch (const UsageError& e) {
        throw UsageError(std::string(e.what()) + " (key '" + key + "' of " + source + ")");
      }
    }
  }
}

const FlagParser::Flag* FlagParser::Find(const std::string& name) const {
  const auto it = std::find_if(flags_.begin(), flags_.end(),
                               [&name](const Flag& flag) { return flag.name == name; });
  return it == flags_.end() ? nullptr : &*it;
}

std::string FlagParser::Suggest(const std::string& name) const {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const Flag& flag : flags_) {
    const std::size_t distance = EditDistance(name, flag.name);
    const std::size_t prefix = static_cast<std::size_t>(
        std::mismatch(name.begin(), name.end(), flag.name.begin(), flag.name.end()).first - name.begin());
    // A typo (two edits) or another ending of the same word (--rotation, --rotate).
    if ((distance <= 2 || prefix >= 4) && distance < best_distance) {
      best = flag.name;
      best_distance = distance;
    }
  }
  return best;
}

std::vector<std::string> FlagParser::Parse(std::span<const std::string> args) const {
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--") {
      positional.insert(positional.end(), args.begin() + i + 1, args.end());
      break;
    }
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
      positional.push_back(arg);
      continue;
    }
    const std::size_t equals = arg.find('=');
    const std::string name = arg.substr(2, equals == std::string::npos ? std::string::npos : equals - 2);
    const Flag* flag = Find(name);
    if (flag == nullptr) {
      const std::string suggestion = Suggest(name);
      throw UsageError("unknown flag --" + name +
                       (suggestion.empty() ? "" : " (did you mean --" + suggestion + "?)"));
    }
    if (flag->value_name.empty()) {
      if (equals != std::string::npos) {
        throw UsageError("flag --" + name + " takes no value, got '" + arg.substr(equals + 1) + "'");
      }
      flag->set("");
    } else if (equals != std::string::npos) {
      Apply(*flag, arg.substr(equals + 1));
    } else if (i + 1 < args.size() && args[i + 1].compare(0, 2, "--") != 0) {
      Apply(*flag, args[++i]);
    } else {
      throw UsageError("flag --" + name + " needs a value (" + flag->value_name + ")");
    }
  }
  return positional;
}

std::string FlagParser::Help() const {
  std::size_t width = 0;
  const auto spelling = [](const Flag& flag) {
    return "--" + flag.name + (flag.value_name.empty() ? "" : " " + flag.value_name);
  };
  for (const Flag& flag : flags_) width = std::max(width, spelling(flag).size());
  std::string out;
  for (const Flag& flag : flags_) {
    const std::string left = spelling(flag);
    out += "  " + left + std::string(width - left.size() + 2, ' ') + flag.help + "\n";
  }
  return out;
}

}  // namespace microdex::flags
