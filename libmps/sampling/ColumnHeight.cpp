// SPDX-License-Identifier: GPL-3.0-or-later
//- columnHeight: the height of the main body of fluid above `origin` along `up`, counting only
//  fluid particles within `width` of the origin across it (the water standing at the back
//  wall), as in Zhang & Wan 2011 Fig. 11 and Martin & Moyce 1952.
//
//  Example (system/sampleDict)
//      sets:
//          columnHeight:
//              type: columnHeight
//              origin: [0, 0, 0]
//              up: [0, 0, 1]
//              across: [1, 0, 0]  # the band is 0 <= (x - origin).across <= width
//              width: 0.0146
#include "sampling/Probe.hpp"
#include "sampling/mainBodyExtent.hpp"

namespace mps
{
namespace
{
class ColumnHeight : public Probe
{
public:
    ColumnHeight(const std::string& name, const Dictionary& dict, const ProbeDomain& domain)
        : name_(name),
          origin_(readProbePoint(dict, "origin", domain)),
          up_(dict.get<Vector>("up").normalized()),
          across_(dict.get<Vector>("across").normalized()),
          width_(dict.get<double>("width", positive())),
          maxGap_(dict.getOrDefault<int>("maxGap", 2, nonNegativeInteger()))
    {
    }

    std::vector<std::string> columns() const override { return {name_}; }

    std::vector<double> sample(const Particles& particles, double l0) const override
    {
        const auto inBand = [&](const Vector& x)
        {
            const double s = (x - origin_).dot(across_);
            return s >= 0 && s <= width_;
        };
        return {mainBodyExtent(particles, origin_, up_, l0, maxGap_, inBand)};
    }

private:
    std::string name_;
    Vector origin_;
    Vector up_;
    Vector across_;
    double width_;
    int maxGap_;
};
} // namespace

std::unique_ptr<Probe> makeColumnHeight(const std::string& name, const Dictionary& dict,
                                        const ProbeContext& context)
{
    return std::make_unique<ColumnHeight>(name, dict, context.domain);
}
} // namespace mps
