// SPDX-License-Identifier: GPL-3.0-or-later
//- A run stopped part-way and continued with `startFrom: latestTime` ends in exactly the state
//  of an uninterrupted run (same thread count): every array bitwise equal, particle by id.
#include "CaseFixture.hpp"

#include <map>

namespace
{
std::map<mps::Label, std::size_t> byId(const mps::Particles& p)
{
    std::map<mps::Label, std::size_t> index;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        index[p.id[i]] = i;
    }
    return index;
}

void coarseDamBreak(mps::test::CaseFixture& damBreak)
{
    damBreak.set("system/particleGenDict", "spacing", "0.0146");
    damBreak.set("system/controlDict", "endTime", "0.08");
    damBreak.set("system/controlDict", "writeInterval", "0.02");
    damBreak.generate();
}

TEST(Restart, continuedRunEqualsUninterruptedRunBitwise)
{
    mps::test::CaseFixture whole("damBreak");
    coarseDamBreak(whole);
    const mps::Particles uninterrupted = whole.run();

    mps::test::CaseFixture parts("damBreak");
    coarseDamBreak(parts);
    parts.run(37); // stops between write times: the state is written at t = 0.037 s
    parts.set("system/controlDict", "startFrom", "latestTime");
    const mps::Particles continued = parts.run();

    ASSERT_EQ(continued.size(), uninterrupted.size());
    const auto a = byId(uninterrupted);
    for (const auto& [id, i] : byId(continued))
    {
        const std::size_t k = a.at(id);
        ASSERT_EQ(continued.position[i], uninterrupted.position[k]) << "id " << id;
        ASSERT_EQ(continued.velocity[i], uninterrupted.velocity[k]) << "id " << id;
        ASSERT_EQ(continued.pressure[i], uninterrupted.pressure[k]) << "id " << id;
        ASSERT_EQ(continued.numberDensity[i], uninterrupted.numberDensity[k]) << "id " << id;
    }
}
} // namespace
