// Interleaved timing of our code and a peer's, shared by the benchmarks.
//
// The speed of this virtual machine drifts (single runs of the same code vary widely
// within seconds), which moves a best-of-N time measured before the peer's block and
// so the ratio of the two. Here the two sides run alternately, one run each per pair:
// the ratio of the two sides' best times over these interleaved runs (both had the
// same chances of a fast moment), and the median and range of the pairs' own ratios.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

namespace slv::bench {

struct PairedRatio {
  double median = 0, lo = 0, hi = 0;  // of the pairs' ratios (peer time / ours)
  double of_bests = 0;                // best peer time / our best time, over the same runs
};

// time_one(f): the time of one run of f, in any unit (the ratios do not depend on it).
template <class TimeOne>
PairedRatio interleaved_ratio(TimeOne&& time_one, const std::function<void()>& ours,
                              const std::function<void()>& peer, int pairs) {
  std::vector<double> r;
  double best_ours = 1e300, best_peer = 1e300;
  for (int i = 0; i < pairs; ++i) {
    const double a = time_one(ours), b = time_one(peer);
    r.push_back(b / a);
    best_ours = std::min(best_ours, a);
    best_peer = std::min(best_peer, b);
  }
  std::sort(r.begin(), r.end());
  return {r[r.size() / 2], r.front(), r.back(), best_peer / best_ours};
}

}  // namespace slv::bench
