// The interpreter: reads a scene's tokens as POV-Ray does, running its directives as it meets
// them (#declare, #if, #while, #for, #switch, #macro and its calls, #include ...), and makes the
// scene's values as it reads them. Statements go to the SceneBuilder, which makes the IR.
//
// POV-Ray's language is defined over its token stream: a macro body is pasted where it is
// called, an #if branch may open a block that a later one closes, a #write's arguments may run
// across #if branches. So the reader pulls tokens one at a time through peek() and next(),
// which run any directive at the read position first; the readers of statements, objects and
// expressions (one file each: expr.cpp, declare.cpp, objects.cpp, surface.cpp, scene.cpp) are
// recursive-descent over that stream, as POV-Ray's parser is.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ast/diagnostics.h"
#include "ast/stack_limit.h"
#include "ast/token.h"
#include "lower/builtins.h"
#include "lower/compile.h"
#include "lower/expr_trace.h"
#include "lower/features.h"
#include "lower/scene_builder.h"
#include "lower/symbols.h"
#include "lower/values.h"
#include "trace/image_read.h"

namespace povc::lower {

// A token as the readers see it, copied out of its file (which may be gone once the stream
// moves on: a macro returns, an include ends).
struct Tok {
  ast::TokenKind kind = ast::TokenKind::End;
  uint16_t id = 0;
  double number = 0;
  SourceRange range;
  std::string_view text;             // as written, in its source file
  const std::string* str = nullptr;  // a string's value

  bool is(ast::TokenKind k) const { return kind == k; }
  bool is_kw(uint16_t k) const { return kind == ast::TokenKind::Keyword && id == k; }
  bool is_punct(uint16_t c) const { return kind == ast::TokenKind::Punct && id == c; }
  bool is_end() const { return kind == ast::TokenKind::End; }
};

// The pigment pattern a keyword names (surface.cpp's list), if any.
std::optional<ir::PatternKind> pigment_pattern_kind(const Tok& t);

// What a reader expects, for its messages, formatted only when a message needs it (the readers
// name what they read at every step, and nearly always nothing goes wrong).
class What {
 public:
  What(const char* text) : pattern_(text) {}         // NOLINT: a literal description converts
  What(std::string_view text) : pattern_(text) {}    // NOLINT
  What(const std::string& text) : pattern_(text) {}  // NOLINT
  // `pattern` holds one "{}" for `arg`.
  What(std::string_view pattern, std::string_view arg) : pattern_(pattern), arg_(arg), formatted_(true) {}
  std::string str() const;

 private:
  std::string_view pattern_, arg_;
  bool formatted_ = false;
};

// Thrown when the reader cannot go on with a statement (a syntax error, already reported): the
// statement loop drops the statement and goes on with the next one.
struct StatementFailed {};
// Thrown when a statement's keyword turns up inside a block (its '}' is missing, already
// reported): the blocks are left and that statement is read next.
struct BlockLeftOpen {};
// Thrown at a #error, or after too many errors: reading stops.
struct ReadingStopped {};

// A member name's component index (`.x`, `.red`, ...: 0 to 4), -1 for `.gray` (expr.cpp).
std::optional<int> member_index(std::string_view m);

// Whether a keyword is one of the built-in functions (functions.cpp).
bool is_function_keyword(uint16_t id);
// union, merge, intersection, difference (csg.cpp).
bool is_csg_keyword(uint16_t id);

class Interpreter {
 public:
  Interpreter(const CompileOptions& options, Diagnostics& diags, SceneBuilder& out);
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  // Reads the statements of the main file's tokens, one run after another (each run ends at a
  // statement's end). Returns false once reading has stopped (#error, too many errors).
  bool feed(std::shared_ptr<const ast::TokenFile> run);
  // The end of the main file: checks what must be closed, and finishes the settings.
  void finish();

