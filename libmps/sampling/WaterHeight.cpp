// SPDX-License-Identifier: GPL-3.0-or-later
//- waterHeight: the free-surface height on vertical gauge lines, as wave gauges measure it. For
//  each gauge the fluid particles within `radius` l0 of the line through its foot along `up`
//  are binned by height (bins of l0) and the height is that of the highest particle of the main
//  body standing on the foot (mainBodyExtent.hpp): walking up from the foot, the water ends
//  after more than maxGap empty bins. Spray and droplets crossing the line above such a gap, and
//  a sheet passing overhead of a dry gauge, are not counted; a dry gauge reads 0. The height is a
//  particle centre: with the first fluid layer one spacing above the floor wall particles, a
//  still layer of N particle layers reads N l0, its true depth.
//
//  Example (system/sampleDict)
//      sets:
//          waterHeight:
//              type: waterHeight
//              up: [0, 0, 1]
//              radius: 1.0      # in l0; optional, default 1
//              maxGap: 2        # optional, default 2: empty bins that end the water column
//              gauges:          # the foot of each line, on the floor
//                  H1: [0.496, 0.5, 0]
//                  H2: [0.992, 0.5, 0]
#include "sampling/Probe.hpp"
#include "sampling/mainBodyExtent.hpp"

namespace mps
{
namespace
{
class WaterHeight : public Probe
{
public:
    explicit WaterHeight(const Dictionary& dict, const ProbeDomain& domain)
        : gauges_(readNamedPoints(dict, "gauges", domain)),
          up_(dict.get<Vector>("up")),
          radius_(dict.getOrDefault<double>("radius", 1.0, positive())),
          maxGap_(dict.getOrDefault<int>("maxGap", 2, nonNegativeInteger()))
    {
        if (up_.norm() == 0)
        {
            dict.error("up", "expected a non-zero vector");
        }
        up_.normalize();
    }

    std::vector<std::string> columns() const override { return gauges_.names; }

    std::vector<double> sample(const Particles& particles, double l0) const override
    {
        std::vector<double> values;
        const double radius = radius_ * l0;
        for (const Vector& foot : gauges_.points)
        {
            const auto nearLine = [&](const Vector& x)
            {
                const Vector offset = x - foot;
                return (offset - offset.dot(up_) * up_).norm() <= radius;
            };
            values.push_back(mainBodyExtent(particles, foot, up_, l0, maxGap_, nearLine));
        }
        return values;
    }

private:
    NamedPoints gauges_;
    Vector up_;
    double radius_;
    int maxGap_;
};
} // namespace

std::unique_ptr<Probe> makeWaterHeight(const std::string&, const Dictionary& dict,
                                       const ProbeContext& context)
{
    return std::make_unique<WaterHeight>(dict, context.domain);
}
} // namespace mps
