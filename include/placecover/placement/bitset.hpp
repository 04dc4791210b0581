#pragma once
/// @file
/// A fixed-size dynamic bitset over target ids (64-bit words, popcount).

#include <bit>
#include <cstdint>
#include <vector>

namespace placecover::placement {

/// Set of target ids in [0, size).
class Bitset {
 public:
  Bitset() = default;
  explicit Bitset(std::size_t size) : size_(size), words_((size + 63) / 64, 0) {}
  void set(std::size_t i) { words_[i / 64] |= std::uint64_t{1} << (i % 64); }
  bool test(std::size_t i) const { return ((words_[i / 64] >> (i % 64)) & 1U) != 0; }
  std::size_t count() const {
    std::size_t c = 0;
    for (auto w : words_) c += static_cast<std::size_t>(std::popcount(w));
    return c;
  }
  bool none() const {
    for (auto w : words_) {
      if (w != 0) return false;
    }
    return true;
  }
  /// this \ other
  void subtract(const Bitset& other) {
    for (std::size_t k = 0; k < words_.size(); ++k) words_[k] &= ~other.words_[k];
  }
  /// this ∩ other
  void intersect(const Bitset& other) {
    for (std::size_t k = 0; k < words_.size(); ++k) words_[k] &= other.words_[k];
  }
  /// this ∪ other
  void unite(const Bitset& other) {
    for (std::size_t k = 0; k < words_.size(); ++k) words_[k] |= other.words_[k];
  }
  /// |this ∩ other|
  std::size_t countAnd(const Bitset& other) const {
    std::size_t c = 0;
    for (std::size_t k = 0; k < words_.size(); ++k) {
      c += static_cast<std::size_t>(std::popcount(words_[k] & other.words_[k]));
    }
    return c;
  }
  /// |this \ other|
  std::size_t countAndNot(const Bitset& other) const {
    std::size_t c = 0;
    for (std::size_t k = 0; k < words_.size(); ++k) {
      c += static_cast<std::size_t>(std::popcount(words_[k] & ~other.words_[k]));
    }
    return c;
  }
  /// Sets every id in [0, size).
  void setAll() {
    for (std::size_t i = 0; i < size_; ++i) set(i);
  }
  /// Set ids, ascending.
  std::vector<int> ids() const {
    std::vector<int> out;
    for (std::size_t k = 0; k < words_.size(); ++k) {
      for (std::uint64_t w = words_[k]; w != 0; w &= w - 1) {
        out.push_back(static_cast<int>(k * 64 + static_cast<std::size_t>(std::countr_zero(w))));
      }
    }
    return out;
  }
  std::size_t size() const { return size_; }
  /// The 64-bit words (id i is bit i % 64 of word i / 64), for serialisation.
  const std::vector<std::uint64_t>& words() const { return words_; }
  /// Replaces the words; bits at or above size() are cleared. @return false on a word-count
  /// mismatch (nothing changed).
  bool assignWords(const std::vector<std::uint64_t>& words) {
    if (words.size() != words_.size()) return false;
    words_ = words;
    if (size_ % 64 != 0) words_.back() &= (std::uint64_t{1} << (size_ % 64)) - 1U;
    return true;
  }
  bool operator==(const Bitset&) const = default;

 private:
  std::size_t size_ = 0;
  std::vector<std::uint64_t> words_;
};

}  // namespace placecover::placement
