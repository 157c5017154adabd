#include "planner/search/start_spec.h"

#include <charconv>
#include <stdexcept>
#include <string>

namespace microdex {
namespace {

// A non-negative decimal integer spanning all of `text`.
template <typename Int>
bool ParseWhole(std::string_view text, Int& out) {
  if (text.empty() || text.front() == '-' || text.front() == '+') return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return error == std::errc() && end == text.data() + text.size();
}

std::string Quoted(std::string_view text) { return "\"" + std::string(text) + "\""; }

}  // namespace

StartSpec ParseStartSpec(std::string_view text) {
  StartSpec spec;
  if (text == "best") return spec;
  if (text == "random" || text.starts_with("random:")) {
    spec.mode = StartMode::kRandom;
    if (text.size() > 6 && !ParseWhole(text.substr(7), spec.seed)) {
      throw std::invalid_argument("start seed must be a non-negative integer, got " +
                                  Quoted(text.substr(7)));
    }
    return spec;
  }
  spec.mode = StartMode::kExplicit;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string_view entry = text.substr(begin, comma - begin);
    const std::size_t colon = entry.find(':');
    StartContact contact;
    if (colon == std::string_view::npos || !ParseWhole(entry.substr(0, colon), contact.finger) ||
        !ParseWhole(entry.substr(colon + 1), contact.sample)) {
      throw std::invalid_argument("start entry must be finger:sample (e.g. 0:123), got " +
                                  Quoted(entry) + " in " + Quoted(text));
    }
    for (const StartContact& seen : spec.contacts) {
      if (seen.finger == contact.finger) {
        throw std::invalid_argument("start names finger " + std::to_string(contact.finger) +
                                    " twice in " + Quoted(text));
      }
    }
    spec.contacts.push_back(contact);
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return spec;
}

}  // namespace microdex
