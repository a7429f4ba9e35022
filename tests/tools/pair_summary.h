#pragma once
// The last line the measure tools print: the figure of every consecutive frame pair summed up.
#include <algorithm>
#include <cstdio>
#include <vector>

namespace inkline::test {

/// "pairs N  mean M  median D  min A  max B" of the shares (one per frame pair; not empty).
inline void print_pair_summary(const std::vector<double>& shares) {
  std::vector<double> sorted = shares;
  std::sort(sorted.begin(), sorted.end());
  double mean = 0.0;
  for (double s : shares) mean += s / double(shares.size());
  std::printf("pairs %zu\tmean %.4f\tmedian %.4f\tmin %.4f\tmax %.4f\n", shares.size(), mean,
              sorted[sorted.size() / 2], sorted.front(), sorted.back());
}

}  // namespace inkline::test
