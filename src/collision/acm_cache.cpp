#include "acm_cache.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "placecover/core/atomic_file.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/hash.hpp"
#include "placecover/core/log.hpp"

namespace placecover::collision {
namespace {

constexpr const char* kMagic = "placecover-acm";
// 2: link names are escaped (white space, '%' and control characters as %XX).
constexpr int kVersion = 2;

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string sanitize(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    out += ok ? c : '_';
  }
  return out.empty() ? "robot" : out;
}

// A link name as one white-space-free word: bytes <= ' ', '%' and DEL become %XX.
std::string escapeName(const std::string& name) {
  std::string out;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u == 0x7f || c == '%') {
      constexpr const char* kHex = "0123456789ABCDEF";
      out += '%';
      out += kHex[u >> 4U];
      out += kHex[u & 0xfU];
    } else {
      out += c;
    }
  }
  return out;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// The inverse of escapeName; std::nullopt for a malformed escape.
std::optional<std::string> unescapeName(const std::string& word) {
  std::string out;
  for (std::size_t i = 0; i < word.size(); ++i) {
    if (word[i] != '%') {
      out += word[i];
      continue;
    }
    if (i + 2 >= word.size()) return std::nullopt;
    const int hi = hexDigit(word[i + 1]);
    const int lo = hexDigit(word[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

std::optional<AllowReason> parseReason(const std::string& s) {
  if (s == "never") return AllowReason::kNever;
  if (s == "always") return AllowReason::kAlways;
  return std::nullopt;
}

/// Parses the file body; an error string when it is not a valid cache for @p key.
std::string parse(std::istream& in, std::uint64_t key, const robot::RobotModel& model,
                  const std::set<std::pair<int, int>>& candidates, std::vector<AllowedPair>& out) {
  std::string magic, word, value;
  int version = 0;
  if (!(in >> magic >> version) || magic != kMagic || version != kVersion) return "bad header";
  if (!(in >> word >> value) || word != "key") return "missing key";
  if (value != hex(key)) return "key mismatch";
  int samples = 0;
  if (!(in >> word >> samples) || word != "samples") return "missing samples";
  while (in >> word) {
    if (word == "end") {
      std::size_t n = 0;
      if (!(in >> n) || n != out.size()) return "pair count mismatch";
      if (in >> word) return "data after end";
      return "";
    }
    std::string a, b, reason;
    if (word != "pair" || !(in >> a >> b >> reason)) return "bad line '" + word + "'";
    const auto r = parseReason(reason);
    const auto name_a = unescapeName(a), name_b = unescapeName(b);
    int ia = name_a ? model.linkIndex(*name_a) : -1, ib = name_b ? model.linkIndex(*name_b) : -1;
    if (!r || ia < 0 || ib < 0) {
      std::string msg = "bad pair '";
      msg += a;
      msg += ' ';
      msg += b;
      msg += ' ';
      msg += reason;
      msg += '\'';
      return msg;
    }
    if (ia > ib) std::swap(ia, ib);
    if (candidates.count({ia, ib}) == 0) {
      std::string msg = "pair '";
      msg += a;
      msg += ' ';
      msg += b;
      msg += "' is not a candidate";
      return msg;
    }
    out.push_back({ia, ib, *r});
  }
  return "missing end line";
}

}  // namespace

std::uint64_t acmCacheKey(const robot::RobotModel& model, const CollisionSettings& settings,
                          const std::vector<std::pair<int, int>>& candidates) {
  Hasher h;
  h.str(kMagic);
  h.value(kVersion);
  h.value(model.hash());
  h.value(settings.acm_samples);
  h.value(settings.acm_seed);
  h.value(settings.disable_always_colliding);
  for (const auto& [a, b] : candidates) {
    h.str(model.links()[static_cast<std::size_t>(a)].name);
    h.str(model.links()[static_cast<std::size_t>(b)].name);
  }
  return h.digest();
}

std::filesystem::path acmCacheFile(const robot::RobotModel& model,
                                   const CollisionSettings& settings, std::uint64_t key) {
  const std::filesystem::path dir =
      settings.cache_dir.empty() ? defaultCacheDir() : settings.cache_dir;
  return dir / ("acm_" + sanitize(model.name()) + "_" + hex(key) + ".txt");
}

std::optional<std::vector<AllowedPair>> readAcmCache(
    const std::filesystem::path& file, std::uint64_t key, const robot::RobotModel& model,
    const std::vector<std::pair<int, int>>& candidates) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  std::ifstream in(file);
  std::vector<AllowedPair> pairs;
  const std::set<std::pair<int, int>> cand(candidates.begin(), candidates.end());
  const std::string error = in ? parse(in, key, model, cand, pairs) : "cannot open";
  if (!error.empty()) {
    log::warn(file.string() + ": corrupt ACM cache (" + error + "), rebuilding it");
    return std::nullopt;
  }
  return pairs;
}

void writeAcmCache(const std::filesystem::path& file, std::uint64_t key,
                   const robot::RobotModel& model, int samples,
                   const std::vector<AllowedPair>& pairs) {
  std::ostringstream out;
  out << kMagic << ' ' << kVersion << "\nkey " << hex(key) << "\nsamples " << samples << '\n';
  for (const AllowedPair& p : pairs) {
    out << "pair " << escapeName(model.links()[static_cast<std::size_t>(p.link_a)].name) << ' '
        << escapeName(model.links()[static_cast<std::size_t>(p.link_b)].name) << ' '
        << toString(p.reason) << '\n';
  }
  out << "end " << pairs.size() << '\n';
  try {
    writeFileAtomic(file, out.str());
  } catch (const Error& e) {
    log::warn(std::string("ACM cache not written: ") + e.what());
  }
}

}  // namespace placecover::collision
