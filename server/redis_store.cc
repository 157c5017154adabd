#include "server/redis_store.h"

#include <hiredis/hiredis.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <iostream>
#include <stdexcept>

#include "server/disk_store.h"

namespace microdex::server {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::string_view kPrefix = "microdex:maps:";

std::string_view Text(const redisReply& reply) { return {reply.str, reply.len}; }

timeval ToTimeval(std::chrono::milliseconds duration) {
  return {static_cast<time_t>(duration.count() / 1000),
          static_cast<suseconds_t>(duration.count() % 1000 * 1000)};
}

}  // namespace

void RedisStore::ReplyDeleter::operator()(redisReply* reply) const { freeReplyObject(reply); }

std::string RedisStore::RedisKey(std::string_view key) {
  if (!IsContentKey(key)) throw std::invalid_argument("bad map key '" + std::string(key) + "'");
  return std::string(kPrefix) + std::string(key);
}

RedisStore::RedisStore(Options options) : options_(std::move(options)) {
  const std::string& address = options_.address;
  const size_t colon = address.rfind(':');
  const char* port_end = address.data() + address.size();
  if (colon == std::string::npos || colon == 0 ||
      std::from_chars(address.data() + colon + 1, port_end, port_).ptr != port_end || port_ < 1 ||
      port_ > 65535) {
    throw std::invalid_argument("--redis expects HOST:PORT, got '" + address + "'");
  }
  host_ = address.substr(0, colon);
  try {
    Command({"PING"});
  } catch (const Unavailable&) {
    // Logged by Fail(); the first call after the retry interval tries again.
  }
}

RedisStore::~RedisStore() { Disconnect(); }

std::unique_lock<std::timed_mutex> RedisStore::Lock() const {
  const auto unavailable = [this] {
    return Unavailable("Redis at " + options_.address + " is unavailable; retrying every " +
                       std::to_string(options_.retry_interval.count()) + " ms");
  };
  std::unique_lock lock(mutex_, std::defer_lock);
  if (down_) {
    // One caller probes Redis when the retry time has come; the others go on without it.
    if (Clock::now().time_since_epoch().count() < retry_at_ || !lock.try_lock()) throw unavailable();
    return lock;
  }
  if (!lock.try_lock_for(options_.timeout)) {
    Fail("a command has waited more than " + std::to_string(options_.timeout.count()) +
         " ms for the connection");
  }
  return lock;
}

void RedisStore::Disconnect() const {
  if (context_ != nullptr) redisFree(context_);
  context_ = nullptr;
}

void RedisStore::Fail(const std::string& why) const {
  retry_at_ = (Clock::now() + options_.retry_interval).time_since_epoch().count();
  const std::string message = "Redis at " + options_.address + " is unavailable: " + why;
  if (!down_.exchange(true)) {
    std::cerr << "microdex-server: " << message
              << "; serving from memory and computing maps until it is back" << std::endl;
  }
  throw Unavailable(message);
}

void RedisStore::Connect() const {
  Disconnect();
  context_ = redisConnectWithTimeout(host_.c_str(), port_, ToTimeval(options_.timeout));
  if (context_ == nullptr || context_->err != 0) {
    const std::string why = context_ != nullptr ? context_->errstr : "out of memory";
    Disconnect();
    Fail("cannot connect: " + why);
  }
  redisSetTimeout(context_, ToTimeval(options_.timeout));
  if (!options_.password.empty()) {
    const char* argv[] = {"AUTH", options_.password.data()};
    const size_t lengths[] = {4, options_.password.size()};
    Reply reply(static_cast<redisReply*>(redisCommandArgv(context_, 2, argv, lengths)));
    if (reply == nullptr) {
      const std::string why = context_->errstr;
      Disconnect();
      Fail("AUTH failed: " + why);
    }
    if (reply->type == REDIS_REPLY_ERROR) {
      Disconnect();
      throw std::runtime_error("Redis at " + options_.address + " refused the password");
    }
  }
}

