// SPDX-License-Identifier: GPL-3.0-or-later
//- The coarse dam break (tutorials/damBreak at spacing L/10, its default schemes) against
//  experiment: the surge front Z/L at t sqrt(2g/L) = 1, 2, 3 within 10 % of Martin & Moyce
//  (1952) or Koshizuka & Oka (1996), whichever is nearer (the two differ by up to 6 %); no
//  fluid particle lost or outside the tank.
#include "CaseFixture.hpp"

#include <cmath>

namespace
{
constexpr double L = 0.146;
constexpr double g = 9.8; // the case's gravity: the dimensionless time uses the simulated g

//- (T, Z/L) points of a validation-data CSV (header line, then two columns).
std::vector<std::pair<double, double>> readSeries(const std::string& file, int timeColumn = 0)
{
    std::ifstream in(std::filesystem::path(MPS_SOURCE_DIR) / "validation/validation-data" / file);
    EXPECT_TRUE(in.good()) << file;
    std::string line;
    std::getline(in, line);
    std::vector<std::pair<double, double>> points;
    while (std::getline(in, line))
    {
        std::vector<double> values;
        std::stringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');)
        {
            values.push_back(std::stod(field));
        }
        points.emplace_back(values[timeColumn], values[timeColumn + 1]);
    }
    return points;
}

double interpolate(const std::vector<std::pair<double, double>>& points, double t)
{
    for (std::size_t k = 1; k < points.size(); ++k)
    {
        if (points[k].first >= t)
        {
            const auto [t0, z0] = points[k - 1];
            const auto [t1, z1] = points[k];
            return z0 + (z1 - z0) * (t - t0) / (t1 - t0);
        }
    }
    ADD_FAILURE() << "time " << t << " beyond the data";
    return NAN;
}

TEST(DamBreak, surgeFrontMatchesExperimentAtCoarseSpacing)
{
    mps::test::CaseFixture damBreak("damBreak");
    damBreak.set("system/particleGenDict", "spacing", "0.0146"); // L/10
    damBreak.set("system/controlDict", "endTime", "0.27");       // t sqrt(2g/L) = 3.13
    damBreak.set("system/controlDict", "writeInterval", "0.27");
    const mps::Particles initial = damBreak.generate();
    const mps::Particles final = damBreak.run();

    // Surge front series written in-run by the case's sampleDict.
    std::ifstream csv(damBreak.root() / "postProcessing/surgeFront/0/surgeFront.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header, "time,surgeFront");
    std::vector<std::pair<double, double>> front;
    double t = 0, z = 0;
    char comma = 0;
    while (csv >> t >> comma >> z)
    {
        front.emplace_back(t * std::sqrt(2 * g / L), z / L);
    }
    const auto martinMoyce = readSeries("martin_moyce_1952_n2_2_a2.25in_surge_front_table.csv");
    const auto koshizukaOka = readSeries("koshizuka_oka_1996_surge_front_experiment.csv");
    for (const double T : {1.0, 2.0, 3.0})
    {
        const double simulated = interpolate(front, T);
        const double mm = interpolate(martinMoyce, T);
        const double ko = interpolate(koshizukaOka, T);
        const double error = std::min(std::abs(simulated - mm) / mm, std::abs(simulated - ko) / ko);
        std::cout << "T = " << T << ": Z/L = " << simulated << " (Martin & Moyce " << mm
                  << ", Koshizuka & Oka " << ko << "), error " << 100 * error << " %\n";
        EXPECT_LT(error, 0.10) << "at T = " << T;
    }

    const auto initialCounts = initial.countByType();
    const auto finalCounts = final.countByType();
    EXPECT_EQ(finalCounts, initialCounts);
    for (std::size_t i = 0; i < final.size(); ++i)
    {
        if (final.isFluid(i))
        {
            const mps::Vector& x = final.position[i];
            ASSERT_TRUE(x[0] > 0 && x[0] < 4 * L && x[1] > 0 && x[1] < L && x[2] > 0)
                << "fluid particle " << final.id[i] << " at " << x.transpose();
        }
    }
}
} // namespace
