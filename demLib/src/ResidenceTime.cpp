#include "demLib/ResidenceTime.hpp"

#include "demLib/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem
{

double quantileOfSorted(const std::vector<double>& sorted, double q)
{
    if (!(q >= 0 && q <= 1))
    {
        throw ParameterError("quantile", "must be between 0 and 1");
    }
    if (sorted.empty())
    {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const double h = double(sorted.size() - 1) * q;
    const std::size_t j = std::size_t(std::floor(h));
    if (j + 1 >= sorted.size())
    {
        return sorted.back();
    }
    return sorted[j] + (h - double(j)) * (sorted[j + 1] - sorted[j]);
}

ResidenceStatistics residenceStatistics(std::vector<double> times, const std::vector<double>& quantiles)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    ResidenceStatistics s;
    s.count = long(times.size());
    std::sort(times.begin(), times.end());
    for (double q : quantiles)
    {
        s.quantiles.push_back(quantileOfSorted(times, q));
    }
    if (times.empty())
    {
        s.mean = s.standardDeviation = s.min = s.max = nan;
        return s;
    }
    double sum = 0;
    for (double t : times)
    {
        sum += t;
    }
    s.mean = sum / double(times.size());
    double ss = 0;
    for (double t : times)
    {
        ss += (t - s.mean) * (t - s.mean);
    }
    s.standardDeviation = times.size() > 1 ? std::sqrt(ss / double(times.size() - 1)) : 0;
    s.min = times.front();
    s.max = times.back();
    return s;
}

std::vector<double> residenceTimes(const std::vector<ExitEvent>& exits, int group,
    const std::unordered_map<std::int64_t, double>& fedAt, long& unknown)
{
    std::vector<double> times;
    unknown = 0;
    for (const ExitEvent& e : exits)
    {
        if (e.group != group)
        {
            continue;
        }
        const auto it = fedAt.find(e.id);
        if (it == fedAt.end())
        {
            ++unknown;
            continue;
        }
        times.push_back(e.time - it->second);
    }
    return times;
}

} // namespace dem
