#pragma once
/// The check of a block's per-context cache: whether the values it was computed from are
/// the ones it is asked for now.

namespace rled {

/// Whether a[0..n) == b[0..n) element by element, stopping at the first difference (a NaN
/// never matches, so a cache is never served for it). Cheaper than forming a key vector
/// and comparing it whole: most checks differ in their first element (a new time or
/// state), and a match reads each value once.
inline bool SameValues(const double* a, const double* b, int n) {
  for (int i = 0; i < n; ++i) {
    if (!(a[i] == b[i])) return false;
  }
  return true;
}

}  // namespace rled
