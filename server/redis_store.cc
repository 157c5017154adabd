#include "server/redis_store.h"

#include <hiredis/hiredis.h>

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "server/disk_store.h"

namespace microdex::server {
namespace {

constexpr std::string_view kPrefix = "microdex:maps:";
constexpr timeval kConnectTimeout{5, 0};
constexpr timeval kCommandTimeout{120, 0};

std::string_view Text(const redisReply& reply) { return {reply.str, reply.len}; }

}  // namespace

void RedisStore::ReplyDeleter::operator()(redisReply* reply) const { freeReplyObject(reply); }

std::string RedisStore::RedisKey(std::string_view key) {
  if (!IsContentKey(key)) throw std::invalid_argument("bad map key '" + std::string(key) + "'");
  return std::string(kPrefix) + std::string(key);
}

RedisStore::RedisStore(const std::string& address, std::string password)
    : address_(address), password_(std::move(password)) {
  const size_t colon = address.rfind(':');
  const char* port_end = address.data() + address.size();
  if (colon == std::string::npos || colon == 0 ||
      std::from_chars(address.data() + colon + 1, port_end, port_).ptr != port_end || port_ < 1 ||
      port_ > 65535) {
    throw std::invalid_argument("--redis expects HOST:PORT, got '" + address + "'");
  }
  host_ = address.substr(0, colon);
  std::lock_guard lock(mutex_);
  Connect();
  Command({"PING"});
}

RedisStore::~RedisStore() {
  if (context_ != nullptr) redisFree(context_);
}

void RedisStore::Connect() const {
  if (context_ != nullptr) redisFree(context_);
  context_ = redisConnectWithTimeout(host_.c_str(), port_, kConnectTimeout);
  if (context_ == nullptr || context_->err != 0) {
    const std::string why = context_ != nullptr ? context_->errstr : "out of memory";
    if (context_ != nullptr) redisFree(context_);
    context_ = nullptr;
    throw std::runtime_error("cannot connect to Redis at " + address_ + ": " + why);
  }
  redisSetTimeout(context_, kCommandTimeout);
  if (!password_.empty()) {
    const char* argv[] = {"AUTH", password_.data()};
    const size_t lengths[] = {4, password_.size()};
    Reply reply(static_cast<redisReply*>(redisCommandArgv(context_, 2, argv, lengths)));
    if (reply == nullptr || reply->type == REDIS_REPLY_ERROR) {
      throw std::runtime_error("Redis at " + address_ + " refused the password");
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
  for (int attempt = 0;; ++attempt) {
    if (context_ == nullptr) Connect();
    Reply reply(static_cast<redisReply*>(
        redisCommandArgv(context_, static_cast<int>(argv.size()), argv.data(), lengths.data())));
    if (reply == nullptr) {
      const std::string why = context_->errstr;
      redisFree(context_);
      context_ = nullptr;
      if (attempt == 0) continue;
      throw std::runtime_error("Redis at " + address_ + " failed " + std::string(args[0]) + ": " + why);
    }
    if (reply->type == REDIS_REPLY_ERROR) {
      throw std::runtime_error("Redis at " + address_ + " answered " + std::string(args[0]) + " with " +
                               std::string(Text(*reply)));
    }
    return reply;
  }
}

MapStore::LoadResult RedisStore::Load(std::string_view key) const {
  const std::string redis_key = RedisKey(key);
  std::lock_guard lock(mutex_);
  const Reply reply = Command({"GET", redis_key});
  if (reply->type != REDIS_REPLY_STRING) return {};
  LoadResult result = DecodeMapEntry(std::string(Text(*reply)));
  if (result.status == LoadStatus::kCorrupt) Command({"DEL", redis_key});
  return result;
}

void RedisStore::Store(std::string_view key, const FullMaps& maps) const {
  const std::string redis_key = RedisKey(key);
  const std::string bytes = SerializeMaps(maps);
  std::lock_guard lock(mutex_);
  Command({"SET", redis_key, bytes});
}

bool RedisStore::Remove(std::string_view key) const {
  const std::string redis_key = RedisKey(key);
  std::lock_guard lock(mutex_);
  return Command({"DEL", redis_key})->integer > 0;
}

std::vector<MapStore::Entry> RedisStore::List() const {
  const std::string pattern = std::string(kPrefix) + "*";
  std::vector<Entry> entries;
  std::lock_guard lock(mutex_);
  std::string cursor = "0";
  do {
    const Reply reply = Command({"SCAN", cursor, "MATCH", pattern, "COUNT", "1000"});
    if (reply->type != REDIS_REPLY_ARRAY || reply->elements != 2) {
      throw std::runtime_error("Redis at " + address_ + " answered SCAN with an unexpected reply");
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

}  // namespace microdex::server
