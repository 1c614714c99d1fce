#pragma once

namespace rmpd {

/** Calls `visit(i)` for i in [first, last] from the middle outwards, alternately below and above it
 * (the order of the paper's bidirectional local planner), until `visit` returns false. Returns false
 * when it did, true when every index was visited. */
template <typename Visit>
bool visitMiddleOut(int first, int last, Visit&& visit) {
  const int middle = first + (last - first) / 2;
  for (int offset = 0; offset <= last - first; ++offset) {
    for (int side : {-1, 1}) {
      if (offset == 0 && side == 1) continue;
      const int i = middle + side * offset;
      if (i < first || i > last) continue;
      if (!visit(i)) return false;
    }
  }
  return true;
}

}  // namespace rmpd