  // ---- the token stream ------------------------------------------------------------------------
  // The next token, after running every directive at the read position. Inline for a plain
  // token, the common case: the members a caller does not use are not made.
  Tok peek() {
    if (const ast::Token* t = plain()) return make_tok(frames_.back(), *t);
    return peek_after_directives();
  }
  Tok next() {
    if (const ast::Token* t = plain()) {
      Frame& f = frames_.back();
      Tok out = make_tok(f, *t);
      ++f.pos;
      last_range_ = out.range;
      return out;
    }
    return next_after_directives();
  }
  // peek() when a directive or a frame's end comes first.
  Tok peek_after_directives();
  // next() when a directive or a frame's end comes first.
  Tok next_after_directives();
  // next() without making the token, which the reader has looked at already.
  void skip() {
    if (const ast::Token* t = plain()) {
      Frame& f = frames_.back();
      last_range_ = {f.file_id, t->begin, t->end};
      ++f.pos;
      return;
    }
    next_after_directives();
  }
  bool at_punct(uint16_t c) {
    if (const ast::Token* t = plain()) return t->kind == ast::TokenKind::Punct && t->id == c;
    return peek().is_punct(c);
  }
  bool at_kw(uint16_t k) {
    if (const ast::Token* t = plain()) return t->kind == ast::TokenKind::Keyword && t->id == k;
    return peek().is_kw(k);
  }
  // Whether the token at the read position, as written (no directive run, no frame left), is `k`.
  bool raw_is_kw(uint16_t k) const;
  bool raw_is_punct(uint16_t c) const;
  // Whether the token after the read position, as written, is `c` (`sqr (`).
  bool raw_next_is_punct(uint16_t c) const;
  // The closing bracket `c` of `open`, or an error with a note at `open`.
  Tok expect_closing(uint16_t c, const Tok& open, What message);
  // "did you mean ..." among the functions and the macros declared, or the list of functions.
  std::string function_suggestion(std::string_view name);
  // accept_punct without running a directive that comes first: the ';' after a #declare's value
  // is looked for so, or each of a run of declarations would run the next inside its own.
  bool accept_punct_here(uint16_t c);
  bool accept_punct(uint16_t c);
  bool accept_kw(uint16_t k);
  // Takes `c` or reports `message` at the next token (and the statement fails).
  Tok expect_punct(uint16_t c, What message, std::string_view help = {});
  // `{` after a block's keyword (`name` for the message).
  Tok open_block(std::string_view name);
  // "unexpected end of file: expected '}' to close the NAME", with a note at its '{'.
  [[noreturn]] void fail_unclosed(const Tok& open, std::string_view name);
  // A map entry opened at `open` meets `brace`, its map's '}', before its ']'.
  [[noreturn]] void fail_entry_unclosed(const Tok& open, const Tok& brace);
  // Skips to the '}' that closes a block whose '{' has been read, running its directives.
  void skip_block_rest();
  // A balanced (...) group or a block: the tokens are read (running directives) and dropped.
  void skip_balanced();
  // Runs `read`, one item of a block. If it fails (its error is reported), the rest of the item is
  // passed over, up to the next of the block's `items` or its '}', and `failed` is set: every
  // error of a statement is reported, not only its first.
  template <class F>
  void item(bool& failed, std::span<const std::string_view> items, F&& read, uint16_t close = '}') {
    const SourceRange before = last_range_;
    try {
      read();
    } catch (const StatementFailed&) {
      failed = true;
      skip_to_item(items, close);
      // An item word that failed before anything was read: passed, or it would fail again.
      try {
        if (last_range_.begin == before.begin && last_range_.file == before.file && !at_punct(close) &&
            !at_punct('}') && !peek().is_end())
          skip();
      } catch (const StatementFailed&) {
      }
    }
  }
  // Passes tokens up to the next of `items`, a '}' or `close` (a map entry's ']'), nested
  // brackets skipped whole.
  void skip_to_item(std::span<const std::string_view> items, uint16_t close = '}');
  // Reads the items of a block whose '{' has been read through its '}': `read_item(t)` reads
  // the item that starts at `t` (false: the block is given up, as an unsupported item leaves
  // the rest unreadable). A macro call among the items is run; a failed item is passed over as
  // item() does, and the block fails at its '}'.
  template <class F>
  void read_block_items(const Tok& open, std::string_view block, std::span<const std::string_view> items,
                        F&& read_item) {
    read_block_items(open, block, items, '}', std::forward<F>(read_item));
  }
  // The same, for a block that ends at `close` (a map entry's ']').
  template <class F>
  void read_block_items(const Tok& open, std::string_view block, std::span<const std::string_view> items,
                        uint16_t close, F&& read_item) {
    bool failed = false;
    for (;;) {
      const Tok t = peek();
      if (t.is_punct(close)) {
        skip();
        if (failed) throw StatementFailed{};  // its errors are reported
        return;
      }
      if (t.is_end()) fail_unclosed(open, block);
      if (close != '}' && t.is_punct('}')) fail_entry_unclosed(open, t);
      bool go_on = true;
      item(
          failed, items, [&] { go_on = macro_item(t) || read_item(t); }, close);
      if (!go_on) return;
    }
  }
  // The declared name a block may begin with (`finish { F phong 1 }`), looked for while `first`
  // (then cleared): nothing if `t` is not one; else it is read, and the symbol whose value the
  // block starts from is given (null if that value cannot be used).
  std::optional<Symbol*> leading_base(const Tok& t, bool& first, Kind kind,
                                      std::span<const std::string_view> items,
                                      std::optional<Unsupported>& unsupported);

