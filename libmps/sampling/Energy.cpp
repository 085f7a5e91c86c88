// SPDX-License-Identifier: GPL-3.0-or-later
//- energy: the kinetic and potential energy of the fluid, in J (J per m of depth in 2D), each
//  fluid particle carrying the mass m = rho l0^d of its lattice cell:
//      kinetic   = sum_i m |u_i|^2 / 2
//      potential = - sum_i m g.x_i     (zero on the plane through the origin normal to g)
//      total     = kinetic + potential
//  rho and g are those of constant/transportProperties and constant/g. In a closed tank the
//  total can only fall (viscosity, collisions, the scheme's dissipation): its decay measures the
//  numerical dissipation of a run.
//
//  Example (system/sampleDict)
//      sets:
//          energy:
//              type: energy
#include "sampling/Probe.hpp"

#include <cmath>

namespace mps
{
namespace
{
class Energy : public Probe
{
public:
    explicit Energy(const ProbeContext& context) : context_(context) {}

    std::vector<std::string> columns() const override { return {"kinetic", "potential", "total"}; }

    std::vector<double> sample(const Particles& particles, double l0) const override
    {
        const double mass = context_.rho * std::pow(l0, particles.dimension);
        double kinetic = 0;
        double potential = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (particles.isFluid(i))
            {
                kinetic += 0.5 * mass * particles.velocity[i].squaredNorm();
                potential -= mass * context_.g.dot(particles.position[i]);
            }
        }
        return {kinetic, potential, kinetic + potential};
    }

private:
    ProbeContext context_;
};
} // namespace

std::unique_ptr<Probe> makeEnergy(const std::string&, const Dictionary& dict,
                                  const ProbeContext& context)
{
    dict.found("type");
    return std::make_unique<Energy>(context);
}
} // namespace mps
