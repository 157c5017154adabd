#include "client/cli_options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

namespace microdex::cli {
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

int ParseIntFlag(const std::string& flag, const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw UsageError("--" + flag + " expects an integer, got '" + text + "'");
  }
  return value;
}

double ParseDoubleFlag(const std::string& flag, const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw UsageError("--" + flag + " expects a number, got '" + text + "'");
  }
  return value;
}

void FlagParser::AddString(std::string name, std::string* out, std::string value_name,
                           std::string help) {
  flags_.push_back({name, std::move(value_name), std::move(help),
                    [out, name](const std::string& value) { *out = RequireUtf8(name, value); }});
}

void FlagParser::AddString(std::string name, std::optional<std::string>* out,
                           std::string value_name, std::string help) {
  flags_.push_back({name, std::move(value_name), std::move(help),
                    [out, name](const std::string& value) { *out = RequireUtf8(name, value); }});
}

void FlagParser::AddInt(std::string name, std::optional<int>* out, std::string value_name,
                        std::string help) {
  flags_.push_back({name, std::move(value_name), std::move(help),
                    [out, name](const std::string& value) { *out = ParseIntFlag(name, value); }});
}

void FlagParser::AddDouble(std::string name, std::optional<double>* out, std::string value_name,
                           std::string help) {
  flags_.push_back({name, std::move(value_name), std::move(help), [out, name](const std::string& value) {
                      *out = ParseDoubleFlag(name, value);
                    }});
}

void FlagParser::AddBool(std::string name, bool* out, std::string help) {
  flags_.push_back({std::move(name), "", std::move(help), [out](const std::string&) { *out = true; }});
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
      flag->set(arg.substr(equals + 1));
    } else if (i + 1 < args.size() && args[i + 1].compare(0, 2, "--") != 0) {
      flag->set(args[++i]);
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

}  // namespace microdex::cli