  // ---- diagnostics -------------------------------------------------------------------------------
  // An error or warning with the include and macro stack as notes.
  Diagnostic& error(SourceRange where, std::string message);
  Diagnostic& warning(SourceRange where, std::string message);
  // Reports at `where` and fails the statement.
  [[noreturn]] void fail(SourceRange where, std::string message, std::string help = {});
  // An error at `where` when the stack is nearly used up: every recursion of the reader passes
  // here, so a scene nested past the stack gets a diagnostic instead of a crash.
  void check_stack(const SourceRange& where) {
    const uintptr_t floor = stack_floor(kStackReserve);
    if (floor != 0 && stack_here() < floor) fail_stack(where);
  }
  [[noreturn]] void fail_stack(const SourceRange& where);
  // "undeclared identifier 'NAME'", with the nearest declared name as a help.
  [[noreturn]] void fail_undeclared(const Tok& name);
  // What the reader keeps free at the end of its stack: the frames of its leaf calls (a
  // diagnostic's formatting, trace() through the tracer's shapes), more under the address
  // sanitizer.
#if defined(__SANITIZE_ADDRESS__)
  static constexpr uintptr_t kStackReserve = uintptr_t{256} << 10;
#else
  static constexpr uintptr_t kStackReserve = uintptr_t{48} << 10;
#endif
  // "expected X" at the next token, in the language's words, and the statement fails.
  [[noreturn]] void fail_expected(What what, std::string_view help = {});
  // The range of the token before the read position (for "unexpected end of file").
  SourceRange last_range() const { return last_range_; }
  // Whether a value read since the statement began stood in for a feature povc lacks.
  bool unsupported_pending() const { return unsupported_sink_ && *unsupported_sink_; }
  // What a token is, for messages: "'sphere'", "name 'Foo'", "end of file", ...
  static std::string describe(const Tok& t);

  // ---- values (expr.cpp) ---------------------------------------------------------------------------
  struct Expr {
    bool is_string = false;
    Value num;
    std::string str;
    SourceRange range;
    // A name (or array element) of another kind (a texture, an object ...): only a declaration
    // or a macro argument can take it whole; anywhere else it is an error naming it.
    const Symbol* other = nullptr;
    std::string_view name;
  };
  // An expression as POV-Ray reads one where a value is wanted: + - * / and unary signs at the
  // top level; comparisons, & | and ?: only inside parentheses. `what` names the expected value
  // for messages ("the radius of a sphere (a float)").
  Expr read_expression(What what, std::string_view help = {});
  // Whether `t` can start an expression (a number, a name, '(', '<', a sign, a function ...).
  bool starts_expression(const Tok& t) const;
  // A plain number, or vector of three, at the read position is taken at once (true); else
  // nothing is read.
  bool quick_float(double& out);
  bool quick_vector(Vec3& out);
  Value read_numeric(What what);
  double read_float(What what, std::string_view help = {});
  Vec3 read_vector(What what, std::string_view help = {});
  // [color|colour] then a colour expression and/or channel items (`red 1 filter 0.5`). A float
  // sets all five channels (with a warning) unless `float_is_grey`, where only r g b are used
  // (`ambient 0.2`).
  Colour read_colour(What what, bool float_is_grey = false);
  // A colour's channel items after it (`White filter 0.25`, `red 1 green 0.5`), each replacing
  // one channel.
  void read_channels(Colour& c);
  std::string read_string(What what);
  // `( expression )` with comparisons and logic allowed, as #if, #while and #switch take it.
  Expr read_condition(What what);
  bool to_bool(double v) const { return builtins::is_true(v); }

  Vec3 to_vector(const Value& v, SourceRange where);
  Colour to_colour(const Value& v);

  // ---- user-defined functions (function.cpp) -----------------------------------------------------
  // `function [(PARAMS)] { BODY }` after its keyword `keyword`: a float expression, `pattern { ... }`
  // or `pigment { ... }`. Null if it used a feature povc lacks (recorded in `unsupported`).
  std::shared_ptr<const ir::Function> read_function(const Tok& keyword, std::optional<Unsupported>& unsupported);
  // `pigment_pattern { PIGMENT }` after its keyword: the pigment's grey value as a function of
  // (x, y, z), as POV-Ray takes it. Null if the pigment used a feature povc lacks.
  std::shared_ptr<const ir::Function> read_pigment_pattern(std::optional<Unsupported>& unsupported);
  // The pattern function a pattern keyword at `t` starts (`function` or `pigment_pattern`),
  // after the keyword; null if it used a feature povc lacks.
  std::shared_ptr<const ir::Function> read_pattern_function(const Tok& t, std::optional<Unsupported>& unsupported);
  // `F(a, b, c)` in an expression of the scene: F run on the arguments' values.
  Expr call_function(const Tok& name, const ir::Function& f);
  struct FunctionBuild;
  void fn_logical(FunctionBuild& b);
  void fn_and(FunctionBuild& b);
  void fn_relation(FunctionBuild& b);
  void fn_sum(FunctionBuild& b);
  void fn_product(FunctionBuild& b);
  void fn_unary(FunctionBuild& b);
  void fn_primary(FunctionBuild& b);
  void fn_name(FunctionBuild& b, const Tok& name);
  size_t fn_arguments(FunctionBuild& b, const Tok& name);