RedisStore::Reply RedisStore::Command(const std::vector<std::string_view>& args) const {
  std::vector<const char*> argv;
  std::vector<size_t> lengths;
  for (std::string_view arg : args) {
    argv.push_back(arg.data());
    lengths.push_back(arg.size());
  }
  const std::unique_lock lock = Lock();
  for (int attempt = 0;; ++attempt) {
    const bool reused = context_ != nullptr;
    if (!reused) Connect();
    Reply reply(static_cast<redisReply*>(
        redisCommandArgv(context_, static_cast<int>(argv.size()), argv.data(), lengths.data())));
    if (reply == nullptr) {
      const bool timed_out = context_->err == REDIS_ERR_IO && (errno == EAGAIN || errno == EWOULDBLOCK);
      const std::string why = timed_out ? "no answer within " + std::to_string(options_.timeout.count()) + " ms"
                                         : std::string(context_->errstr);
      Disconnect();
      // A connection kept from before may have been closed by a restarted Redis.
      if (attempt == 0 && reused && !timed_out) continue;
      Fail(std::string(args[0]) + " failed: " + why);
    }
    if (down_.exchange(false)) {
      std::cerr << "microdex-server: Redis at " << options_.address << " is back" << std::endl;
    }
    if (reply->type == REDIS_REPLY_ERROR) {
      throw std::runtime_error("Redis at " + options_.address + " answered " + std::string(args[0]) +
                               " with " + std::string(Text(*reply)));
    }
    return reply;
  }
}

MapStore::LoadResult RedisStore::Load(std::string_view key) const {
  const std::string redis_key = RedisKey(key);
  const Reply reply = Command({"GET", redis_key});
  if (reply->type != REDIS_REPLY_STRING) return {};
  LoadResult result = DecodeMapEntry(key, Text(*reply));
  if (result.status != LoadStatus::kLoaded) Command({"DEL", redis_key});
  return result;
}

void RedisStore::Store(std::string_view key, const FullMaps& maps) const {
  Command({"SET", RedisKey(key), EncodeMapEntry(key, maps)});
}

bool RedisStore::Remove(std::string_view key) const {
  return Command({"DEL", RedisKey(key)})->integer > 0;
}

std::vector<MapStore::Entry> RedisStore::List() const {
  const std::string pattern = std::string(kPrefix) + "*";
  std::vector<Entry> entries;
  std::string cursor = "0";
  do {
    const Reply reply = Command({"SCAN", cursor, "MATCH", pattern, "COUNT", "1000"});
    if (reply->type != REDIS_REPLY_ARRAY || reply->elements != 2) {
      throw std::runtime_error("Redis at " + options_.address + " answered SCAN with an unexpected reply");
    }
    cursor = std::string(Text(*reply->element[0]));
    const redisReply& keys = *reply->element[1];
    for (size_t i = 0; i < keys.elements; ++i) {
      const std::string redis_key(Text(*keys.element[i]));
      const std::string key = redis_key.substr(kPrefix.size());
      if (!IsContentKey(key)) continue;
      const Reply length = Command({"STRLEN", redis_key});
      if (length->integer > 0) entries.push_back({key, static_cast<std::uint64_t>(length->integer)});
    }
  } while (cursor != "0");
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.key < b.key; });
  return entries;
}

void RedisStore::HashSet(std::string_view hash, std::string_view field, std::string_view value) const {
  Command({"HSET", hash, field, value});
}

std::optional<std::string> RedisStore::HashGet(std::string_view hash, std::string_view field) const {
  const Reply reply = Command({"HGET", hash, field});
  if (reply->type != REDIS_REPLY_STRING) return std::nullopt;
  return std::string(Text(*reply));
}

std::vector<std::pair<std::string, std::string>> RedisStore::HashGetAll(std::string_view hash) const {
  const Reply reply = Command({"HGETALL", hash});
  std::vector<std::pair<std::string, std::string>> fields;
  if (reply->type != REDIS_REPLY_ARRAY) return fields;
  for (size_t i = 0; i + 1 < reply->elements; i += 2) {
    fields.emplace_back(Text(*reply->element[i]), Text(*reply->element[i + 1]));
  }
  return fields;
}

void RedisStore::HashDelete(std::string_view hash, std::string_view field) const {
  Command({"HDEL", hash, field});
}

}  // namespace microdex::server
