// SPDX-License-Identifier: GPL-3.0-or-later
//- The range checks used with Dictionary::get, with the words of their error messages.
#include "dictionary/Dictionary.hpp"

#include <sstream>

namespace mps
{
Check<double> positive() { return {[](const double& x) { return x > 0; }, "a number > 0"}; }
Check<double> nonNegative()
{
    return {[](const double& x) { return x >= 0; }, "a number >= 0"};
}
Check<double> openInterval(double low, double high)
{
    std::ostringstream text;
    text << "a number in (" << low << ", " << high << ")";
    return {[=](const double& x) { return x > low && x < high; }, text.str()};
}
Check<double> halfOpenInterval(double low, double high)
{
    std::ostringstream text;
    text << "a number in [" << low << ", " << high << ")";
    return {[=](const double& x) { return x >= low && x < high; }, text.str()};
}
Check<double> leftOpenInterval(double low, double high)
{
    std::ostringstream text;
    text << "a number in (" << low << ", " << high << "]";
    return {[=](const double& x) { return x > low && x <= high; }, text.str()};
}
Check<double> closedInterval(double low, double high)
{
    std::ostringstream text;
    text << "a number in [" << low << ", " << high << "]";
    return {[=](const double& x) { return x >= low && x <= high; }, text.str()};
}
Check<double> atLeast(double low)
{
    std::ostringstream text;
    text << "a number >= " << low;
    return {[=](const double& x) { return x >= low; }, text.str()};
}
Check<int> positiveInteger() { return {[](const int& x) { return x > 0; }, "an integer > 0"}; }
Check<int> nonNegativeInteger()
{
    return {[](const int& x) { return x >= 0; }, "an integer >= 0"};
}
} // namespace mps