  // ---- declarations (declare.cpp) -------------------------------------------------------------------
  // The value of a #declare, a macro argument or an array element: anything POV-Ray allows on
  // the right of '='. A value using a feature povc lacks is a Kind::Unsupported symbol.
  Symbol read_rvalue();
  Symbols& symbols() { return symbols_; }

  // ---- the scene's pieces (objects.cpp, surface.cpp, scene.cpp) ---------------------------------
  // An object whose keyword is the read position; nothing if it used a feature povc lacks
  // (recorded in `unsupported`) or had an error.
  std::optional<ObjectValue> read_object(std::optional<Unsupported>& unsupported);
  bool starts_object(const Tok& t) const;
  // Reads a pigment's items through `close` (a pigment_map's entry ends at ']').
  void read_pigment_body(const Tok& open, PigmentValue& target, std::optional<Unsupported>& unsupported,
                         uint16_t close = '}');
  bool read_list_item(PigmentValue& item, std::optional<Unsupported>& unsupported);
  void read_colour_map(std::vector<PatternMapValue>& map, std::optional<Unsupported>& unsupported);
  bool read_pigment_map(std::vector<PatternMapValue>& map, std::optional<Unsupported>& unsupported,
                        bool weights = false);
  void check_average(const PatternValue& pat, const std::optional<SourceRange>& at);
  std::optional<ir::Warp> read_warp(std::optional<Unsupported>& unsupported);
  bool read_declared_map(const Tok& t, Kind kind, std::string_view block, std::vector<PatternMapValue>& map,
                         std::optional<Unsupported>& unsupported);
  int pigment_nesting_ = 0;
  void read_finish_body(const Tok& open, FinishValue& target, std::optional<Unsupported>& unsupported);
  // False if an item left the rest unreadable (recorded in `unsupported`): the block was passed
  // over through the '}' enclosing it, not its own close.
  bool read_texture_body(const Tok& open, TextureValue& target, std::optional<Unsupported>& unsupported,
                         uint16_t close = '}');
  enum class PatternItem { None, Read, Stop };
  PatternItem read_pattern_modifier(const Tok& t, ir::Pattern& p, std::optional<Unsupported>& unsupported);
  // A texture pattern from its keyword `word` (just read) to the end of the texture's block:
  // the pattern, its list of textures or texture_map, its modifiers and transforms.
  // False: the texture's rest was passed over (a missing feature, recorded in `unsupported`).
  bool read_texture_pattern(const Tok& word, TexturePatternValue& pat, std::optional<Unsupported>& unsupported);
  // `top` laid over `below` (layer_over); a texture pattern among them (over or under) is an
  // error at `where`, as in POV-Ray 3.7, unless a missing feature was met first.
  TextureValue lay(TextureValue top, const TextureValue& below, const SourceRange& where,
                   const std::optional<Unsupported>& unsupported);
  // The layer an object's pigment, finish or normal goes to: its top one (the default texture at
  // first); over a texture pattern it would be a new one, an error in POV-Ray 3.7.
  void surface_layer(ObjectValue& o, const SourceRange& where);
  // normal { ... }'s items (normal.cpp); `target` is shared, so a change makes a new value. Only
  // #default's normal may lack a pattern (`pattern_optional`).
  void read_normal_body(const Tok& open, std::shared_ptr<const NormalValue>& target,
                        std::optional<Unsupported>& unsupported, bool pattern_optional = false,
                        uint16_t close = '}');
  bool read_normal_pattern(const Tok& t, NormalValue& target, std::optional<Unsupported>& unsupported);
  // The block of image_map, image_pattern or bump_map after its keyword (image_map.cpp); null if
  // it used a feature povc lacks (recorded in `unsupported`; the block passed over). bump_map's
  // bump_size goes to `bump_size`.
  enum class ImageBlock { Map, Pattern, Bump };
  std::shared_ptr<const ir::ImageMap> read_image_block(ImageBlock block, double* bump_size,
                                                       std::optional<Unsupported>& unsupported);
  // The image files read so far, by type and path: a scene that maps one image many times reads it once.
  std::unordered_map<std::string, std::shared_ptr<const trace::DecodedImage>> decoded_images_;
  // global_settings { assumed_gamma }, and whether it was written under a #version before 3.7
  // (POV-Ray's 3.6 gamma rule for images: a file that says nothing is in the working gamma).
  std::optional<double> assumed_gamma_;
  bool gamma_mode_36_ = false;
  // After a pattern's keyword `word`: what it takes there (pattern_options.cpp), and the
  // modifiers only some patterns take (false if `t` is none of them).
  void read_pattern_arguments(const Tok& word, ir::Pattern& p);
  bool read_pattern_option(const Tok& t, ir::Pattern& p);
  void read_julia_constant(ir::Fractal& f);
  int read_int_at_least(int least, What what);
  bool read_normal_modifier(const Tok& t, NormalValue& target);
  bool read_normal_list(const Tok& word, ir::PatternKind kind, NormalValue& target,
                        std::optional<Unsupported>& unsupported);
  void read_slope_map(std::vector<ir::SlopeMapEntry>& map);
  // `normal_map { [v NORMAL_BODY] ... }` after its keyword; false if an entry used a feature povc
  // lacks (recorded in `unsupported`). normal_nesting_: how deeply normals hold normals.
  bool read_normal_map(std::vector<NormalValue::Entry>& map, std::optional<Unsupported>& unsupported);
  int normal_nesting_ = 0;
  void read_interior_body(const Tok& open, InteriorValue& target, std::optional<Unsupported>& unsupported);
  // The body of material { ... } after its '{': its textures layered over `texture` (an object's
  // so far; `has_texture` says if it has one), its interior changing `interior`, its transforms
  // moving the texture, as POV-Ray's Parse_Material does.
  void read_material_body(const Tok& open, TextureValue& texture, bool& has_texture, InteriorValue& interior,
                          std::optional<Unsupported>& unsupported);
  // A transform item at the read position (translate, rotate, scale, matrix, transform), if any.
  std::optional<Xform> read_transform_item();
  std::optional<LightValue> read_light(std::optional<Unsupported>& unsupported);
  std::optional<CameraSpec> read_camera(std::optional<Unsupported>& unsupported);

