// SPDX-License-Identifier: GPL-3.0-or-later
//- numberDensityError: how far the fluid is from incompressible, as MPS measures it: the
//  number density n_i = sum_j w(|r_ij|) (eq. 4, re = radius l0, every particle type) of the
//  fluid particles away from the free surface, against the lattice value n0. Columns:
//      max       max_i |n_i - n0| / n0
//      rms       sqrt(mean_i ((n_i - n0) / n0)^2)
//      interior  the number of particles i counted
//  n is recomputed at the sampled positions (the solver's own n* is that of the predicted
//  positions r*, before the pressure correction).
//
//  "Away from the surface" is defined by the positions alone, so that neither compression nor
//  rarefaction inside the fluid is excluded by the measure itself: space is cut into cubes
//  (squares in 2D) of side 2 l0, which hold 2^d lattice points; a cube is full when it holds at
//  least three quarters of that (3 in 2D, 6 in 3D: a cube cut by a flat surface holds half),
//  of any particle type (walls and dummies fill the cubes behind a wall);
//  a fluid particle is interior when its cube and the 3^d - 1 cubes around it are full. A
//  particle within about 2 l0 of a free surface, of a void of a cube or more, or of spray is
//  not interior. Surface particles have n < n0 by construction and would mask the
//  interior's error.
//
//  Example (system/sampleDict)
//      sets:
//          numberDensityError:
//              type: numberDensityError
//              radius: 2.1          # re_n in l0; optional, default 2.1
#include "kernel/ReferenceValues.hpp"
#include "kernel/weight.hpp"
#include "neighbour/CellList.hpp"
#include "sampling/Probe.hpp"

#include <array>
#include <cmath>

namespace mps
{
namespace
{
//- Occupancy of the cubes of side 2 l0 (cube edges half a spacing off the lattice planes).
class CubeOccupancy
{
public:
    CubeOccupancy(const Particles& particles, double l0)
        : dimension_(particles.dimension), side_(2 * l0)
    {
        origin_ = particles.position.empty() ? Vector::Zero() : particles.position[0];
        Vector top = origin_;
        for (const Vector& x : particles.position)
        {
            origin_ = origin_.cwiseMin(x);
            top = top.cwiseMax(x);
        }
        // Half a spacing below the lowest particle, so cube edges fall between lattice planes.
        origin_ -= Vector::Constant(0.5 * l0 + side_);
        for (int a = 0; a < 3; ++a)
        {
            size_[a] = a < dimension_ ? int((top[a] - origin_[a]) / side_) + 3 : 1;
        }
        count_.assign(std::size_t(size_[0]) * size_[1] * size_[2], 0);
        for (const Vector& x : particles.position)
        {
            ++count_[index(cube(x))];
        }
        full_ = 3 << (dimension_ - 2); // three quarters of 2^d
    }

    //- The cube of x and those around it are all full.
    bool surroundedByFull(const Vector& x) const
    {
        const std::array<int, 3> c = cube(x);
        const int reachZ = dimension_ == 3 ? 1 : 0;
        for (int dz = -reachZ; dz <= reachZ; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                    if (count_[index({c[0] + dx, c[1] + dy, c[2] + dz})] < full_)
                    {
                        return false;
                    }
                }
        return true;
    }

private:
    std::array<int, 3> cube(const Vector& x) const
    {
        std::array<int, 3> c{0, 0, 0};
        for (int a = 0; a < dimension_; ++a)
        {
            c[a] = int((x[a] - origin_[a]) / side_);
        }
        return c;
    }
    std::size_t index(const std::array<int, 3>& c) const
    {
        return (std::size_t(c[2]) * size_[1] + c[1]) * size_[0] + c[0];
    }

    int dimension_;
    double side_;
    Vector origin_;
    std::array<int, 3> size_{1, 1, 1};
    std::vector<int> count_;
    int full_ = 1;
};

class NumberDensityError : public Probe
{
public:
    explicit NumberDensityError(const Dictionary& dict)
        : radius_(dict.getOrDefault<double>("radius", 2.1, positive()))
    {
    }

    std::vector<std::string> columns() const override { return {"max", "rms", "interior"}; }

    std::vector<double> sample(const Particles& particles, double l0) const override
    {
        const double re = radius_ * l0;
        const double n0 = latticeNumberDensity(particles.dimension, l0, re);
        const CubeOccupancy cubes(particles, l0);
        CellList cells;
        cells.build(particles.position, re, particles.dimension);
        double largest = 0;
        double sumSquares = 0;
        long interior = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (!particles.isFluid(i) || !cubes.surroundedByFull(particles.position[i]))
            {
                continue;
            }
            double n = 0;
            cells.forEachCandidate(particles.position[i], [&](std::size_t j)
            {
                if (j != i)
                {
                    n += weight((particles.position[j] - particles.position[i]).norm(), re);
                }
            });
            const double error = (n - n0) / n0;
            largest = std::max(largest, std::abs(error));
            sumSquares += error * error;
            ++interior;
        }
        return {largest, interior > 0 ? std::sqrt(sumSquares / interior) : 0.0, double(interior)};
    }

private:
    double radius_;
};
} // namespace

std::unique_ptr<Probe> makeNumberDensityError(const std::string&, const Dictionary& dict)
{
    dict.found("type");
    return std::make_unique<NumberDensityError>(dict);
}
} // namespace mps
