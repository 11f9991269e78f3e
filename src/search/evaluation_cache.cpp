#include "search/evaluation_cache.h"

#include <cstring>

namespace tumbledock::search {
namespace {

using nlohmann::json;

constexpr char kHex[] = "0123456789abcdef";

std::string Hex(const std::vector<std::uint8_t>& bytes) {
  std::string s;
  s.reserve(2 * bytes.size());
  for (std::uint8_t b : bytes) {
    s += kHex[b >> 4];
    s += kHex[b & 15];
  }
  return s;
}

int Nibble(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::optional<std::vector<std::uint8_t>> Unhex(const std::string& s) {
  if (s.size() % 2 != 0) return std::nullopt;
  std::vector<std::uint8_t> bytes(s.size() / 2);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const int hi = Nibble(s[2 * i]), lo = Nibble(s[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return bytes;
}

}  // namespace

std::string EvaluationCache::Key(const std::string& identity, const std::vector<double>& x) {
  std::string key = identity;
  for (double v : x) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    key += ' ';
    for (int shift = 60; shift >= 0; shift -= 4) key += kHex[(bits >> shift) & 15];
  }
  return key;
}

bool EvaluationCache::Load(const std::string& line) {
  try {
    const json j = json::parse(line);
    const std::optional<std::vector<std::uint8_t>> bytes = Unhex(j.at("answer").get<std::string>());
    if (!bytes) return false;
    const json a = json::from_cbor(*bytes);
    CachedAnswer answer{a.at("value").get<double>(), a.at("failed").get<bool>(),
                        a.at("stop").get<bool>(), a.at("detail")};
    const std::lock_guard<std::mutex> lock(mutex_);
    answers_.emplace(j.at("key").get<std::string>(), std::move(answer));
    return true;
  } catch (const json::exception&) {
    return false;
  }
}

std::optional<CachedAnswer> EvaluationCache::Find(const std::string& key) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = answers_.find(key);
  if (it == answers_.end()) return std::nullopt;
  ++hits_;
  return it->second;
}

void EvaluationCache::Record(const std::string& key, const CachedAnswer& answer) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!answers_.emplace(key, answer).second || !sink_) return;
  const json a = {{"value", answer.value}, {"failed", answer.failed}, {"stop", answer.stop},
                  {"detail", answer.detail}};
  sink_(json{{"key", key}, {"answer", Hex(json::to_cbor(a))}}.dump());
}

long EvaluationCache::Size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<long>(answers_.size());
}

long EvaluationCache::Hits() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

}  // namespace tumbledock::search
