/* gbaram_apps — the per-scan timing statistic of the run summaries. */
#pragma once

#include <vector>

namespace gbaram_apps
{
/** The q-quantile of `v` (0 <= q <= 1) by the nearest rank
 * round(q * (n - 1)) of the sorted values; 0 for an empty vector. */
double percentile(std::vector<double> v, double q);

}  // namespace gbaram_apps