  const CompileOptions& options() const { return options_; }
  const std::vector<std::filesystem::path>& inputs() const { return inputs_; }
  // A data file the scene names (a height_field's image), found as #include finds files and
  // recorded as an input; an error at `where` listing the folders tried if it is nowhere.
  std::filesystem::path find_input(const std::string& name, SourceRange where, std::string_view what);
  // The file being read (an include file's path inside it), and a further file the scene reads.
  const std::string& current_file() const { return diags_.file(frames_.back().file->file).path(); }
  void add_input(const std::filesystem::path& p) { inputs_.push_back(p); }
  double version() const { return version_; }
  // Whether a text's string is UTF-8 (`charset utf8` or `sys`) rather than ASCII, POV-Ray's default.
  bool utf8_strings() const { return utf8_strings_; }
  uint64_t expressions_replayed() const { return replayed_; }

 private:
  enum class FrameKind { Main, Include, Macro };
  struct Frame {
    std::shared_ptr<const ast::TokenFile> file;
    // The file's tokens and text, read at every token (file keeps them alive).
    const ast::Token* tokens = nullptr;
    const char* text = nullptr;
    uint32_t file_id = 0;  // the file's Diagnostics id
    uint32_t pos = 0;
    uint32_t end = 0;  // where the frame ends: its End token, or the macro's #end
    FrameKind kind = FrameKind::Main;
    size_t scopes = 0;    // the scope depth to go back to when it ends
    size_t controls = 0;  // the control stack's size when it began
    SourceRange site;     // the #include or the macro call
    const MacroDef* macro = nullptr;
  };
  struct Control {
    enum Kind { While, For, Switch, Macro } kind = While;
    size_t frame = 0;
    uint32_t opener = 0;  // the #while, #for or #switch token
    uint32_t body = 0;    // #for: the first token of its body
    std::string var;      // #for: the loop variable
    double last = 0, step = 1;
  };

  // The stream.
  // The token at the read position when reading it needs no directive run and no frame ended
  // (nearly always); else null, and peek() does the rest.
  const ast::Token* plain() const {
    const Frame& f = frames_.back();
    if (f.pos >= f.end) return nullptr;
    const ast::Token* t = &f.tokens[f.pos];
    return t->kind == ast::TokenKind::Directive ? nullptr : t;
  }
  // A frame over `file`, its cached pointers set.
  static Frame frame_over(std::shared_ptr<const ast::TokenFile> file) {
    Frame f;
    f.tokens = file->tokens.data();
    f.text = file->source->text().data();
    f.file_id = file->file;
    f.file = std::move(file);
    return f;
  }
  void pop_frame();
  // The directive token at the read position, taken without running it (its handler's first step).
  Tok take_directive();
  const ast::Token& at() const;
  Tok make_tok(const Frame& f, uint32_t index) const { return make_tok(f, f.file->tokens[index]); }
  static Tok make_tok(const Frame& f, const ast::Token& t) {
    // Each member written once: a token is made at every step of the reader.
    return Tok{t.kind,
               t.id,
               t.number,
               {f.file_id, t.begin, t.end},
               std::string_view(f.text + t.begin, t.end - t.begin),
               t.kind == ast::TokenKind::String ? &f.file->strings[t.link] : nullptr};
  }
  void run_directive();
  void run_if(uint16_t d);
  void run_else_reached();
  void run_while();
  void run_for();
  void run_end();
  void run_switch();
  void run_switch_clause_reached();
  void run_break();
  void run_macro_definition();
  void run_include();
  void run_declare(bool local);
  void run_undef();
  void run_version();
  void run_message(uint16_t d);
  void run_default();
  void run_fopen();
  void run_fclose();
  void run_read();
  void run_write();
  // Jumps the current frame to token `index`.
  void jump(uint32_t index) { frames_.back().pos = index; }
  uint32_t end_of(uint32_t index) const;
  // The clause of an #if, #ifdef or #ifndef at `index` is taken or passed over.
  void enter_if_chain(uint32_t index);
  bool ifdef_condition();

