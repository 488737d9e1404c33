// The expression cache (lower/expr_trace.h): recording an expression as the reader computes it,
// and replaying the recording when the same tokens are read again.
#include "grammar/keywords.h"
#include "lower/interp.h"

namespace povc::lower {

bool Interpreter::reads_repeat() const {
  if (in_while_condition_ > 0) return true;
  for (const Control& c : controls_)
    if (c.kind == Control::While || c.kind == Control::For || c.kind == Control::Macro) return true;
  return false;
}

FileTraces& Interpreter::new_traces_of(const std::shared_ptr<const ast::TokenFile>& file) {
  FileTraces& t = traces_[file.get()];  // references into the map stay valid as it grows
  if (!t.file) {
    t.file = file;
    t.slot.assign(file->tokens.size() * 2, 0);
  }
  last_traced_file_ = file.get();
  last_traces_ = &t;
  return t;
}

Symbols::Slot*& Interpreter::token_slot(const std::shared_ptr<const ast::TokenFile>& file, uint32_t index) {
  FileTraces& t = traces_of(file);
  if (t.names.empty()) t.names.assign(file->tokens.size(), nullptr);
  return t.names[index];
}

Interpreter::Expr Interpreter::cached_expression(Reading how) {
  // One result for every path, so that a replay writes it in place (no Expr moved).
  Expr out;
  auto read = [&] { out = how == Reading::Full ? full_expression_read() : additive_read(); };
  // Only where the same tokens are likely read again: elsewhere a recording is wasted work.
  if (recording_ || !options_.expression_cache || !plain() || !reads_repeat()) {
    read();
    return out;
  }
  const size_t frames = frames_.size();
  const uint32_t start = frames_.back().pos;
  FileTraces& traces = traces_of(frames_.back().file);
  int32_t& slot = traces.slot[size_t{start} * 2 + (how == Reading::Full ? 1 : 0)];
  if (slot > 0) {
    if (replay(traces.traces[static_cast<size_t>(slot - 1)], out)) {
      ++replayed_;
      return out;
    }
    read();  // a name changed its kind: this once, the tokens are read
    return out;
  }
  if (slot < 0) {
    read();
    return out;
  }

  ExprTrace trace;
  const size_t diagnostics = diags_.all().size();
  recording_ = &trace;
  try {
    read();
  } catch (...) {
    recording_ = nullptr;
    slot = -1;
    throw;
  }
  recording_ = nullptr;
  // A replay gives a number and stays in the frame; what warned is read again to warn again.
  const bool replayable = !trace.unusable && !out.is_string && !out.other && frames_.size() == frames &&
                          frames_.back().file == traces.file && frames_.back().pos > start &&
                          diags_.all().size() == diagnostics;
  if (!replayable) {
    slot = -1;
    return out;
  }
  trace.end = frames_.back().pos;
  trace.range = out.range;
  trace.last = last_range_;
  int held = 0;
  for (const ExprTrace::Step& s : trace.steps) {
    switch (s.op) {
      case ExprTrace::Op::Constant:
      case ExprTrace::Op::Name: ++held; break;
      case ExprTrace::Op::Arith:
      case ExprTrace::Op::Logical: --held; break;
      case ExprTrace::Op::Vector: held -= static_cast<int>(s.a) - 1; break;
      case ExprTrace::Op::Call: held -= static_cast<int>(s.b) - 1; break;
      default: break;
    }
    trace.depth = std::max(trace.depth, held);
  }
  traces.traces.push_back(std::move(trace));
  slot = static_cast<int32_t>(traces.traces.size());
  return out;
}

void Interpreter::record_constant(const Value& v) {
  if (!recording_) return;
  recording_->constants.push_back(v);
  record_step(ExprTrace::Op::Constant, 0, static_cast<uint32_t>(recording_->constants.size() - 1));
}

void Interpreter::record_name(const Tok& name, const Value& v) {
  if (!recording_) return;
  recording_->names.push_back({symbols_.slot(name.text), v.kind, v.size});
  record_step(ExprTrace::Op::Name, 0, static_cast<uint32_t>(recording_->names.size() - 1));
}

void Interpreter::record_call(const Tok& name, std::span<const ArgValue> args, SourceRange where) {
  if (!recording_) return;
  // Functions of numbers only: a name, an object or a string argument is read again each time.
  for (const ArgValue& a : args) {
    if (a.e.is_string || a.e.other || a.symbol || !a.name.empty()) {
      record_unusable();
      return;
    }
  }
  std::vector<SourceRange>& ranges = recording_->ranges;
  const auto first = static_cast<uint32_t>(ranges.size());
  for (const ArgValue& a : args) ranges.push_back(a.e.range);
  ranges.push_back(where);
  record_step(ExprTrace::Op::Call, name.id, 0, static_cast<uint32_t>(args.size()), first);
}

bool Interpreter::replay(const ExprTrace& trace, Expr& out) {
  // Every name first: a replay either runs whole or not at all.
  replay_names_.resize(trace.names.size());
  for (size_t i = 0; i < trace.names.size(); ++i) {
    const ExprTrace::NameUse& use = trace.names[i];
    const Symbol* s = symbols_.find(use.slot);
    if (!s || (s->kind != Kind::Float && s->kind != Kind::Vector && s->kind != Kind::Colour)) return false;
    const Value& v = std::get<Value>(s->value);
    if (v.kind != use.kind || v.size != use.size) return false;
    replay_names_[i] = &v;
  }
  // The read position is past the expression before anything can fail, as after reading it.
  frames_.back().pos = trace.end;
  last_range_ = trace.last;
  if (replay_stack_.size() < static_cast<size_t>(trace.depth))
    replay_stack_.resize(static_cast<size_t>(trace.depth));
  Value* stack = replay_stack_.data();
  size_t top = 0;
  const uint32_t file = trace.range.file;
  for (const ExprTrace::Step& s : trace.steps) {
    switch (s.op) {
      case ExprTrace::Op::Constant: stack[top++] = trace.constants[s.a]; break;
      case ExprTrace::Op::Name: stack[top++] = *replay_names_[s.a]; break;
      case ExprTrace::Op::Negate: {
        Value& v = stack[top - 1];
        for (int i = 0; i < v.size; ++i) v.c[static_cast<size_t>(i)] = -v.c[static_cast<size_t>(i)];
        break;
      }
      case ExprTrace::Op::Not: {
        Value& v = stack[top - 1];
        for (int i = 0; i < v.size; ++i)
          v.c[static_cast<size_t>(i)] = to_bool(v.c[static_cast<size_t>(i)]) ? 0.0 : 1.0;
        break;
      }
      case ExprTrace::Op::Arith: {
        --top;
        stack[top - 1] = arithmetic(stack[top - 1], s.code, stack[top], {file, s.a, s.b});
        break;
      }
      case ExprTrace::Op::Logical: {
        --top;
        const bool a = to_bool(stack[top - 1].c[0]), b = to_bool(stack[top].c[0]);
        stack[top - 1] = Value::of_float(s.code == '&' ? (a && b) : (a || b));
        break;
      }
      case ExprTrace::Op::Member: {
        Value& v = stack[top - 1];
        v = Value::of_float(s.a == ExprTrace::kGrey ? 0.297 * v.c[0] + 0.589 * v.c[1] + 0.114 * v.c[2]
                                                    : v.c[s.a]);
        break;
      }
      case ExprTrace::Op::Vector: {
        top -= s.a;
        Value v;
        v.kind = NumKind::Vector;
        v.size = static_cast<int>(s.a);
        for (size_t i = 0; i < s.a; ++i) v.c[i] = stack[top + i].c[0];
        stack[top++] = v;
        break;
      }
      case ExprTrace::Op::ColourForm: stack[top - 1] = colour_keyword_value(s.code, stack[top - 1]); break;
      case ExprTrace::Op::Call: {
        // A recorded call is of a function of numbers only (record_call).
        top -= s.b;
        stack[top] = *numeric_builtin(s.code, std::span(stack + top, s.b), std::span(&trace.ranges[s.c], s.b),
                                      trace.ranges[s.c + s.b]);
        ++top;
        break;
      }
    }
  }
  out.num = stack[0];
  out.range = trace.range;
  return true;
}

}  // namespace povc::lower
