#include "grammar/structure.h"

#include <fmt/format.h>

#include <vector>

#include "grammar/keywords.h"
#include "grammar/lexer.h"

namespace povc::grammar {

namespace {

bool opens_construct(uint16_t d) {
  return d == dir("if") || d == dir("ifdef") || d == dir("ifndef") || d == dir("while") || d == dir("for") ||
         d == dir("switch") || d == dir("macro");
}

bool is_if_family(uint16_t d) { return d == dir("if") || d == dir("ifdef") || d == dir("ifndef"); }

struct Construct {
  uint32_t opener;       // the token that opened it
  uint32_t last_clause;  // the opener or its latest #elseif / #else / #case / #range
  size_t bracket_base;   // the bracket stack's size when the current body began
  bool seen_else = false;
};

char closing_of(uint16_t open) { return open == '{' ? '}' : open == '(' ? ')' : ']'; }

}  // namespace

bool link_structure(ast::TokenFile& file, Diagnostics& diags) {
  std::vector<ast::Token>& t = file.tokens;
  std::vector<Construct> constructs;
  std::vector<uint32_t> brackets;  // open brackets, innermost last
  bool ok = true;
  auto where = [&](uint32_t i) { return file.range(t[i]); };
  auto text = [&](uint32_t i) { return fmt::format("#{}", directive_text(t[i].id)); };
  // A body ends (at a clause or an #end): its brackets that are still open stay unlinked.
  auto end_body = [&](Construct& c) { brackets.resize(c.bracket_base); };

  for (uint32_t i = 0; i < t.size(); ++i) {
    ast::Token& tok = t[i];
    if (tok.kind == ast::TokenKind::Punct) {
      const uint16_t p = tok.id;
      if (p == '{' || p == '(' || p == '[') {
        if (brackets.size() >= kMaxBracketNesting) {
          diags.error(where(i), fmt::format("nesting is too deep (more than {} levels)", kMaxBracketNesting))
              .with_help("split the expression or the object into declared parts");
          return false;
        }
        brackets.push_back(i);
      } else if (p == '}' || p == ')' || p == ']') {
        const size_t base = constructs.empty() ? 0 : constructs.back().bracket_base;
        for (size_t k = brackets.size(); k > base; --k) {
          if (closing_of(t[brackets[k - 1]].id) == static_cast<char>(p)) {
            t[brackets[k - 1]].link = i;
            tok.link = brackets[k - 1];
            brackets.resize(k - 1);  // the brackets opened inside it and never closed stay unlinked
            break;
          }
        }
      }
      continue;
    }
    if (tok.kind != ast::TokenKind::Directive) continue;
    const uint16_t d = tok.id;
    if (opens_construct(d)) {
      if (constructs.size() >= kMaxDirectiveNesting) {
        diags.error(where(i), fmt::format("directives are nested too deeply here (more than {} levels)",
                                          kMaxDirectiveNesting));
        return false;
      }
      tok.opener = static_cast<uint8_t>(d);
      constructs.push_back({i, i, brackets.size()});
      continue;
    }
    const bool clause = d == dir("elseif") || d == dir("else") || d == dir("case") || d == dir("range");
    if (!clause && d != dir("end")) continue;
    if (constructs.empty()) {
      diags
          .error(where(i),
                 fmt::format("'{}' without a matching #if, #while, #for, #switch or #macro", text(i)))
          .with_help("every #if, #ifdef, #ifndef, #while, #for, #switch and #macro ends with one #end");
      ok = false;
      continue;
    }
    Construct& c = constructs.back();
    const uint16_t open = t[c.opener].id;
    tok.opener = static_cast<uint8_t>(open);
    if (clause) {
      const bool in_if = is_if_family(open);
      const bool fits = (d == dir("elseif") && in_if && !c.seen_else) ||
                        (d == dir("else") && (in_if || open == dir("switch")) && !c.seen_else) ||
                        ((d == dir("case") || d == dir("range")) && open == dir("switch") && !c.seen_else);
      if (!fits) {
        Diagnostic& e = diags.error(
            where(i), c.seen_else ? fmt::format("'{}' after the #else of this {}", text(i), text(c.opener))
                                  : fmt::format("'{}' cannot stand inside a {}", text(i), text(c.opener)));
        e.with_note(where(c.opener), fmt::format("the {} is here", text(c.opener)));
        ok = false;
        continue;
      }
      end_body(c);
      t[c.last_clause].link = i;
      c.last_clause = i;
      c.seen_else = c.seen_else || d == dir("else");
      continue;
    }
    end_body(c);
    t[c.last_clause].link = i;  // the last clause (or a loop's opener) leads to the #end
    tok.link = c.opener;
    constructs.pop_back();
  }
  for (const Construct& c : constructs) {
    diags.error(where(c.opener), fmt::format("this '{}' has no #end", text(c.opener)))
        .with_help("every #if, #ifdef, #ifndef, #while, #for, #switch and #macro ends with one #end");
    ok = false;
  }
  return ok;
}

}  // namespace povc::grammar
