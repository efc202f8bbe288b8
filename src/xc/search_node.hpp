#pragma once
/** One node of the XC branch and bound: a box-tree node per turnpoint range, the types still
 *  alive in it and its bound; the flight kinds grouped by how many ranges their nodes hold. */
#include <cstdint>

#include "xc/rules.hpp"

namespace optiline::xc {

/** Node families: three ranges (open distance, triangles, FAI out-and-return: start, turnpoint,
 *  finish) or two (two-turnpoint out-and-return). */
enum Family : std::uint8_t { kFamilyTriple = 0, kFamilyOar2 = 1, kFamilyOar1 = 2 };

/** The family a flight kind's nodes belong to. */
inline Family family_of(FlightKind k) noexcept {
  switch (k) {
    case FlightKind::kOutAndReturn2:
      return kFamilyOar2;
    case FlightKind::kOutAndReturn1:
      return kFamilyOar1;
    default:
      return kFamilyTriple;
  }
}

/** One branch-and-bound node: a tree node per turnpoint range (OAR2 uses two). */
struct BBNode {
  double key = 0;  ///< best bound over the types still alive here, points
  std::int32_t r[3] = {1, 1, 1};
  std::uint16_t alive = 0;  ///< bit t: type t may still beat its incumbent here
  std::uint8_t family = 0;
};

/** Turnpoint ranges a node of this family holds. */
inline int ranges(const BBNode& n) noexcept { return n.family == kFamilyOar2 ? 2 : 3; }

/** Heap order: the node with the largest bound first. */
struct KeyLess {
  bool operator()(const BBNode& a, const BBNode& b) const noexcept { return a.key < b.key; }
};

}  // namespace optiline::xc
