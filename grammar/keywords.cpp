#include "grammar/keywords.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace povc::grammar {

namespace {

using sv = std::string_view;
using namespace keywords;

std::vector<sv> make_all() {
  std::vector<sv> v;
  for (auto list :
       {std::span<const sv>(kStatement), std::span<const sv>(kDirective), std::span<const sv>(kObject),
        std::span<const sv>(kCylinderModifier), std::span<const sv>(kFinish), std::span<const sv>(kColor),
        std::span<const sv>(kCamera), std::span<const sv>(kGlobal), std::span<const sv>(kExpression),
        std::span<const sv>(kLater)}) {
    v.insert(v.end(), list.begin(), list.end());
  }
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

const std::vector<sv>& all_sorted() {
  static const std::vector<sv> v = make_all();
  return v;
}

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

bool is_reserved(sv word) {
  const auto& v = all_sorted();
  return std::binary_search(v.begin(), v.end(), word);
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
