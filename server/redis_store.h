#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "server/map_store.h"

struct redisContext;
struct redisReply;

namespace microdex::server {

/// The map store that several server replicas share (docs/architecture.md, shared
/// deployments): a Redis server, entries under "microdex:maps:<map key>" holding
/// EncodeMapEntry's bytes, whose key and checksum are verified on every read (a bad
/// value is deleted and recomputed, never served). Keys are content addresses, so
/// replicas and batch shards that compute the same map write the same value.
///
/// Redis may be down, die or stall at any time without taking the server with it:
/// every command is bounded by `timeout`, and after a failure the store reports itself
/// unavailable (one log line) and fails every call at once, without touching the
/// network, for `retry_interval`; the first call after that reconnects, and a success
/// logs the recovery. One connection, used under a lock that a caller waits for at
/// most `timeout`. Thread-safe.
class RedisStore final : public MapStore {
 public:
  struct Options {
    std::string address;   ///< "127.0.0.1:6379"
    std::string password;  ///< AUTH password; empty: none
    std::chrono::milliseconds timeout{2000};
    std::chrono::milliseconds retry_interval{1000};
  };

  /// Connects to `options.address` and checks it with PING; when Redis cannot be
  /// reached the store starts unavailable (and logs why) rather than failing.
  /// @throws std::invalid_argument for a malformed address; std::runtime_error when
  /// Redis answers but refuses the password.
  explicit RedisStore(Options options);
  ~RedisStore() override;
  RedisStore(const RedisStore&) = delete;
  RedisStore& operator=(const RedisStore&) = delete;

  /// @throws Unavailable while Redis cannot be reached.
  LoadResult Load(std::string_view key) const override;
  void Store(std::string_view key, const FullMaps& maps) const override;
  bool Remove(std::string_view key) const override;
  std::vector<Entry> List() const override;
  MapSource tier() const override { return MapSource::kShared; }
  bool available() const override { return !down_.load(); }

  /// The Redis key of the entry of `key` (tests corrupt it on purpose).
  static std::string RedisKey(std::string_view key);

  // Hash commands on the same connection, for what the replicas share besides maps
  // (the jobs: SharedJobs). Each throws like the map calls: Unavailable while Redis
  // cannot be reached, std::runtime_error on an error reply.

  /// HSET `hash` `field` `value`.
  void HashSet(std::string_view hash, std::string_view field, std::string_view value) const;
  /// HGET `hash` `field`; nothing when absent.
  std::optional<std::string> HashGet(std::string_view hash, std::string_view field) const;
  /// HGETALL `hash`: every (field, value).
  std::vector<std::pair<std::string, std::string>> HashGetAll(std::string_view hash) const;
  /// HDEL `hash` `field`.
  void HashDelete(std::string_view hash, std::string_view field) const;

 private:
  struct ReplyDeleter {
    void operator()(redisReply* reply) const;
  };
  using Reply = std::unique_ptr<redisReply, ReplyDeleter>;

  // The lock on the connection, or Unavailable when Redis is known to be down
  // (and its retry time has not come) or another caller has held it for `timeout`.
  std::unique_lock<std::timed_mutex> Lock() const;
  // Opens the connection (and authenticates). Requires the lock.
  // @throws Unavailable when Redis cannot be reached.
  void Connect() const;
  // Runs one command under the lock; reconnects and retries once when the connection
  // was closed (a restarted Redis), not after a timeout.
  // @throws Unavailable on an I/O error or timeout; std::runtime_error on an
  // error reply, naming the command.
  Reply Command(const std::vector<std::string_view>& args) const;
  // Records a failure: closes the connection, logs when the store was up, and fails
  // calls at once until `retry_interval` has passed.
  [[noreturn]] void Fail(const std::string& why) const;
  // Closes the connection. Requires the lock.
  void Disconnect() const;

  const Options options_;
  std::string host_;
  int port_ = 0;
  mutable std::timed_mutex mutex_;
  mutable redisContext* context_ = nullptr;
  mutable std::atomic<bool> down_{false};
  mutable std::atomic<std::chrono::steady_clock::rep> retry_at_{0};  // steady clock ticks
};

}  // namespace microdex::server
