#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "server/map_store.h"

struct redisContext;
struct redisReply;

namespace microdex::server {

/// The map store that several server replicas share (docs/architecture.md, shared
/// deployments): a Redis server, entries under "microdex:maps:<map key>" holding the
/// bytes of SerializeMaps, whose checksum is verified on every read (a corrupt value
/// is deleted and recomputed, never served). Keys are content addresses, so replicas
/// and batch shards that compute the same map write the same value. One connection,
/// used under a lock and reopened once after an I/O error. Thread-safe.
class RedisStore final : public MapStore {
 public:
  /// Connects to `address` ("127.0.0.1:6379") and checks it with PING, authenticating
  /// with `password` when it is not empty.
  /// @throws std::invalid_argument for a malformed address; std::runtime_error naming
  /// the address when it cannot connect or Redis refuses.
  explicit RedisStore(const std::string& address, std::string password = "");
  ~RedisStore() override;
  RedisStore(const RedisStore&) = delete;
  RedisStore& operator=(const RedisStore&) = delete;

  LoadResult Load(std::string_view key) const override;
  void Store(std::string_view key, const FullMaps& maps) const override;
  bool Remove(std::string_view key) const override;
  std::vector<Entry> List() const override;
  std::string_view tier() const override { return "shared"; }

  /// The Redis key of the entry of `key` (tests corrupt it on purpose).
  static std::string RedisKey(std::string_view key);

 private:
  struct ReplyDeleter {
    void operator()(redisReply* reply) const;
  };
  using Reply = std::unique_ptr<redisReply, ReplyDeleter>;

  void Connect() const;
  // Runs one command; reconnects and retries once after an I/O error.
  // @throws std::runtime_error on an I/O error or an error reply, naming the command.
  Reply Command(const std::vector<std::string_view>& args) const;

  const std::string address_;
  std::string host_;
  int port_ = 0;
  const std::string password_;
  mutable std::mutex mutex_;
  mutable redisContext* context_ = nullptr;
};

}  // namespace microdex::server
