// Which objects a ray is inside, for refraction (docs/SEMANTICS.md, Transmission and refraction). The
// medium is tracked by the order surfaces are crossed, not by geometry. Fixed capacity, copied by
// value into each child ray: no allocation per ray.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace povc::trace {

class InteriorStack {
 public:
  static constexpr int kCapacity = 32;

  bool empty() const { return size_ == 0; }
  int size() const { return size_; }
  uint32_t top() const { return items_[size_ - 1]; }
  uint32_t operator[](int k) const { return items_[k]; }

  bool contains(uint32_t object) const {
    for (int k = 0; k < size_; ++k)
      if (items_[k] == object) return true;
    return false;
  }
  // Beyond the capacity an entry is dropped: the ray is then taken to be outside that object.
  void push(uint32_t object) {
    if (size_ < kCapacity) items_[size_++] = object;
  }
  bool remove(uint32_t object) {
    for (int k = size_ - 1; k >= 0; --k) {
      if (items_[k] != object) continue;
      for (int m = k; m + 1 < size_; ++m) items_[m] = items_[m + 1];
      --size_;
      return true;
    }
    return false;
  }

  // The ior of `object`'s interior over that of the medium the ray is in, as POV-Ray's fresnel
  // reflection takes it (ComputeRelativeIOR): inverted when the ray is inside the object.
  double relative_ior(uint32_t object, std::span<const double> ior) const {
    if (empty()) return ior[object];
    if (contains(object)) return size_ == 1 ? 1.0 / ior[object] : ior[top()] / ior[object];
    return ior[object] / ior[top()];
  }

  // A ray crosses the surface of `object`: updates the stack and returns the ratio eta of the
  // indices of refraction (from / to). ior[k] is object k's index of refraction.
  //   empty             -> enter, eta = 1 / ior_O
  //   O on top          -> leave, eta = ior_O / ior of the new top (1 if none)
  //   O deeper inside   -> leave it, eta = 1 (an overlap of two objects)
  //   otherwise         -> enter, eta = ior_top / ior_O
  double cross(uint32_t object, std::span<const double> ior) {
    const double ior_o = ior[object];
    if (empty()) {
      push(object);
      return 1.0 / ior_o;
    }
    if (top() == object) {
      --size_;
      return ior_o / (empty() ? 1.0 : ior[top()]);
    }
    if (remove(object)) return 1.0;
    const double eta = ior[top()] / ior_o;
    push(object);
    return eta;
  }

 private:
  std::array<uint32_t, kCapacity> items_{};
  int size_ = 0;
};

}  // namespace povc::trace
