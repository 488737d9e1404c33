// ast::Optional<T>: an optional item kept behind one pointer. A finish has eleven optional
// items and a scene may have 200,000 finishes: std::optional would store every absent item at
// full size, this stores 8 bytes. Same interface as std::optional where the AST uses it.
#pragma once

#include <new>
#include <optional>
#include <utility>

#include "ast/node_pool.h"

namespace povc::ast {

template <typename T>
class Optional {
 public:
  Optional() = default;
  Optional(std::nullopt_t) {}
  Optional(T value) : p_(make(std::move(value))) {}
  Optional(Optional&& o) noexcept : p_(std::exchange(o.p_, nullptr)) {}
  Optional(const Optional& o) : p_(o.p_ ? make(*o.p_) : nullptr) {}
  ~Optional() { reset(); }

  Optional& operator=(Optional&& o) noexcept {
    if (this != &o) {
      reset();
      p_ = std::exchange(o.p_, nullptr);
    }
    return *this;
  }
  Optional& operator=(const Optional& o) {
    if (this != &o) *this = Optional(o);
    return *this;
  }
  Optional& operator=(T value) {
    reset();
    p_ = make(std::move(value));
    return *this;
  }
  Optional& operator=(std::nullopt_t) {
    reset();
    return *this;
  }

  explicit operator bool() const { return p_ != nullptr; }
  bool has_value() const { return p_ != nullptr; }
  T& operator*() { return *p_; }
  const T& operator*() const { return *p_; }
  T* operator->() { return p_; }
  const T* operator->() const { return p_; }
  T& value() {
    if (!p_) throw std::bad_optional_access();
    return *p_;
  }
  const T& value() const {
    if (!p_) throw std::bad_optional_access();
    return *p_;
  }
  template <typename... Args>
  T& emplace(Args&&... args) {
    reset();
    p_ = make(T{std::forward<Args>(args)...});
    return *p_;
  }
  void reset() {
    if (p_) {
      p_->~T();
      pool_free(p_, sizeof(T));
      p_ = nullptr;
    }
  }

 private:
  template <typename U>
  static T* make(U&& value) {
    return new (pool_allocate(sizeof(T))) T(std::forward<U>(value));
  }

  T* p_ = nullptr;
};

}  // namespace povc::ast