  // Macros, arrays, transforms.
  void call_macro(const Tok& name, const MacroDef& macro);
  Symbol read_array();
  void read_array_items(ArrayValue& array, size_t dim, size_t& index);
  // `transform { ... }` or `transform NAME` after the `transform` keyword.
  Xform read_transform_block();

  // Statements (scene.cpp).
  // Reads one statement (and the directives before it); false at the end of the input.
  bool statement();
  void object_statement(std::optional<Unsupported>& unsupported);
  // CSG (csg.cpp): a union, merge, intersection or difference after its '{'; clipped_by's block.
  std::optional<ObjectValue> read_csg(const Tok& keyword, const Tok& open,
                                      std::optional<Unsupported>& unsupported);
  void read_clipped_by(ObjectValue& o, std::optional<Unsupported>& unsupported);
  void read_bounded_by(ObjectValue& o, std::optional<Unsupported>& unsupported);
  // The objects of a clipped_by or bounded_by block after its '{' (and through its '}').
  std::vector<ObjectValue> read_bound_clip(const ObjectValue& o, const Tok& open, std::string_view block,
                                           std::optional<Unsupported>& unsupported);
  // What a CSG object's children take from it when they have none of their own.
  struct Inherited {
    const TextureValue* texture = nullptr;
    const InteriorValue* interior = nullptr;
    bool no_shadow = false;
    uint8_t flags = 0;
    // A top-level union's interior: the first child placed with it, whose medium the others
    // share (as POV-Ray's children share their union's interior); null where none is shared.
    std::optional<uint32_t>* medium = nullptr;
    bool in_csg = false;  // below a CSG object (a bounded_by there is kept, as in POV-Ray)
  };
  static bool keeps_bounds(const ObjectValue& v, const Inherited& from, bool part);
  struct Placed {
    uint32_t index;  // in the IR's objects
    double ior;      // of its medium
  };
  // Places an object (a tree of them, for CSG) in `to`, under `parent`'s transform; `part`: a
  // CSG node's child, `flip`: inverted by a difference. Its lights too, if `with_lights`.
  std::optional<Placed> place(SceneBuilder& to, const ObjectValue& v, const Xform& parent,
                              const Inherited& from, bool part, bool flip, int depth, bool with_lights);
  const TextureValue& world_texture(const ObjectValue& v, const Xform& parent, const Inherited& from,
                                    TextureValue& storage);
  // Records that the object placed at `index` takes its union's medium, if it does.
  void share_medium(SceneBuilder& to, uint32_t index, const ObjectValue& v, const Inherited& from);
  // A top-level object, with the default texture where it has none.
  void place_object(const ObjectValue& v);
  // An object read at the top of the scene (or a light's looks_like), placed in it.
  void add_scene_object(std::optional<ObjectValue> obj);
  void recover(size_t frames, size_t scopes, size_t controls, uint32_t start, uint32_t unused);
  void report_unsupported(const Unsupported& u);
  void add_light(const LightValue& light);
  // The range checks of what reaches the tracer (ranges.cpp): an object too large to trace is
  // left out with a warning; a surface value too large is held within range with a warning.
  bool object_in_range(const ObjectValue& o);
  // A light past the bound is left out (false); a colour channel past it is held at it.
  bool light_in_range(ir::Light& light);
  void clamp_surface(TextureValue& texture, InteriorValue& interior, const SourceRange& where);
  void read_global_settings(std::optional<Unsupported>& unsupported);
  void read_background(std::optional<Unsupported>& unsupported);
  // The statements, and the values they read from their keyword on (nothing if one used a
  // feature povc lacks, recorded in `unsupported`).
  void read_sky_sphere(std::optional<Unsupported>& unsupported);
  void read_fog(std::optional<Unsupported>& unsupported);
  std::optional<SkySphereValue> read_sky_sphere_value(std::optional<Unsupported>& unsupported);
  std::optional<ir::Fog> read_fog_value(std::optional<Unsupported>& unsupported);
  bool read_fog_turbulence(const Tok& t, ir::Fog& fog);

