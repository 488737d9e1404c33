#include "grammar/keywords.h"

#include <algorithm>
#include <string>
#include <vector>

namespace povc::grammar {

namespace {

using sv = std::string_view;

// An open-addressing table of the reserved words: every word of a scene is looked up here, so
// a lookup is one hash and, nearly always, one comparison.
class WordTable {
 public:
  template <size_t N>
  explicit WordTable(const std::array<sv, N>& words) : words_(words.begin(), words.end()) {
    slots_.assign(kSlots, kEmpty);
    for (size_t i = 0; i < words_.size(); ++i) {
      size_t s = hash(words_[i]) & (kSlots - 1);
      while (slots_[s] != kEmpty) s = (s + 1) & (kSlots - 1);
      slots_[s] = static_cast<uint16_t>(i);
    }
  }

  std::optional<uint16_t> find(sv word) const {
    if (word.size() > kLongest) return std::nullopt;
    for (size_t s = hash(word) & (kSlots - 1);; s = (s + 1) & (kSlots - 1)) {
      if (slots_[s] == kEmpty) return std::nullopt;
      if (words_[slots_[s]] == word) return slots_[s];
    }
  }

 private:
  static constexpr size_t kSlots = 2048;  // a power of two, four times the words
  static constexpr size_t kLongest = 32;
  static constexpr uint16_t kEmpty = UINT16_MAX;

  static size_t hash(sv w) {
    uint32_t h = 2166136261u;  // FNV-1a
    for (char c : w) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
    return h ^ (h >> 15);
  }

  std::vector<sv> words_;
  std::vector<uint16_t> slots_;
};

size_t edit_distance(sv a, sv b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<uint16_t> find_keyword(sv word) {
  static const WordTable table(detail::kReserved);
  return table.find(word);
}

std::optional<uint16_t> find_directive(sv word) {
  const auto it = std::lower_bound(detail::kDirectives.begin(), detail::kDirectives.end(), word);
  if (it == detail::kDirectives.end() || *it != word) return std::nullopt;
  return static_cast<uint16_t>(it - detail::kDirectives.begin());
}

std::optional<sv> nearest_keyword(sv word, std::span<const sv> candidates) {
  if (word.size() > 64) return std::nullopt;
  std::string lower(word);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  std::optional<sv> best;
  size_t best_d = std::max<size_t>(1, word.size() / 3) + 1;
  for (sv k : candidates) {
    const size_t d = edit_distance(lower, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  if (best || lower.size() < 3) return best;
  for (sv k : candidates) {
    if (k.size() > lower.size() && k.starts_with(lower) && (!best || k.size() < best->size())) best = k;
  }
  return best;
}

}  // namespace povc::grammar
