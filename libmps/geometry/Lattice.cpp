// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/Lattice.hpp"

#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"

#include <cmath>
#include <vector>

namespace mps
{
namespace
{
//- How far a face may sit off its lattice plane, in units of l0: enough for decimal input
//  such as 0.584 = 80 * 0.0073, far too little to hide a face that is really off the lattice.
constexpr Scalar snapTolerance = 0.01;

std::string number(Scalar x) { return format("%.10g", x); }
} // namespace

bool IndexBox::contains(const LatticeIndex& index) const
{
    for (int axis = 0; axis < 3; ++axis)
    {
        if (index[axis] < lo[axis] || index[axis] > hi[axis])
        {
            return false;
        }
    }
    return true;
}

std::size_t IndexBox::count() const
{
    std::size_t n = 1;
    for (int axis = 0; axis < 3; ++axis)
    {
        n *= hi[axis] < lo[axis] ? 0 : static_cast<std::size_t>(hi[axis] - lo[axis] + 1);
    }
    return n;
}

const char* axisName(int axis)
{
    static const char* names[] = {"x", "y", "z"};
    return names[axis];
}

Lattice::Lattice(int dimension, Scalar spacing, const Vector& origin)
    : dimension_(dimension), spacing_(spacing), origin_(origin)
{
}

Lattice Lattice::read(const Dictionary& dict)
{
    const Check<int> twoOrThree{[](const int& d) { return d == 2 || d == 3; }, "2 or 3"};
    const int dimension = dict.get<int>("dimension", twoOrThree);
    const Scalar spacing = dict.get<double>("spacing", positive());
    Lattice lattice(dimension, spacing, Vector::Zero());
    if (dict.found("origin"))
    {
        lattice.origin_ = lattice.readPoint(dict, "origin");
    }
    return lattice;
}

Vector Lattice::point(const LatticeIndex& index) const
{
    Vector x = origin_;
    for (int axis = 0; axis < dimension_; ++axis)
    {
        x[axis] += spacing_ * index[axis];
    }
    return x;
}

Vector Lattice::readPoint(const Dictionary& dict, const std::string& key) const
{
    const auto values = dict.get<std::vector<double>>(key);
    if (static_cast<int>(values.size()) != dimension_)
    {
        dict.error(key, std::string("expected ") + (dimension_ == 2 ? "[x, y]" : "[x, y, z]") +
                            " in a " + std::to_string(dimension_) + "D case, found " +
                            std::to_string(values.size()) + " numbers");
    }
    Vector x = Vector::Zero();
    for (int axis = 0; axis < dimension_; ++axis)
    {
        x[axis] = values[axis];
    }
    return x;
}

LatticeIndex Lattice::readIndex(const Dictionary& dict, const std::string& key) const
{
    const Vector x = readPoint(dict, key);
    LatticeIndex index{0, 0, 0};
    for (int axis = 0; axis < dimension_; ++axis)
    {
        const Scalar t = (x[axis] - origin_[axis]) / spacing_;
        const Scalar nearest = std::round(t);
        if (std::abs(nearest) > maxIndex / 2)
        {
            dict.error(key, std::string(axisName(axis)) + " = " + number(x[axis]) + " is " +
                                number(std::abs(nearest)) + " spacings from the origin; the " +
                                "lattice holds at most " + std::to_string(maxIndex / 2));
        }
        if (std::abs(t - nearest) > snapTolerance)
        {
            const Scalar plane = origin_[axis] + spacing_ * nearest;
            dict.error(key, std::string(axisName(axis)) + " = " + number(x[axis]) + " is " +
                                format("%.3g", std::abs(t - nearest)) +
                                " l0 off the lattice planes origin + l0*index (more than " +
                                number(snapTolerance) + " l0); the nearest valid value is " +
                                axisName(axis) + " = " + number(plane));
        }
        index[axis] = static_cast<int>(nearest);
    }
    return index;
}

std::uint64_t Lattice::pack(const LatticeIndex& index)
{
    constexpr std::uint64_t offset = std::uint64_t(1) << 20;
    constexpr std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
    const auto bits = [&](int n) { return (static_cast<std::uint64_t>(n) + offset) & mask; };
    return (bits(index[2]) << 42) | (bits(index[1]) << 21) | bits(index[0]);
}
} // namespace mps