  // Blocks (objects.cpp, surface.cpp).
  std::optional<ObjectValue> read_object_reference_or_inline(std::optional<Unsupported>& unsupported);
  // Reads an object's modifiers through its '}'; false if one of them had an error.
  bool read_object_modifiers(ObjectValue& o, const Tok& keyword, const Tok& open,
                             std::optional<Unsupported>& unsupported);
  std::span<const std::string_view> modifier_words(const Tok& keyword);
  bool shape_modifier(ObjectValue& o, const Tok& keyword, std::optional<Unsupported>& unsupported);
  bool object_modifier(ObjectValue& o, const Tok& keyword, const Tok& open,
                       std::span<const std::string_view> allowed, std::optional<Unsupported>& unsupported);
  // An item keyword the block's reader does not read itself: a later feature (recorded in
  // `unsupported`, and the rest of the block passed over: true), an item passed over (false),
  // or an error (the statement fails).
  bool other_item(Context context, std::string_view block, std::span<const std::string_view> allowed,
                  std::optional<Unsupported>& unsupported, const Tok* open = nullptr);
  static std::string belongs_hint(std::string_view word);
  Symbol* block_base(const Tok& name, Kind kind, std::optional<Unsupported>& unsupported);
  // The symbol of a name just read, or of the array element it starts (`A[i][j]`); null when
  // the name is not declared.
  Symbol* named(const Tok& name);
  // Reports "expected X but 'NAME' is Y" for an expression that is a name of another kind.
  [[noreturn]] void fail_other(const Expr& e, std::string_view expected);
  // "'NAME' cannot be used: it needs FEATURE ...", with a note where the feature is.
  [[noreturn]] void fail_unsupported_use(SourceRange use, std::string_view name, const Unsupported& u);
  bool optional_float_follows();
  bool macro_item(const Tok& t);
  void undeclared_base(const Tok& name, std::span<const std::string_view> items);
  bool starts_colour_item(const Tok& t);

  // Expressions (expr.cpp).
  Expr full_expression() { return cached_expression(Reading::Full); }
  Expr additive() { return cached_expression(Reading::Additive); }
  Expr full_expression_read();
  Expr additive_read();
  Expr logical(Expr left);
  Expr relational(Expr left);
  Expr term();
  Expr unary();
  Expr postfix();
  Expr primary();
  Expr identifier_value(const Tok& name);
  Expr builtin_call(const Tok& name);
  Expr colour_keyword_form(const Tok& kw);
  Expr vector_literal(const Tok& open);
  Expr binary(const Expr& l, uint16_t op, const Expr& r, SourceRange where);
  Value arithmetic(const Value& l, uint16_t op, const Value& r, SourceRange where) {
    // The commonest case, inline: a sum, difference or product of two floats (it cannot warn).
    if (l.size == 1 && r.size == 1 && l.kind == NumKind::Float && r.kind == NumKind::Float) {
      if (op == '+') return Value::of_float(l.c[0] + r.c[0]);
      if (op == '-') return Value::of_float(l.c[0] - r.c[0]);
      if (op == '*') return Value::of_float(l.c[0] * r.c[0]);
    }
    return arithmetic_general(l, op, r, where);
  }
  Value arithmetic_general(const Value& l, uint16_t op, const Value& r, SourceRange where);
  static Value colour_keyword_value(uint16_t id, const Value& v);
  // A built-in function's argument, read as its kind wants.
  struct ArgValue {
    Expr e;
    std::string name;  // a name argument as written
    Symbol* symbol = nullptr;
  };
  Expr apply_builtin(const Tok& name, std::span<const ArgValue> args, SourceRange where);
  // min_extent, max_extent, inside and trace of a CSG (or clipped) object, by the tracer.
  struct ObjectWorld;
  std::shared_ptr<ObjectWorld> object_world(const std::shared_ptr<const ObjectValue>& obj);
  Value csg_query(const Tok& name, const ObjectWorld& w, const Vec3& a, const Vec3& b,
                  const ArgValue* normal_target);
  std::shared_ptr<ObjectWorld> object_world_;
  // A function of numbers only (abs, rand, vdot ...) on its arguments' values and ranges;
  // nothing if `id` is not one.
  std::optional<Value> numeric_builtin(uint16_t id, std::span<const Value> args,
                                       std::span<const SourceRange> ranges, SourceRange where);
  std::optional<Value> builtin_constant(const Tok& t);
  enum class ElementUse { Read, Assign, Test };
  Symbol* array_element(Symbol& array, const Tok& name, ElementUse use);
  double number_of(const Expr& e, What what);

