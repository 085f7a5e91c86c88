// SPDX-License-Identifier: GPL-3.0-or-later
//- pressure: the pressure at named points, a kernel-weighted average of the fluid and wall
//  particles within `radius` l0 of each point (kernelAverage.hpp: bounded weight, linear
//  least-squares correction by default). Wall particles carry the pressure of the Poisson
//  equation, so a point on the wall face (the plane of the first wall layer) reads the wall
//  pressure, as a flush-mounted sensor does; dummy particles (no pressure of their own: 0, or a copy of
//  their nearest wall particle's with `dummyPressure: nearestWall`) are left out. A point with
//  no particle within the radius reads 0. Add `timeFilter` to low-pass the series.
//
//  Example (system/sampleDict)
//      sets:
//          pressure:
//              type: pressure
//              radius: 2.1             # in l0; optional, default 2.1 (re of the number density)
//              interpolation: linear   # optional: linear (default) | shepard
//              timeFilter: 0.002       # s; optional, default 0 (no filter)
//              points:
//                  P1: [0.8245, 0.4745, 0.021]
//                  P2: [0.8245, 0.4745, 0.061]
#include "sampling/Probe.hpp"
#include "sampling/kernelAverage.hpp"

namespace mps
{
namespace
{
class PointPressure : public Probe
{
public:
    explicit PointPressure(const Dictionary& dict, const ProbeDomain& domain)
        : points_(readNamedPoints(dict, "points", domain)),
          radius_(dict.getOrDefault<double>("radius", 2.1, positive())),
          interpolation_(dict.getWordOrDefault("interpolation", "linear", {"linear", "shepard"}) ==
                                 "linear"
                             ? Interpolation::linear
                             : Interpolation::shepard)
    {
    }

    std::vector<std::string> columns() const override { return points_.names; }

    std::vector<double> sample(const Particles& particles, double l0) const override
    {
        std::vector<double> values;
        for (const Vector& x : points_.points)
        {
            values.push_back(
                kernelAverage(particles, particles.pressure, x, radius_ * l0, interpolation_));
        }
        return values;
    }

private:
    NamedPoints points_;
    double radius_;
    Interpolation interpolation_;
};
} // namespace

std::unique_ptr<Probe> makePointPressure(const std::string&, const Dictionary& dict,
                                         const ProbeContext& context)
{
    return std::make_unique<PointPressure>(dict, context.domain);
}
} // namespace mps
