// Declared names, in statement order: `#declare` and `#local` add or replace a name; a use sees
// only the declarations before it. Also the messages for a name that is missing or of the wrong
// kind, with a suggestion of the nearest declared name, or a note at the declaration when it
// comes later in the file.
#pragma once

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

class Symbols {
 public:
  // Adds or replaces a name.
  void declare(std::string_view name, Symbol symbol);
  // The symbol a use sees now, or null.
  const Symbol* find(std::string_view name) const;

  // "undeclared identifier 'X'", with "did you mean" help (the nearest name declared so far).
  // The use is remembered until a declaration of the name turns up further on.
  void report_undeclared(Diagnostics& diags, std::string_view name, SourceRange use);
  // Tells of a declaration, in file order, as the statements arrive (also those left unlowered
  // after too many errors): an undeclared use of its name earlier in the file now points at it
  // ("'X' is declared here, after its use") instead of suggesting another name. `diags` is the
  // engine the uses were reported in. A scene may arrive in runs whose AST is freed as soon as
  // they are lowered, so the uses are settled as the declarations come, not by a look ahead.
  void note_declaration(Diagnostics& diags, std::string_view name, SourceRange range);

  // "expected a colour but 'F1' is a finish", with a note at the declaration.
  void report_wrong_kind(Diagnostics& diags, std::string_view name, SourceRange use,
                         std::string_view expected, const Symbol& found) const;

 private:
  // Looked up by the AST's views without making a string of each.
  struct NameHash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, Symbol, NameHash, std::equal_to<>> table_;
  std::vector<std::string> order_;  // names in first-declaration order, for stable suggestions
  // Undeclared uses not yet seen declared later: the use and its diagnostic's index, by name.
  struct Use {
    SourceRange range;
    size_t diagnostic;
  };
  std::unordered_map<std::string, std::vector<Use>, NameHash, std::equal_to<>> undeclared_;
};

}  // namespace povc::lower
