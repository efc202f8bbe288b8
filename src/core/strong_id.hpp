#pragma once
/** A strong typedef for an index (OSRM's `Alias<From, Tag>`, include/util/alias.hpp): a row and
 *  a column, or a fix and a claimed point, are both integers, and a signature where two kinds
 *  meet takes them as distinct types so a swapped pair does not compile. Explicit to make and
 *  to read (value()); compares and increments like the integer, nothing else. */
#include <compare>
#include <cstddef>

namespace optiline::core {

template <typename Tag, typename T = int>
class StrongId {
 public:
  using value_type = T;
  constexpr StrongId() = default;
  constexpr explicit StrongId(T value) noexcept : value_(value) {}
  /** The plain index. */
  constexpr T value() const noexcept { return value_; }
  /** The index as a container subscript (the caller knows it is >= 0). */
  constexpr std::size_t at() const noexcept { return static_cast<std::size_t>(value_); }
  constexpr auto operator<=>(const StrongId&) const = default;
  constexpr StrongId& operator++() noexcept {
    ++value_;
    return *this;
  }
  constexpr StrongId& operator--() noexcept {
    --value_;
    return *this;
  }

 private:
  T value_{};
};

}  // namespace optiline::core
