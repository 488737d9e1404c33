// `overloaded{lambda...}`: one visitor from several lambdas, for std::visit over the AST's
// variants (and any other).
#pragma once

namespace povc {

template <class... F>
struct overloaded : F... {
  using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

}  // namespace povc
