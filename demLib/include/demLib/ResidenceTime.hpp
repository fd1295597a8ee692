#pragma once
/// Residence times of the particles that passed a bed: from the time each
/// was fed to the time it left through the exit plane, by id; their
/// distribution's mean, standard deviation and quantiles.

#include "demLib/System.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace dem
{

/// The q-quantile (0 <= q <= 1) of values sorted in increasing order,
/// linear between order statistics (Hyndman and Fan's type 7, R's and
/// numpy's default): with h = (n - 1) q and j = floor(h), x_j + (h - j)
/// (x_{j+1} - x_j); nan for no values. Throws ParameterError for q outside
/// [0, 1].
double quantileOfSorted(const std::vector<double>& sorted, double q);

/// The distribution of a set of residence times (s): count, mean, the
/// sample standard deviation (n - 1; 0 for one value), the extremes and
/// the quantiles asked for, in their order; nan where there are no values.
struct ResidenceStatistics
{
    long count = 0;
    double mean = 0;
    double standardDeviation = 0;
    double min = 0;
    double max = 0;
    std::vector<double> quantiles;
};

ResidenceStatistics residenceStatistics(std::vector<double> times, const std::vector<double>& quantiles);

/// The residence times (exit time - feed time, s) of the exits of group
/// whose feed time is known (fedAt by id), in the order of the exits;
/// unknown counts the exits of the group without one (particles present
/// before the feed, or fed before the record began).
std::vector<double> residenceTimes(const std::vector<ExitEvent>& exits, int group,
    const std::unordered_map<std::int64_t, double>& fedAt, long& unknown);

} // namespace dem
