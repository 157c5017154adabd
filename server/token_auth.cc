#include "server/token_auth.h"

#include <sstream>
#include <stdexcept>

#include <openssl/crypto.h>

#include "planner/base/file_io.h"

namespace microdex::server {

TokenAuth TokenAuth::FromFile(const std::string& path) {
  std::istringstream file(ReadFile(path, "tokens file"));
  std::vector<std::string> tokens;
  std::string line;
  while (std::getline(file, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) {
      line.pop_back();
    }
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    tokens.push_back(line.substr(first));
  }
  if (tokens.empty()) throw std::invalid_argument("tokens file '" + path + "' holds no token");
  return TokenAuth(std::move(tokens));
}

bool TokenAuth::Allows(std::string_view authorization) const {
  if (tokens_.empty()) return true;
  constexpr std::string_view kScheme = "Bearer ";
  if (authorization.substr(0, kScheme.size()) != kScheme) return false;
  const std::string_view given = authorization.substr(kScheme.size());
  bool allowed = false;
  for (const std::string& token : tokens_) {
    if (token.size() == given.size() &&
        CRYPTO_memcmp(token.data(), given.data(), token.size()) == 0) {
      allowed = true;
    }
  }
  return allowed;
}

}  // namespace microdex::server
