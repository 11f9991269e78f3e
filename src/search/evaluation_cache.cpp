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

// nlohmann's CBOR reader recurses once per nested array, map or tag, so a deep enough answer
// (20 000 bytes 0x81 "[[[..." under ASan) overflows the stack: shown through
// fuzz/journal_reader_fuzz.cpp, fuzz/regressions/journal/restart-deep-cbor.jsonl. An answer is a
// flat map with a small detail object, so a line nested deeper than this is not one of ours.
constexpr std::size_t kMaxAnswerDepth = 256;

// Whether the CBOR items in `b` nest at most `max_depth` containers deep, without recursion.
// Malformed or truncated input counts as within: from_cbor refuses it (a json::parse_error).
bool CborDepthAtMost(const std::vector<std::uint8_t>& b, std::size_t max_depth) {
  constexpr std::uint64_t kIndefinite = ~std::uint64_t{0};
  std::vector<std::uint64_t> open;  // items still to come in each open container
  // An item is complete: count it in its container, closing containers that are then full.
  auto item_done = [&open]() {
    while (!open.empty() && open.back() != kIndefinite && --open.back() == 0) open.pop_back();
  };
  std::size_t i = 0;
  while (i < b.size()) {
    const std::uint8_t byte = b[i++];
    if (byte == 0xff) {  // "break": ends the innermost indefinite-length container
      if (open.empty() || open.back() != kIndefinite) return true;
      open.pop_back();
      item_done();
      continue;
    }
    const int major = byte >> 5, info = byte & 31;
    std::uint64_t argument = static_cast<std::uint64_t>(info);
    if (info >= 24 && info <= 27) {
      const std::size_t n = std::size_t{1} << (info - 24);
      if (n > b.size() - i) return true;
      argument = 0;
      for (std::size_t k = 0; k < n; ++k) argument = (argument << 8) | b[i++];
    } else if (info >= 28 && info <= 30) {
      return true;
    }
    const bool indefinite = info == 31;
    std::uint64_t items = 0;  // items of the container this byte opens (0: not a container)
    switch (major) {
      case 2:
      case 3:  // byte and text strings: skip the bytes; indefinite ones hold chunks
        if (indefinite) {
          items = kIndefinite;
        } else {
          if (argument > b.size() - i) return true;
          i += static_cast<std::size_t>(argument);
        }
        break;
      case 4:
        items = indefinite ? kIndefinite : argument;
        break;
      case 5:
        if (!indefinite && argument > (kIndefinite - 1) / 2) return true;
        items = indefinite ? kIndefinite : 2 * argument;
        break;
      case 6:  // a tag applies to the one item after it
        items = 1;
        break;
      default:  // integers, floats, simple values: their bytes were read above
        break;
    }
    if (items == 0) {
      item_done();
    } else {
      open.push_back(items);
      if (open.size() > max_depth) return false;
    }
  }
  return true;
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
    if (!bytes || !CborDepthAtMost(*bytes, kMaxAnswerDepth)) return false;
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
