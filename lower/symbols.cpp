#include "lower/symbols.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace povc::lower {

const char* kind_phrase(Kind k) {
  switch (k) {
    case Kind::Float: return "a float";
    case Kind::Vector: return "a vector";
    case Kind::Colour: return "a colour";
    case Kind::Pigment: return "a pigment";
    case Kind::Finish: return "a finish";
    case Kind::Texture: return "a texture";
    case Kind::Interior: return "an interior";
    case Kind::Object: return "an object";
    case Kind::Invalid: return "an invalid declaration";
  }
  return "a value";
}

size_t name_distance(std::string_view a, std::string_view b) {
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t sub = prev[j - 1] + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates) {
  // Close enough: about a third of the name may differ, at least one edit, at most three.
  const size_t limit = std::clamp<size_t>(name.size() / 3, 1, 3);
  std::string best;
  size_t best_distance = limit + 1;
  for (const std::string& c : candidates) {
    if (c == name) continue;
    const size_t d = name_distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

void Symbols::declare(std::string_view name, Symbol symbol) {
  if (auto it = table_.find(name); it != table_.end()) {
    it->second = std::move(symbol);
    return;
  }
  table_.emplace(std::string(name), std::move(symbol));
  order_.emplace_back(name);
}

const Symbol* Symbols::find(std::string_view name) const {
  auto it = table_.find(name);
  return it == table_.end() ? nullptr : &it->second;
}

void Symbols::report_undeclared(Diagnostics& diags, std::string_view name, SourceRange use) {
  Diagnostic& d = diags.error(use, fmt::format("undeclared identifier '{}'", name));
  const std::string suggestion = nearest_name(name, order_);
  if (!suggestion.empty()) d.with_help(fmt::format("did you mean '{}'?", suggestion));
  auto it = undeclared_.find(name);
  if (it == undeclared_.end()) it = undeclared_.emplace(std::string(name), std::vector<Use>{}).first;
  it->second.push_back({use, diags.all().size() - 1});
}

void Symbols::note_declaration(Diagnostics& diags, std::string_view name, SourceRange range) {
  if (undeclared_.empty()) return;
  const auto it = undeclared_.find(name);
  if (it == undeclared_.end()) return;
  // The first declaration after a use is the one its note names.
  std::vector<Use>& uses = it->second;
  std::erase_if(uses, [&](const Use& u) {
    if (u.range.file != range.file || range.begin <= u.range.begin) return false;
    Diagnostic& d = diags.at(u.diagnostic);
    d.help.clear();  // the suggestion, its only help: the declaration is what the user wants
    d.with_note(range, fmt::format("'{}' is declared here, after its use", name));
    return true;
  });
  if (uses.empty()) undeclared_.erase(it);
}

void Symbols::report_wrong_kind(Diagnostics& diags, std::string_view name, SourceRange use,
                                std::string_view expected, const Symbol& found) const {
  diags.error(use, fmt::format("expected {} but '{}' is {}", expected, name, kind_phrase(found.kind)))
      .with_note(found.declared, fmt::format("'{}' is declared here", name));
}

}  // namespace povc::lower
