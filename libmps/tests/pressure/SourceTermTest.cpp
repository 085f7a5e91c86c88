// SPDX-License-Identifier: GPL-3.0-or-later
//- The source terms of pressurePoissonSource.hpp: HS is the number-density source with the
//  difference (n* - n0)/dt replaced by Dn/Dt; ECS adds nothing where the distribution is exact
//  and grows with the product of the density error and its rate.
#include "pressure/pressurePoissonSource.hpp"

#include <gtest/gtest.h>

namespace
{
constexpr double rho = 1000, dt = 1e-3, n0 = 15.0;

TEST(SourceTerm, higherOrderMatchesTheNumberDensitySourceForALinearChange)
{
    // n* = n0 + dt Dn/Dt: both sources ask for the same pressure.
    const double rate = 40.0;
    EXPECT_NEAR(mps::higherOrderPressurePoissonSource(rate, n0, rho, dt),
                mps::pressurePoissonSource(n0 + dt * rate, n0, rho, dt), 1e-6);
}

TEST(SourceTerm, errorCompensationVanishesOnAnExactDistribution)
{
    const double rate = 40.0;
    // n = n0: alpha = 0, and the beta term multiplies n - n0 = 0.
    EXPECT_DOUBLE_EQ(mps::errorCompensatingPressurePoissonSource(rate, n0, n0, rho, dt),
                     mps::higherOrderPressurePoissonSource(rate, n0, rho, dt));
    // Dn/Dt = 0: beta = 0 and HS = 0.
    EXPECT_DOUBLE_EQ(mps::errorCompensatingPressurePoissonSource(0.0, 1.02 * n0, n0, rho, dt),
                     0.0);
}

TEST(SourceTerm, errorCompensationAddsTheWeightedErrors)
{
    const double rate = 40.0, n = 1.02 * n0;
    const double hs = mps::higherOrderPressurePoissonSource(rate, n0, rho, dt);
    const double alpha = 0.02, beta = dt * rate / n0;
    const double expected =
        hs + alpha * hs + beta * rho / (dt * dt) * (n - n0) / n0;
    EXPECT_NEAR(mps::errorCompensatingPressurePoissonSource(rate, n, n0, rho, dt), expected,
                1e-9 * expected);
    // Compressed and compressing: more pressure than HS alone.
    EXPECT_GT(expected, hs);
}

TEST(SourceTerm, namesRoundTrip)
{
    for (const auto& name : mps::sourceTermNames())
    {
        EXPECT_EQ(mps::sourceTermNames()[static_cast<std::size_t>(mps::sourceTerm(name))], name);
    }
}
} // namespace
