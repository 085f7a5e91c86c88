// SPDX-License-Identifier: GPL-3.0-or-later
//- surgeFront: the leading edge of the main body of fluid along `direction`, measured from
//  `origin` (the back wall), as in Zhang & Wan 2011 Fig. 10 and Martin & Moyce 1952.
//
//  Example (system/sampleDict)
//      sets:
//          surgeFront:
//              type: surgeFront
//              origin: [0, 0, 0]
//              direction: [1, 0, 0]
//              maxGap: 2          # empty bins (of l0) that end the main body
#include "sampling/Probe.hpp"
#include "sampling/mainBodyExtent.hpp"

namespace mps
{
namespace
{
class SurgeFront : public Probe
{
public:
    SurgeFront(const std::string& name, const Dictionary& dict, const ProbeDomain& domain)
        : name_(name),
          origin_(readProbePoint(dict, "origin", domain)),
          direction_(dict.get<Vector>("direction")),
          maxGap_(dict.getOrDefault<int>("maxGap", 2, nonNegativeInteger()))
    {
        if (direction_.norm() == 0)
        {
            dict.error("direction", "expected a non-zero vector");
        }
    }

    std::vector<std::string> columns() const override { return {name_}; }

    std::vector<double> sample(const Particles& particles, double l0) const override
    {
        return {mainBodyExtent(particles, origin_, direction_, l0, maxGap_,
                               [](const Vector&) { return true; })};
    }

private:
    std::string name_;
    Vector origin_;
    Vector direction_;
    int maxGap_;
};
} // namespace

std::unique_ptr<Probe> makeSurgeFront(const std::string& name, const Dictionary& dict,
                                      const ProbeContext& context)
{
    return std::make_unique<SurgeFront>(name, dict, context.domain);
}
} // namespace mps
