// The token stream and the directives that steer it: frames (the main file, include files,
// macro bodies), the loops and #switch on a control stack, and the diagnostics' notes for the
// include and macro stack.
#include "lower/interp.h"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "grammar/keywords.h"
#include "grammar/lexer.h"
#include "lower/files.h"

namespace povc::lower {

using grammar::dir;
using grammar::kw;

namespace {

constexpr size_t kMaxErrors = 1000;
// Macro calls and include files nested deeper than this are an error, not a stack overflow
// (POV-Ray itself allows 10 nested include files).
constexpr size_t kMaxFrames = 1000;
constexpr size_t kMaxIncludeDepth = 64;

bool is_if_family(uint16_t d) { return d == dir("if") || d == dir("ifdef") || d == dir("ifndef"); }

}  // namespace

Interpreter::Interpreter(const CompileOptions& options, Diagnostics& diags, SceneBuilder& out)
    : options_(options), diags_(diags), out_(out) {}

Interpreter::~Interpreter() = default;

void Interpreter::fail_undeclared(const Tok& name) {
  Diagnostic& d = error(name.range, fmt::format("undeclared identifier '{}'", name.text));
  const std::string suggestion = symbols_.nearest(name.text);
  if (!suggestion.empty()) d.with_help(fmt::format("did you mean '{}'?", suggestion));
  // Remembered, so that a later #declare of the name can add a note to this error.
  symbols_.remember_undeclared(name.text, name.range, diags_.all().size() - 1);
  throw StatementFailed{};
}

void Interpreter::fail_stack(const SourceRange& where) {
  fail(where, "the scene nests too deeply here for povc's stack",
       "nest less, or give povc a larger stack ('ulimit -s')");
}

// ---- the stream ----------------------------------------------------------------------------------

const ast::Token& Interpreter::at() const {
  const Frame& f = frames_.back();
  return f.file->tokens[std::min<size_t>(f.pos, f.file->tokens.size() - 1)];
}

Tok Interpreter::peek_after_directives() {
  for (;;) {
    Frame& f = frames_.back();
    const bool ended = f.pos >= f.end || f.file->tokens[f.pos].kind == ast::TokenKind::End;
    if (ended) {
      if (f.kind == FrameKind::Main) return make_tok(f, std::min<uint32_t>(f.pos, f.end));
      pop_frame();
      continue;
    }
    if (f.file->tokens[f.pos].kind != ast::TokenKind::Directive) return make_tok(f, f.pos);
    run_directive();
  }
}

Tok Interpreter::take_directive() {
  Frame& f = frames_.back();
  const Tok t = make_tok(f, f.pos);
  ++f.pos;
  last_range_ = t.range;
  return t;
}

Tok Interpreter::next_after_directives() {
  Tok t = peek();
  if (!t.is_end()) {
    ++frames_.back().pos;
    last_range_ = t.range;
  }
  return t;
}

bool Interpreter::raw_is_kw(uint16_t k) const {
  const ast::Token& t = at();
  return t.kind == ast::TokenKind::Keyword && t.id == k;
}

bool Interpreter::raw_is_punct(uint16_t c) const {
  const ast::Token& t = at();
  return t.kind == ast::TokenKind::Punct && t.id == c;
}

bool Interpreter::raw_next_is_punct(uint16_t c) const {
  const Frame& f = frames_.back();
  if (f.pos + 1 >= f.file->tokens.size()) return false;
  const ast::Token& t = f.file->tokens[f.pos + 1];
  return t.kind == ast::TokenKind::Punct && t.id == c;
}

Tok Interpreter::expect_closing(uint16_t c, const Tok& open, What message) {
  if (at_punct(c)) return next();
  const Tok t = peek();
  Diagnostic& d =
      error(t.is_end() ? SourceRange{last_range_.file, last_range_.end, last_range_.end} : t.range,
            t.is_end() ? fmt::format("unexpected end of file: {}", message.str()) : message.str());
  d.with_note(open.range, fmt::format("to match this '{}'", open.text));
  throw StatementFailed{};
}

bool Interpreter::accept_punct(uint16_t c) {
  if (const ast::Token* t = plain()) {
    if (t->kind != ast::TokenKind::Punct || t->id != c) return false;
    Frame& f = frames_.back();
    last_range_ = {f.file_id, t->begin, t->end};
    ++f.pos;
    return true;
  }
  if (!peek().is_punct(c)) return false;
  skip();
  return true;
}

bool Interpreter::accept_punct_here(uint16_t c) {
  for (;;) {
    Frame& f = frames_.back();
    const bool ended = f.pos >= f.end || f.file->tokens[f.pos].kind == ast::TokenKind::End;
    if (!ended || f.kind == FrameKind::Main) break;
    pop_frame();
  }
  if (at().kind == ast::TokenKind::Directive) return false;
  return accept_punct(c);
}

bool Interpreter::accept_kw(uint16_t k) {
  if (!at_kw(k)) return false;
  skip();
  return true;
}

std::string What::str() const {
  return formatted_ ? fmt::format(fmt::runtime(pattern_), arg_) : std::string(pattern_);
}

Tok Interpreter::expect_punct(uint16_t c, What message, std::string_view help) {
  if (!at_punct(c)) fail_expected(message, help);
  return next();
}

Tok Interpreter::open_block(std::string_view name) {
  return expect_punct('{', {"expected '{{' after '{}'", name});
}

void Interpreter::fail_unclosed(const Tok& open, std::string_view name) {
  // The innermost block left open is reported; the blocks around it are not, again.
  const SourceRange at{last_range_.file, last_range_.end, last_range_.end};
  if (eof_reported_ && eof_reported_->file == at.file && eof_reported_->begin == at.begin)
    throw StatementFailed{};
  eof_reported_ = at;
  Diagnostic& d = error(at, fmt::format("unexpected end of file: expected '}}' to close the {}", name));
  d.with_note(open.range, fmt::format("the {} was opened here", name));
  throw StatementFailed{};
}

void Interpreter::skip_block_rest() {
  int depth = 1;
  for (;;) {
    const Tok t = peek();
    if (t.is_end()) return;  // the caller reports the missing '}'
    if (t.is_punct('{')) ++depth;
    if (t.is_punct('}') && --depth == 0) {
      skip();
      return;
    }
    skip();
  }
}

void Interpreter::skip_to_item(std::span<const std::string_view> items, uint16_t close) {
  int depth = 0, brackets = 0;
  for (;;) {
    Tok t;
    try {
      t = peek();
    } catch (const StatementFailed&) {
      continue;  // a directive that failed on the way: it is reported and passed
    }
    if (t.is_end()) return;
    if (depth == 0) {
      if (t.is_punct('}')) return;
      if (brackets == 0 && close != '}' && t.is_punct(close)) return;
      if (t.is(ast::TokenKind::Keyword) && std::find(items.begin(), items.end(), t.text) != items.end())
        return;
    }
    if (t.is_punct('{')) ++depth;
    if (t.is_punct('}')) --depth;
    if (t.is_punct('[')) ++brackets;
    if (t.is_punct(']') && brackets > 0) --brackets;
    skip();
  }
}

void Interpreter::fail_entry_unclosed(const Tok& open, const Tok& brace) {
  error(brace.range, "expected ']' to close the map's entry before the map's '}'")
      .with_note(open.range, "the entry begins here");
  throw StatementFailed{};
}

void Interpreter::skip_balanced() {
  const Tok open = next();
  const uint16_t close = open.is_punct('(') ? ')' : open.is_punct('[') ? ']' : '}';
  int depth = 1;
  while (depth > 0) {
    const Tok t = peek();
    if (t.is_end()) return;
    if (t.is_punct(open.id)) ++depth;
    if (t.is_punct(close)) --depth;
    skip();
  }
}

void Interpreter::pop_frame() {
  record_unusable();
  const Frame& f = frames_.back();
  while (symbols_.depth() > f.scopes) symbols_.pop_scope();
  controls_.resize(std::min(controls_.size(), f.controls));
  frames_.pop_back();
}

// ---- feeding the main file -------------------------------------------------------------------------

bool Interpreter::feed(std::shared_ptr<const ast::TokenFile> run) {
  if (stopped_) return false;
  Frame main = frame_over(std::move(run));
  main.end = static_cast<uint32_t>(main.file->tokens.size() - 1);
  main.kind = FrameKind::Main;
  main.scopes = 1;
  frames_.assign(1, std::move(main));
  controls_.clear();
  try {
    while (statement()) {
    }
  } catch (const ReadingStopped&) {
    stopped_ = true;
  }
  return !stopped_;
}

// ---- directives ------------------------------------------------------------------------------------

void Interpreter::run_directive() {
  record_unusable();
  const ast::Token& t = at();
  check_stack({frames_.back().file->file, t.begin, t.end});
  const uint16_t d = t.id;
  if (d == dir("declare") || d == dir("local")) return run_declare(d == dir("local"));
  if (is_if_family(d)) return run_if(d);
  if (d == dir("elseif") || d == dir("else")) {
    if (t.opener == dir("switch")) return run_switch_clause_reached();
    return run_else_reached();
  }
  if (d == dir("case") || d == dir("range")) return run_switch_clause_reached();
  if (d == dir("while")) return run_while();
  if (d == dir("for")) return run_for();
  if (d == dir("switch")) return run_switch();
  if (d == dir("end")) return run_end();
  if (d == dir("break")) return run_break();
  if (d == dir("macro")) return run_macro_definition();
  if (d == dir("include")) return run_include();
  if (d == dir("undef")) return run_undef();
  if (d == dir("version")) return run_version();
  if (d == dir("debug") || d == dir("warning") || d == dir("error") || d == dir("render") ||
      d == dir("statistics"))
    return run_message(d);
  if (d == dir("default")) return run_default();
  if (d == dir("fopen")) return run_fopen();
  if (d == dir("fclose")) return run_fclose();
  if (d == dir("read")) return run_read();
  if (d == dir("write")) return run_write();
  // #max_trace_level and #max_intersections: POV-Ray 3.0's forms, global_settings items now.
  const Tok tok = make_tok(frames_.back(), frames_.back().pos);
  ++frames_.back().pos;
  const double v = read_float(fmt::format("a value after '{}'", tok.text));
  warning(tok.range, fmt::format("'{}' as a directive is POV-Ray 3.0 syntax", tok.text))
      .with_help(fmt::format("write it in global_settings {{ {} {} }}", tok.text.substr(1), v));
  if (d == dir("max_trace_level")) out_.set_max_trace_level(std::max(1, static_cast<int>(v)));
}

void Interpreter::run_if(uint16_t d) {
  const uint32_t opener = frames_.back().pos;
  ++frames_.back().pos;
  bool taken;
  if (d == dir("if")) {
    taken = to_bool(number_of(read_condition("a condition in parentheses after '#if'"), "a condition"));
  } else {
    taken = ifdef_condition() == (d == dir("ifdef"));
  }
  if (!taken) enter_if_chain(frames_.back().file->tokens[opener].link);
}

// From the clause at `index` on: the first #elseif whose condition holds, the #else, or the #end.
void Interpreter::enter_if_chain(uint32_t index) {
  for (;;) {
    const ast::Token& t = frames_.back().file->tokens[index];
    jump(index + 1);
    if (t.id != dir("elseif")) return;  // #else or #end
    if (to_bool(number_of(read_condition("a condition in parentheses after '#elseif'"), "a condition")))
      return;
    index = t.link;
  }
}

// An #elseif or #else reached at the end of the branch that was taken: on after the #end.
void Interpreter::run_else_reached() { jump(end_of(frames_.back().pos) + 1); }

// `#ifdef (NAME)`, `#ifdef (NAME[i]...)`: whether the name, or the array element, is defined.
bool Interpreter::ifdef_condition() {
  expect_punct('(', "expected '(' and a name after '#ifdef' or '#ifndef'");
  const Tok name = next();
  bool defined = false;
  if (name.is(ast::TokenKind::Identifier)) {
    Symbol* s = symbols_.find(name.text);
    if (s && at_punct('[')) {
      Symbol* e = s->kind == Kind::Array ? array_element(*s, name, ElementUse::Test) : nullptr;
      defined = e && e->kind != Kind::Invalid;
    } else {
      defined = s != nullptr;
    }
  } else if (!name.is(ast::TokenKind::Keyword)) {
    fail(name.range, fmt::format("expected a name after '#ifdef (' but found {}", describe(name)));
  }
  expect_punct(')', "expected ')' after the name");
  return defined;
}

void Interpreter::run_while() {
  const uint32_t opener = frames_.back().pos;
  ++frames_.back().pos;
  ++in_while_condition_;  // read again at every iteration
  bool go = false;
  try {
    go = to_bool(number_of(read_condition("a condition in parentheses after '#while'"), "a condition"));
  } catch (...) {
    --in_while_condition_;
    throw;
  }
  --in_while_condition_;
  if (!go) {
    jump(frames_.back().file->tokens[opener].link + 1);
    return;
  }
  Control c;
  c.kind = Control::While;
  c.frame = frames_.size() - 1;
  c.opener = opener;
  controls_.push_back(c);
}

void Interpreter::run_for() {
  const uint32_t opener = frames_.back().pos;
  const Tok hash = take_directive();
  expect_punct('(', "expected '(' after '#for': #for (Name, Start, End [, Step])");
  const Tok var = next();
  if (!var.is(ast::TokenKind::Identifier))
    fail(var.range, fmt::format("expected the name of the loop variable but found {}", describe(var)),
         "#for (Name, Start, End [, Step])");
  expect_punct(',', "expected ',' after the loop variable");
  const double start = read_float("the start value of the loop (a float)");
  expect_punct(',', "expected ',' after the start value");
  const double last = read_float("the end value of the loop (a float)");
  double step = 1;
  if (accept_punct(',')) step = read_float("the step of the loop (a float)");
  expect_punct(')', "expected ')' to close '#for ('");
  if (step == 0) fail(hash.range, "the step of this #for is 0: the loop would never end");
  Symbol v;
  v.kind = Kind::Float;
  v.declared = var.range;
  v.value = Value::of_float(start);
  symbols_.declare(var.text, v, true);
  if (step > 0 ? start > last : start < last) {
    jump(frames_.back().file->tokens[opener].link + 1);
    return;
  }
  Control c;
  c.kind = Control::For;
  c.frame = frames_.size() - 1;
  c.opener = opener;
  c.body = frames_.back().pos;
  c.var = std::string(var.text);
  c.last = last;
  c.step = step;
  controls_.push_back(std::move(c));
}

void Interpreter::run_end() {
  const ast::Token& t = at();
  const uint16_t opener = t.opener;
  const uint32_t here = frames_.back().pos;
  if (opener == dir("while") || opener == dir("for") || opener == dir("switch")) {
    if (options_.interrupted && options_.interrupted->load(std::memory_order_relaxed)) {
      error(frames_.back().file->range(t), "interrupted");
      throw ReadingStopped{};
    }
    if (controls_.empty() || controls_.back().frame != frames_.size() - 1 ||
        controls_.back().opener != t.link) {
      // The loop was entered some other way (a #break's jump, a broken statement): go on.
      jump(here + 1);
      return;
    }
  }
  if (opener == dir("while")) {
    controls_.pop_back();
    if (options_.max_loop_steps && ++loop_steps_ > options_.max_loop_steps) {
      error(frames_.back().file->range(t),
            fmt::format("more than {} loop iterations: stopping", options_.max_loop_steps));
      throw ReadingStopped{};
    }
    jump(t.link);  // the #while, which tests its condition again
    return;
  }
  if (opener == dir("for")) {
    Control& c = controls_.back();
    if (options_.max_loop_steps && ++loop_steps_ > options_.max_loop_steps) {
      error(frames_.back().file->range(t),
            fmt::format("more than {} loop iterations: stopping", options_.max_loop_steps));
      throw ReadingStopped{};
    }
    Symbol* var = symbols_.find(c.var);
    if (!var || var->kind != Kind::Float) {
      fail(frames_.back().file->range(t),
           fmt::format("the loop variable '{}' is no longer a float at the #end of its #for", c.var));
    }
    Value& v = std::get<Value>(var->value);
    v.c[0] += c.step;
    if (c.step > 0 ? v.c[0] <= c.last : v.c[0] >= c.last) {
      jump(c.body);
    } else {
      controls_.pop_back();
      jump(here + 1);
    }
    return;
  }
  if (opener == dir("switch")) controls_.pop_back();
  jump(here + 1);
}

void Interpreter::run_switch() {
  const uint32_t opener = frames_.back().pos;
  ++frames_.back().pos;
  const double v = number_of(read_condition("a value in parentheses after '#switch'"), "a float");
  Control c;
  c.kind = Control::Switch;
  c.frame = frames_.size() - 1;
  c.opener = opener;
  controls_.push_back(c);
  uint32_t clause = frames_.back().file->tokens[opener].link;
  for (;;) {
    const ast::Token& t = frames_.back().file->tokens[clause];
    jump(clause + 1);
    if (t.id == dir("case")) {
      const double c = number_of(read_condition("a value in parentheses after '#case'"), "a float");
      if (builtins::equal(v, c)) return;
    } else if (t.id == dir("range")) {
      expect_punct('(', "expected '(' after '#range': #range (Low, High)");
      const double lo = read_float("the low end of the range (a float)");
      expect_punct(',', "expected ',' between the low and the high end of the range");
      const double hi = read_float("the high end of the range (a float)");
      expect_punct(')', "expected ')' to close '#range ('");
      if (lo <= v && v <= hi) return;
    } else {
      if (t.id == dir("end")) controls_.pop_back();
      return;  // #else, or the #end: nothing matched
    }
    clause = t.link;
  }
}

// A #case, #range or #else reached from the clause above it, which ran without a #break: POV-Ray
// runs on into its body without testing it.
void Interpreter::run_switch_clause_reached() {
  const ast::Token& t = at();
  ++frames_.back().pos;
  if (t.id == dir("else")) return;
  const ast::Token& open = at();
  if (open.kind == ast::TokenKind::Punct && open.id == '(' && open.link != ast::kNoLink) {
    jump(open.link + 1);
  } else {
    skip_balanced();
  }
}

// #break leaves the innermost #while, #for, #switch or macro: on after its #end, or the macro
// returns.
void Interpreter::run_break() {
  const Tok t = make_tok(frames_.back(), frames_.back().pos);
  ++frames_.back().pos;
  if (controls_.empty()) {
    warning(t.range, "'#break' outside a #while, #for, #switch or #macro does nothing");
    return;
  }
  const Control c = controls_.back();
  while (frames_.size() - 1 > c.frame) pop_frame();
  if (c.kind == Control::Macro) {
    pop_frame();
    return;
  }
  controls_.pop_back();
  jump(end_of(c.opener) + 1);
}

// The #end of the construct whose opener (or clause) is at `index`: a #switch's and an #if's
// links run through their clauses.
uint32_t Interpreter::end_of(uint32_t index) const {
  const auto& tokens = frames_.back().file->tokens;
  do {
    index = tokens[index].link;
  } while (tokens[index].id != dir("end"));
  return index;
}

void Interpreter::run_macro_definition() {
  Frame& f = frames_.back();
  const uint32_t opener = f.pos;
  const Tok hash = take_directive();
  const Tok name = next();
  if (!name.is(ast::TokenKind::Identifier)) {
    fail(name.range, fmt::format("expected the name of the macro but found {}", describe(name)),
         "#macro Name (Parameter, ...) ... #end");
  }
  auto def = std::make_shared<MacroDef>();
  def->name = std::string(name.text);
  def->declared = name.range;
  expect_punct('(', "expected '(' and the parameters after the macro's name",
               "the parentheses are needed even without parameters: #macro Name () ... #end");
  // POV-Ray allows a comma after the last parameter, and none between them.
  while (!at_punct(')')) {
    const Tok p = next();
    if (!p.is(ast::TokenKind::Identifier))
      fail(p.range, fmt::format("expected the name of a parameter but found {}", describe(p)));
    if (p.text == name.text)  // reported, and the macro defined still, so that its uses say no more
      error(p.range, fmt::format("a parameter of macro '{}' cannot have the macro's own name", name.text))
          .with_help("POV-Ray 3.7 stops at such a macro ('Cannot parse input'); rename the parameter");
    def->params.emplace_back(p.text);
    accept_punct(',');
  }
  expect_punct(')', "expected ',' or ')' after a parameter of the macro");
  Frame& now = frames_.back();
  def->file = now.file;
  def->body_begin = now.pos;
  def->body_end = now.file->tokens[opener].link;
  jump(def->body_end + 1);
  Symbol s;
  s.kind = Kind::Macro;
  s.declared = name.range;
  s.value = std::shared_ptr<const MacroDef>(std::move(def));
  symbols_.declare(name.text, std::move(s), false);  // macros are global
  (void)hash;
}

void Interpreter::call_macro(const Tok& name, const MacroDef& macro) {
  record_unusable();
  expect_punct('(', {"expected '(' after the macro name '{}'", name.text},
               "a macro is called with its arguments in parentheses: Name (...)");
  std::vector<std::shared_ptr<Symbol>> args;
  if (!at_punct(')')) {
    for (;;) {
      const Tok first = peek();
      // A lone declared name is passed by reference: the macro can assign to it.
      Frame& f = frames_.back();
      const ast::Token& after = f.file->tokens[std::min<size_t>(f.pos + 1, f.file->tokens.size() - 1)];
      const bool lone = first.is(ast::TokenKind::Identifier) && after.kind == ast::TokenKind::Punct &&
                        (after.id == ',' || after.id == ')');
      if (lone) {
        std::shared_ptr<Symbol> s = symbols_.find_shared(slot_here(first));
        if (!s) {
          fail(first.range,
               fmt::format("'{}' is passed to macro '{}' but is not declared", first.text, name.text),
               "a name passed to a macro must be declared first (the macro may assign to it)");
        }
        if (s->kind == Kind::Macro) {
          args.push_back(std::make_shared<Symbol>(*s));
        } else {
          args.push_back(std::move(s));
        }
        skip();
      } else {
        args.push_back(std::make_shared<Symbol>(read_rvalue()));
      }
      // The commas between arguments are optional, as in POV-Ray.
      if (!accept_punct(',') && at_punct(')')) break;
      if (at_punct(')')) break;
    }
  }
  const Tok close = expect_punct(')', "expected ',' or ')' after an argument of the macro");
  if (args.size() != macro.params.size()) {
    Diagnostic& d =
        error(name.range,
              fmt::format("macro '{}' takes {} argument{}, but {} {} given", macro.name, macro.params.size(),
                          macro.params.size() == 1 ? "" : "s", args.size(), args.size() == 1 ? "is" : "are"));
    d.with_note(macro.declared, fmt::format("'{}' is declared here", macro.name));
    throw StatementFailed{};
  }
  check_stack(name.range);
  if (frames_.size() >= kMaxFrames) {
    fail(name.range,
         fmt::format("macros are nested too deeply here (more than {} calls at once)", kMaxFrames),
         "a macro that calls itself needs a condition that ends the recursion");
  }
  Frame f = frame_over(macro.file);
  f.pos = macro.body_begin;
  f.end = macro.body_end;
  f.kind = FrameKind::Macro;
  f.scopes = symbols_.depth();
  f.controls = controls_.size();
  f.site = {name.range.file, name.range.begin, close.range.end};
  f.macro = &macro;
  symbols_.push_scope();
  if (macro.param_slots.size() != macro.params.size()) {
    macro.param_slots.clear();
    for (const std::string& p : macro.params) macro.param_slots.push_back(symbols_.slot_of(p));
  }
  for (size_t i = 0; i < args.size(); ++i) symbols_.bind(*macro.param_slots[i], std::move(args[i]));
  frames_.push_back(std::move(f));
  Control c;
  c.kind = Control::Macro;
  c.frame = frames_.size() - 1;
  controls_.push_back(c);
}

std::filesystem::path Interpreter::find_input(const std::string& name, SourceRange where,
                                              std::string_view what) {
  const std::string& including = diags_.file(frames_.back().file->file).path();
  std::vector<std::filesystem::path> tried;
  const std::optional<std::filesystem::path> path = find_include(name, including, options_, tried);
  if (!path) {
    std::string folders;
    for (const auto& t : tried) folders += (folders.empty() ? "" : ", ") + t.string();
    error(where, fmt::format("cannot find the {} '{}'", what, name))
        .with_help(fmt::format("looked in {}", folders.empty() ? "no folder" : folders));
    throw StatementFailed{};
  }
  inputs_.push_back(*path);
  return *path;
}

void Interpreter::run_include() {
  const Tok hash = take_directive();
  const Tok first = peek();
  const std::string name = read_string("the name of the file to include (a string)");
  const SourceRange site{hash.range.file, hash.range.begin, last_range_.end};
  size_t depth = 0;
  for (const Frame& f : frames_) depth += f.kind == FrameKind::Include;
  if (depth >= kMaxIncludeDepth)
    fail(site, fmt::format("include files are nested too deeply here (more than {})", kMaxIncludeDepth));
  const std::string& including = diags_.file(frames_.back().file->file).path();
  std::vector<std::filesystem::path> tried;
  const std::optional<std::filesystem::path> path = find_include(name, including, options_, tried);
  if (!path) {
    std::string folders;
    for (const auto& t : tried) folders += (folders.empty() ? "" : ", ") + t.string();
    Diagnostic& d = error(first.range, fmt::format("cannot find the include file '{}'", name));
    d.with_help(fmt::format("looked in {}", folders.empty() ? "no folder" : folders));
    if (!options_.standard_includes || !standard_include_folder())
      d.with_help("POV-Ray's standard include files come with Debian's povray-includes package");
    throw StatementFailed{};
  }
  const std::string key = path->lexically_normal().string();
  for (const Frame& f : frames_) {
    if (f.kind == FrameKind::Include && diags_.file(f.file->file).path() == key) {
      fail(site, fmt::format("'{}' includes itself (through the files included here)", name));
    }
  }
  std::shared_ptr<const ast::TokenFile>& cached = includes_[key];
  if (!cached) {
    std::string problem;
    auto source = read_file(key, problem);
    if (!source) fail(first.range, fmt::format("cannot read the include file '{}': {}", key, problem));
    const uint32_t id = diags_.add_file(source);
    inputs_.push_back(*path);
    cached = grammar::lex_file(source, id, diags_);
    if (!cached) {
      includes_.erase(key);
      throw StatementFailed{};
    }
  }
  Frame f = frame_over(cached);
  f.pos = 0;
  f.end = static_cast<uint32_t>(cached->tokens.size() - 1);
  f.kind = FrameKind::Include;
  f.scopes = symbols_.depth();
  f.controls = controls_.size();
  f.site = site;
  symbols_.push_scope();
  frames_.push_back(std::move(f));
}

void Interpreter::run_undef() {
  const Tok hash = take_directive();
  const Tok name = next();
  if (!name.is(ast::TokenKind::Identifier))
    fail(name.range, fmt::format("expected a name after '#undef' but found {}", describe(name)));
  if (!symbols_.undef(name.text))
    warning(name.range, fmt::format("'#undef {}': '{}' is not declared", name.text, name.text));
  (void)hash;
}

void Interpreter::run_version() {
  const Tok hash = take_directive();
  const double v = read_float("a version number after '#version' (such as 3.7)");
  if (!accept_punct(';'))
    warning(last_range_, "'#version' wants a ';' after its number").with_help("write '#version 3.7;'");
  version_ = v;
  version_seen_ = true;
  (void)hash;
}

void Interpreter::run_message(uint16_t d) {
  const Tok hash = take_directive();
  const std::string text = read_string({"a string after '{}'", hash.text});
  const SourceRange where{hash.range.file, hash.range.begin, last_range_.end};
  if (d == dir("warning")) {
    std::string line = text;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    warning(where, line);
  } else if (d == dir("error")) {
    std::string line = text;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    error(where, line).with_help("this is the scene's own #error");
    throw ReadingStopped{};
  } else {
    std::ostream& out = options_.debug_stream ? *options_.debug_stream : std::cerr;
    out << builtins::to_c_string(text);
    out.flush();
  }
}

// ---- diagnostics -----------------------------------------------------------------------------------

void Interpreter::add_context(Diagnostic& d) const {
  for (size_t i = frames_.size(); i-- > 1;) {
    const Frame& f = frames_[i];
    if (f.kind == FrameKind::Include) {
      d.with_note(f.site, "in the file included here");
    } else if (f.kind == FrameKind::Macro && f.macro) {
      d.with_note(f.site, fmt::format("in macro '{}' called here", f.macro->name));
    }
  }
}

void Interpreter::count_error() {
  if (++errors_ >= kMaxErrors) {
    diags_.error_unlocated(fmt::format("too many errors ({}); stopping here", errors_));
    throw ReadingStopped{};
  }
}

Diagnostic& Interpreter::error(SourceRange where, std::string message) {
  Diagnostic& d = diags_.error(where, std::move(message));
  add_context(d);
  count_error();
  return diags_.at(diags_.all().size() - 1);
}

Diagnostic& Interpreter::warning(SourceRange where, std::string message) {
  Diagnostic& d = diags_.warning(where, std::move(message));
  add_context(d);
  return d;
}

void Interpreter::fail(SourceRange where, std::string message, std::string help) {
  Diagnostic& d = error(where, std::move(message));
  if (!help.empty()) d.with_help(std::move(help));
  throw StatementFailed{};
}

std::string Interpreter::describe(const Tok& t) {
  switch (t.kind) {
    case ast::TokenKind::End: return "the end of the file";
    case ast::TokenKind::Number: return fmt::format("number '{}'", t.text);
    case ast::TokenKind::String: return "a string";
    case ast::TokenKind::Identifier: return fmt::format("name '{}'", t.text);
    case ast::TokenKind::Keyword: return fmt::format("'{}'", t.text);
    case ast::TokenKind::Punct: return fmt::format("'{}'", t.text);
    case ast::TokenKind::Directive: return fmt::format("'{}'", t.text);
  }
  return "a token";
}

void Interpreter::fail_expected(What what, std::string_view help) {
  const Tok t = peek();
  std::string message;
  SourceRange where = t.range;
  if (t.is_end()) {
    message = fmt::format("unexpected end of file: {}", what.str());
    where = {last_range_.file, last_range_.end, last_range_.end};
    if (where.file != t.range.file) where = t.range;
  } else {
    message = what.str();
  }
  fail(where, std::move(message), std::string(help));
}

}  // namespace povc::lower