  // The expression cache (expr_cache.cpp): an expression read where tokens are read again (in a
  // loop or a macro) is recorded as it runs and replayed when it is read again.
  enum class Reading { Additive, Full };
  Expr cached_expression(Reading how);
  bool replay(const ExprTrace& trace, Expr& out);
  bool reads_repeat() const;
  void record_step(ExprTrace::Op op, uint16_t code = 0, uint32_t a = 0, uint32_t b = 0, uint32_t c = 0) {
    if (recording_) recording_->steps.push_back({op, code, a, b, c});
  }
  // What is being read cannot be replayed: a directive, a macro, a string, an array ...
  void record_unusable() {
    if (recording_) recording_->unusable = true;
  }
  void record_constant(const Value& v);
  void record_name(const Tok& name, const Value& v);
  void record_call(const Tok& name, std::span<const ArgValue> args, SourceRange where);
  FileTraces& traces_of(const std::shared_ptr<const ast::TokenFile>& file) {
    if (file.get() == last_traced_file_) return *last_traces_;
    return new_traces_of(file);
  }
  FileTraces& new_traces_of(const std::shared_ptr<const ast::TokenFile>& file);
  // The cached slot of the name written at token `index` of `file` (null until first looked up).
  Symbols::Slot*& token_slot(const std::shared_ptr<const ast::TokenFile>& file, uint32_t index);
  // The slot of the name `t`, the token at the read position (as peek() gave it), looked up once
  // per token.
  Symbols::Slot& slot_here(const Tok& t) {
    const Frame& f = frames_.back();
    return slot_of(&token_slot(f.file, f.pos), t.text);
  }
  // `*cached` if set, else the name's slot (then kept in `*cached`, if there is one).
  Symbols::Slot& slot_of(Symbols::Slot** cached, std::string_view name) {
    if (cached && *cached) return **cached;
    Symbols::Slot* slot = symbols_.slot_of(name);
    if (cached) *cached = slot;
    return *slot;
  }

  // Notes for the include and macro stack (innermost first).
  void add_context(Diagnostic& d) const;
  void count_error();

  const CompileOptions& options_;
  Diagnostics& diags_;
  SceneBuilder& out_;
  Symbols symbols_;
  builtins::RandomStreams random_;
  std::vector<Frame> frames_;
  std::vector<Control> controls_;
  SourceRange last_range_;
  std::optional<SourceRange> eof_reported_;  // the end of file already reported (fail_unclosed)
  double version_ = 3.62;                    // POV-Ray 3.7's version before any #version
  bool utf8_strings_ = false;                // global_settings { charset utf8 } (or sys)
  bool version_seen_ = false;
  bool jitter_warned_ = false;  // the area-light jitter warning is given once
  int expr_depth_ = 0;
  // What the value being read is meant to be ("a float", "a colour" ...), for the message when a
  // name of another kind stands there.
  std::string_view expected_ = "a value";
  // Where a use of a value povc cannot use yet is recorded while a statement or a declaration is
  // read (so that a declaration using one becomes one itself); null: such a use is an error.
  std::optional<Unsupported>* unsupported_sink_ = nullptr;
  struct SinkScope {
    Interpreter& in;
    std::optional<Unsupported>* saved;
    SinkScope(Interpreter& i, std::optional<Unsupported>& slot) : in(i), saved(i.unsupported_sink_) {
      in.unsupported_sink_ = &slot;
    }
    ~SinkScope() { in.unsupported_sink_ = saved; }
  };
  ExprTrace* recording_ = nullptr;
  std::unordered_map<const ast::TokenFile*, FileTraces> traces_;
  const ast::TokenFile* last_traced_file_ = nullptr;
  FileTraces* last_traces_ = nullptr;
  std::vector<Value> replay_stack_;
  std::vector<const Value*> replay_names_;
  // apply_builtin's arguments as numeric_builtin takes them.
  std::vector<Value> call_values_;
  std::vector<SourceRange> call_ranges_;
  uint64_t replayed_ = 0;
  int in_while_condition_ = 0;
  uint64_t loop_steps_ = 0;
  size_t errors_ = 0;
  bool stopped_ = false;

  // Include files, lexed once each, by their resolved path.
  std::unordered_map<std::string, std::shared_ptr<const ast::TokenFile>> includes_;
  // A file opened by #fopen: for reading, its text lexed (POV-Ray reads literals and commas);
  // for writing, the stream, which is closed (and the file complete) at #fclose or the end.
  struct OpenFile {
    std::string path;
    bool writing = false;
    std::shared_ptr<const ast::TokenFile> tokens;
    uint32_t pos = 0;
    std::unique_ptr<std::ofstream> out;
  };
  std::unordered_map<std::string, OpenFile> open_files_;
  std::optional<SourceRange> camera_range_;
  std::vector<std::filesystem::path> inputs_;  // the files read, for CompileResult::inputs
  TextureValue default_texture_;               // #default's
};

}  // namespace povc::lower
