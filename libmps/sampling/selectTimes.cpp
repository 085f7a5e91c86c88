// SPDX-License-Identifier: GPL-3.0-or-later
#include "sampling/selectTimes.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <algorithm>
#include <limits>
#include <sstream>

namespace mps
{
namespace
{
double parseBound(const std::string& text, double open, const std::string& range)
{
    if (text.empty())
    {
        return open;
    }
    std::size_t used = 0;
    double value = 0;
    try
    {
        value = std::stod(text, &used);
    }
    catch (const std::exception&)
    {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(value))
    {
        throw InputError("-time", "'" + range + "': expected a time or a range a:b, a:, :b");
    }
    return value;
}
} // namespace

std::vector<double> selectTimes(const std::vector<double>& times, bool latestOnly,
                                const std::optional<std::string>& ranges)
{
    if (times.empty())
    {
        throw InputError("", "no time folder with a particles.vtu");
    }
    if (latestOnly)
    {
        return {times.back()};
    }
    if (!ranges)
    {
        return times;
    }
    std::vector<char> chosen(times.size(), 0);
    std::stringstream list(*ranges);
    std::string range;
    while (std::getline(list, range, ','))
    {
        const auto colon = range.find(':');
        const double inf = std::numeric_limits<double>::infinity();
        const double low = parseBound(range.substr(0, colon), -inf, range);
        const double high =
            colon == std::string::npos ? low : parseBound(range.substr(colon + 1), inf, range);
        //- Folder names carry 8 significant digits: match a single time to that precision.
        const auto scale = [](double t) { return std::isfinite(t) ? std::abs(t) : 0.0; };
        const double slack = 1e-8 * std::max({1.0, scale(low), scale(high)});
        bool any = false;
        for (std::size_t k = 0; k < times.size(); ++k)
        {
            if (times[k] >= low - slack && times[k] <= high + slack)
            {
                chosen[k] = any = true;
            }
        }
        if (!any)
        {
            throw InputError("-time", "'" + range + "' selects no time folder");
        }
    }
    std::vector<double> selected;
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        if (chosen[k])
        {
            selected.push_back(times[k]);
        }
    }
    return selected;
}
} // namespace mps
