// What an expression computed when the interpreter read it: its numeric operations in the order
// they ran, over the names it read. A loop or a macro reads the same tokens again and again; read
// again at the same token, with every name still of the kind and size it had, the expression's
// value is what replaying the operations gives, and its tokens need not be read again. The
// operations are the reader's own (Interpreter::arithmetic, apply_builtin ...), so a replay
// computes, warns and fails exactly as reading would.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "ast/source.h"
#include "ast/token.h"
#include "lower/symbols.h"
#include "lower/values.h"

namespace povc::lower {

struct ExprTrace {
  enum class Op : uint8_t {
    Constant,    // a: the index in `constants`
    Name,        // a: the index in `names`
    Negate,      // unary minus
    Not,         // !
    Arith,       // code: the operator; a, b: its range in the file
    Logical,     // code: '&' or '|'
    Member,      // .x .y ...: a the component, or kGrey
    Vector,      // <...>: a components
    ColourForm,  // code: rgb, rgbf ...
    Call,        // code: the function, b: the arguments, c: their ranges in `ranges` (then the call's)
  };
  static constexpr uint32_t kGrey = UINT32_MAX;
  struct Step {
    Op op;
    uint16_t code = 0;
    uint32_t a = 0, b = 0, c = 0;
  };
  // A name the expression read, and what it was then.
  struct NameUse {
    const Symbols::Slot* slot;
    NumKind kind;
    int size;
  };

  std::vector<Step> steps;
  std::vector<Value> constants;
  std::vector<NameUse> names;
  std::vector<SourceRange> ranges;
  uint32_t end = 0;       // the token after the expression
  SourceRange range;      // the expression's
  SourceRange last;       // its last token's
  int depth = 0;          // the most values it holds at once
  bool unusable = false;  // it did something a replay cannot repeat
};

// The traces of one token file, by the token where each expression begins and how it was read.
struct FileTraces {
  std::shared_ptr<const ast::TokenFile> file;  // kept, so that no other file takes its address
  // Per token and reading (additive, full): 0 none yet, -1 not replayable, else index + 1.
  std::vector<int32_t> slot;
  std::vector<ExprTrace> traces;
  // Per token: the slot of the name written there, once a declaration or a use there has looked
  // it up (read again in a loop or a macro, it hashes nothing); empty until the first.
  std::vector<Symbols::Slot*> names;
};

}  // namespace povc::lower
