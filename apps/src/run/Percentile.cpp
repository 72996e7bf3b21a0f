#include <gbaram_apps/run/Percentile.h>

#include <algorithm>
#include <cstddef>

namespace gbaram_apps
{
double percentile(std::vector<double> v, double q)
{
	if (v.empty()) return 0;
	const std::size_t k = std::min(
		v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
	std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
	return v[k];
}

}  // namespace gbaram_apps
