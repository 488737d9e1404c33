// Declared names, as POV-Ray scopes them: a table for the main file, and one more for each
// include file being read and each macro being run. A use sees the most local name; `#local`
// declares in the current table; `#declare` changes the most local existing name, or makes a
// new one in the main file's table. A macro's parameter passed a lone name shares that name's
// symbol, so that assigning to the parameter changes the caller's variable.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ast/diagnostics.h"
#include "lower/values.h"

namespace povc::lower {

// The edit distance between two names (insertions, deletions, substitutions; a change of case
// alone costs nothing), used for "did you mean" suggestions.
size_t name_distance(std::string_view a, std::string_view b);

// The nearest of `candidates` to `name`, or "" when none is close enough to suggest.
std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates);

// One name's declarations, innermost last, each with the scope it is in: a lookup is one hash
// whatever the depth of macros and include files. A slot is a node of the table, which never
// moves, and is never erased (the scopes and the slots' users hold pointers to it); an undeclared
// name's stack is empty.
struct SymbolSlot {
  struct Binding {
    size_t scope;
    std::shared_ptr<Symbol> symbol;
  };
  std::vector<Binding> stack;
};

class Symbols {
 public:
  Symbols();

  void push_scope();
  void pop_scope();
  size_t depth() const { return depth_; }

  // The symbol a use sees now, or null.
  Symbol* find(std::string_view name);
  // A name's place in the table, found once for many uses: a use through it hashes nothing. It
  // stays valid as long as the table.
  using Slot = SymbolSlot;
  const Slot* slot(std::string_view name);
  Slot* slot_of(std::string_view name);
  Symbol* find(const Slot* slot) const {
    return slot->stack.empty() ? nullptr : slot->stack.back().symbol.get();
  }
  std::shared_ptr<Symbol> find_shared(const Slot& slot) const;
  // #declare (local = false) or #local (true), by POV-Ray's rules. Returns the symbol set.
  Symbol& declare(std::string_view name, Symbol value, bool local);
  // The same for a directive that began when `depth` scopes were open: the scopes its value
  // opened since (a macro it called) are not its own.
  Symbol& declare(std::string_view name, Symbol value, bool local, size_t depth);
  // The same through the name's slot (slot_of(name)), found once for a declaration read again.
  Symbol& declare(Slot& slot, std::string_view name, Symbol&& value, bool local, size_t depth);
  // Binds `name` in the current scope to `symbol` itself (a macro parameter).
  void bind(std::string_view name, std::shared_ptr<Symbol> symbol);
  void bind(Slot& slot, std::shared_ptr<Symbol> symbol);
  // #undef: removes the most local `name`; false if there is none.
  bool undef(std::string_view name);

  // The nearest declared name to `name` (for "did you mean"), or "".
  std::string nearest(std::string_view name) const;
  // Remembers an undeclared use reported as diagnostic `index`, so that a declaration of the
  // name further on can point back at it.
  void remember_undeclared(std::string_view name, SourceRange use, size_t index);
  // An undeclared use of `name` earlier in the same file now gets a note at this declaration
  // ("'X' is declared here, after its use") instead of its suggestion.
  void note_declaration(Diagnostics& diags, std::string_view name, SourceRange range);

 private:
  struct NameHash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  using Binding = SymbolSlot::Binding;
  using Table = std::unordered_map<std::string, Slot, NameHash, std::equal_to<>>;
  Binding* top(std::string_view name);
  Table names_;
  // A symbol of a closed scope that nothing else holds, kept for the next declaration: a macro's
  // #local makes a symbol at every call. Its value is cleared when kept (it may hold a file).
  std::vector<std::shared_ptr<Symbol>> spare_;
  std::shared_ptr<Symbol> make_symbol(Symbol&& value);
  // The names bound in each open scope, to unbind when it closes; scopes_[0] is the main file's.
  // Only the first depth_ are open: a closed scope's list is kept for the next, so that a macro
  // call allocates no list.
  std::vector<std::vector<Slot*>> scopes_;
  size_t depth_ = 1;
  std::vector<std::string> order_;  // global names in first-declaration order, for stable suggestions
  struct Use {
    SourceRange range;
    size_t diagnostic;
  };
  std::unordered_map<std::string, std::vector<Use>, NameHash, std::equal_to<>> undeclared_;
};

}  // namespace povc::lower
