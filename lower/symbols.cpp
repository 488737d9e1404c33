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
    case Kind::String: return "a string";
    case Kind::Array: return "an array";
    case Kind::Pigment: return "a pigment";
    case Kind::Finish: return "a finish";
    case Kind::Texture: return "a texture";
    case Kind::Interior: return "an interior";
    case Kind::Material: return "a material";
    case Kind::ColourMap: return "a color_map";
    case Kind::PigmentMap: return "a pigment_map";
    case Kind::SkySphere: return "a sky_sphere";
    case Kind::Fog: return "a fog";
    case Kind::Normal: return "a normal";
    case Kind::Object: return "an object";
    case Kind::Light: return "a light_source";
    case Kind::Camera: return "a camera";
    case Kind::Transform: return "a transform";
    case Kind::Macro: return "a macro";
    case Kind::Function: return "a function";
    case Kind::File: return "a file handle";
    case Kind::Unsupported: return "a value povc cannot use yet";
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

namespace {
// Enough spare symbols for the locals of a few nested macro calls.
constexpr size_t kSpares = 64;
}  // namespace

Symbols::Symbols() { scopes_.emplace_back(); }

void Symbols::push_scope() {
  if (depth_ == scopes_.size()) scopes_.emplace_back();
  ++depth_;
}

void Symbols::pop_scope() {
  if (depth_ <= 1) return;
  const size_t level = depth_ - 1;
  for (Slot* slot : scopes_[level]) {
    std::vector<Binding>& stack = slot->stack;
    while (!stack.empty() && stack.back().scope == level) {
      std::shared_ptr<Symbol>& symbol = stack.back().symbol;
      if (symbol && symbol.use_count() == 1 && spare_.size() < kSpares) {
        symbol->value = std::monostate{};
        spare_.push_back(std::move(symbol));
      }
      stack.pop_back();
    }
  }
  scopes_[level].clear();
  --depth_;
}

std::shared_ptr<Symbol> Symbols::make_symbol(Symbol&& value) {
  if (spare_.empty()) return std::make_shared<Symbol>(std::move(value));
  std::shared_ptr<Symbol> symbol = std::move(spare_.back());
  spare_.pop_back();
  *symbol = std::move(value);
  return symbol;
}

Symbols::Binding* Symbols::top(std::string_view name) {
  auto it = names_.find(name);
  return it == names_.end() || it->second.stack.empty() ? nullptr : &it->second.stack.back();
}

const Symbols::Slot* Symbols::slot(std::string_view name) { return slot_of(name); }

Symbols::Slot* Symbols::slot_of(std::string_view name) {
  auto it = names_.find(name);
  if (it == names_.end()) it = names_.emplace(std::string(name), Slot{}).first;
  return &it->second;
}

std::shared_ptr<Symbol> Symbols::find_shared(const Slot& slot) const {
  return slot.stack.empty() ? nullptr : slot.stack.back().symbol;
}

Symbol* Symbols::find(std::string_view name) {
  Binding* b = top(name);
  return b ? b->symbol.get() : nullptr;
}

Symbol& Symbols::declare(std::string_view name, Symbol value, bool local) {
  return declare(name, std::move(value), local, depth_);
}

Symbol& Symbols::declare(std::string_view name, Symbol value, bool local, size_t depth) {
  return declare(*slot_of(name), name, std::move(value), local, depth);
}

Symbol& Symbols::declare(Slot& slot, std::string_view name, Symbol&& value, bool local, size_t depth) {
  const size_t top = std::clamp<size_t>(depth, 1, depth_) - 1;
  const size_t level = local ? top : 0;
  std::vector<Binding>& stack = slot.stack;
  // The innermost binding the directive sees: not one of a scope opened after it began.
  auto seen = std::find_if(stack.rbegin(), stack.rend(), [&](const Binding& b) { return b.scope <= top; });
  // #declare changes the most local existing name; #local a name of its own scope.
  if (seen != stack.rend() && (!local || seen->scope == level)) return *seen->symbol = std::move(value);
  if (level == 0 && std::none_of(stack.begin(), stack.end(), [](const Binding& b) { return b.scope == 0; }))
    order_.emplace_back(name);
  auto symbol = make_symbol(std::move(value));
  Symbol& out = *symbol;
  // The stack stays ordered by scope: a binding goes under those of deeper scopes.
  const auto at = std::find_if(stack.begin(), stack.end(), [&](const Binding& b) { return b.scope > level; });
  stack.insert(at, Binding{level, std::move(symbol)});
  scopes_[level].push_back(&slot);
  return out;
}

void Symbols::bind(std::string_view name, std::shared_ptr<Symbol> symbol) {
  bind(*slot_of(name), std::move(symbol));
}

void Symbols::bind(Slot& slot, std::shared_ptr<Symbol> symbol) {
  const size_t level = depth_ - 1;
  std::vector<Binding>& stack = slot.stack;
  if (!stack.empty() && stack.back().scope == level) {
    stack.back().symbol = std::move(symbol);
    return;
  }
  stack.push_back(Binding{level, std::move(symbol)});
  scopes_[level].push_back(&slot);
}

bool Symbols::undef(std::string_view name) {
  auto it = names_.find(name);
  if (it == names_.end() || it->second.stack.empty()) return false;
  it->second.stack.pop_back();  // the entry stays, empty: the scopes hold views of its name
  return true;
}

std::string Symbols::nearest(std::string_view name) const {
  std::vector<std::string> visible = order_;
  for (const auto& [n, slot] : names_) {
    if (!slot.stack.empty() && slot.stack.back().scope > 0) visible.push_back(n);
  }
  return nearest_name(name, visible);
}

void Symbols::remember_undeclared(std::string_view name, SourceRange use, size_t index) {
  auto it = undeclared_.find(name);
  if (it == undeclared_.end()) it = undeclared_.emplace(std::string(name), std::vector<Use>{}).first;
  it->second.push_back({use, index});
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

}  // namespace povc::lower
