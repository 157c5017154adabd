#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace microdex::server {

/// Bearer-token authentication: the accepted tokens, read from a file (one a line;
/// blank lines and lines starting with '#' are skipped). A call is let in when its
/// `authorization` metadata is exactly "Bearer <token>" for one of them.
class TokenAuth {
 public:
  /// No tokens: every call is let in.
  TokenAuth() = default;
  /// @throws std::invalid_argument when the file cannot be read or holds no token.
  static TokenAuth FromFile(const std::string& path);
  /// Accepts exactly `tokens` (tests).
  explicit TokenAuth(std::vector<std::string> tokens) : tokens_(std::move(tokens)) {}

  bool required() const { return !tokens_.empty(); }
  /// Whether the value of the `authorization` header lets the call in (compared in
  /// time independent of where the first difference is).
  bool Allows(std::string_view authorization) const;

 private:
  std::vector<std::string> tokens_;
};

}  // namespace microdex::server
