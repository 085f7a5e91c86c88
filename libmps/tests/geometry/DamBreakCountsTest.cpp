// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's particle counts (SPEC section 4) and the invariants every generated set must keep.
#include "GeometryTestCase.hpp"

#include <fstream>
#include <set>
#include <sstream>

namespace mps::test
{
namespace
{
//- The YAML example block of a header's leading comment: the lines indented by "//      "
//  after "//  Example", up to the end of the comment, without that indent.
std::string headerExample(const std::string& header)
{
    std::ifstream in(std::string(MPS_SOURCE_DIR) + "/libmps/" + header);
    std::string line, text;
    bool inExample = false;
    while (std::getline(in, line) && (line.rfind("//", 0) == 0 || !inExample))
    {
        if (inExample && line.rfind("//      ", 0) == 0)
        {
            text += line.substr(8) + '\n';
        }
        inExample = inExample || line.rfind("//  Example", 0) == 0;
    }
    EXPECT_FALSE(text.empty()) << header;
    return text;
}

void expectIdsAreIndices(const Particles& particles)
{
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        ASSERT_EQ(particles.id[i], static_cast<Label>(i));
    }
}

//- No two particles on one lattice point, found by position independently of the generator.
void expectNoCoincidentParticles(const Particles& particles, Scalar l0)
{
    std::set<std::array<long, 3>> points;
    for (const auto& x : particles.position)
    {
        const std::array<long, 3> key{std::lround(x[0] / l0), std::lround(x[1] / l0),
                                      std::lround(x[2] / l0)};
        ASSERT_TRUE(points.insert(key).second) << x.transpose();
    }
}
} // namespace

TEST(DamBreakCounts, paperModel1Exactly)
{
    const auto [particles, report] = generate(damBreak);
    EXPECT_EQ(count(particles, ParticleType::fluid), 15200u); // 20 x 19 x 40
    EXPECT_EQ(count(particles, ParticleType::wall) + count(particles, ParticleType::dummy),
              56295u);
    EXPECT_EQ(particles.size(), 71495u);
    // Layer 0 is the closed box 81 x 21 x 81 less its inside 79 x 19 x 80.
    EXPECT_EQ(count(particles, ParticleType::wall), 17701u);
    EXPECT_EQ(particles.dimension, 3);

    ASSERT_EQ(report.regions.size(), 2u);
    EXPECT_EQ(report.regions[0].name, "tank");
    EXPECT_EQ(report.regions[0].total(), 56295u);
    EXPECT_EQ(report.regions[1].name, "column");
    EXPECT_EQ(report.regions[1][ParticleType::fluid], 15200u);
    EXPECT_EQ(report.all().total(), 71495u);
    EXPECT_NEAR(report.boundsMin.x(), -2 * 0.0073, 1e-12);
    EXPECT_NEAR(report.boundsMax.x(), 0.584 + 2 * 0.0073, 1e-12);
    EXPECT_NEAR(report.boundsMax.z(), 0.584, 1e-12); // open top: the walls end at z = 4L
}

TEST(DamBreakCounts, idsAreUniqueAndOrdered)
{
    const auto particles = generate(damBreak).particles;
    expectIdsAreIndices(particles);
    // Walls first, then fluid.
    const auto firstFluid = std::find(particles.type.begin(), particles.type.end(),
                                      ParticleType::fluid);
    EXPECT_EQ(firstFluid - particles.type.begin(), 56295);
    EXPECT_TRUE(std::all_of(firstFluid, particles.type.end(),
                            [](ParticleType t) { return t == ParticleType::fluid; }));
}

TEST(DamBreakCounts, noParticleCoincidesWithAnother)
{
    expectNoCoincidentParticles(generate(damBreak).particles, 0.0073);
}

TEST(DamBreakCounts, fluidStaysInsideTheWalls)
{
    const auto particles = generate(damBreak).particles;
    const Scalar l0 = 0.0073, tolerance = 1e-9;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.isFluid(i))
        {
            const Vector& x = particles.position[i];
            ASSERT_GT(x.x(), l0 - tolerance);
            ASSERT_LT(x.x(), 0.146 + tolerance);
            ASSERT_GT(x.y(), l0 - tolerance);
            ASSERT_LT(x.y(), 0.146 - l0 + tolerance);
            ASSERT_GT(x.z(), l0 - tolerance);
            ASSERT_LT(x.z(), 0.292 + tolerance);
        }
    }
}

TEST(DamBreakCounts, sameDictionarySameParticles)
{
    const auto a = generate(damBreak).particles;
    const auto b = generate(damBreak).particles;
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.type, b.type);
}

TEST(DamBreakCounts, reportYamlParsesAndHoldsTheCounts)
{
    const auto report = generate(damBreak).report;
    const auto yaml = Dictionary::fromString(reportYaml(report), "particleGen.yaml");
    EXPECT_EQ(yaml.get<int>("particles"), 71495);
    EXPECT_EQ(yaml.get<int>("fluid"), 15200);
    EXPECT_EQ(yaml.get<int>("wall") + yaml.get<int>("dummy"), 56295);
    EXPECT_NE(reportText(report).find("71495"), std::string::npos);
}

TEST(HeaderExamples, particleGeneratorExampleIsDamBreak)
{
    const auto particles = generate(headerExample("geometry/ParticleGenerator.hpp")).particles;
    EXPECT_EQ(particles.size(), 71495u);
    EXPECT_EQ(count(particles, ParticleType::fluid), 15200u);
}

TEST(HeaderExamples, boxGeometryExampleAddsTheBlock)
{
    const std::string text = "dimension: 3\nspacing: 0.0073\n" +
                             headerExample("geometry/BoxGeometry.hpp");
    const auto [particles, report] = generate(text);
    ASSERT_EQ(report.regions.size(), 3u);
    // Block 4 x 5 x 7 points less the 4 x 5 on the floor, which the tank made first; its
    // inside 2 x 3 x 5 is one layer deep: dummy.
    EXPECT_EQ(report.regions[1].total(), 120u);
    EXPECT_EQ(report.regions[1][ParticleType::dummy], 30u);
    EXPECT_EQ(report.regions[0].total(), 56295u);
    EXPECT_EQ(report.regions[2].total(), 15200u);
    expectNoCoincidentParticles(particles, 0.0073);
}

TEST(HeaderExamples, generationReportExampleMatchesDamBreak)
{
    const auto example = Dictionary::fromString(headerExample("geometry/GenerationReport.hpp"),
                                                "GenerationReport.hpp");
    const auto report = generate(damBreak).report;
    EXPECT_EQ(example.get<int>("particles"), static_cast<int>(report.all().total()));
    EXPECT_EQ(example.get<int>("wall"), static_cast<int>(report.all()[ParticleType::wall]));
    EXPECT_EQ(example.get<int>("dummy"), static_cast<int>(report.all()[ParticleType::dummy]));
    // The column box holds 21 x 21 x 41 lattice points; 15,200 are fluid, the rest lie on the
    // tank's wall planes.
    const auto regions = example.subDictList("regions");
    ASSERT_EQ(regions.size(), 2u);
    EXPECT_EQ(regions[1].get<int>("droppedInWalls"), 21 * 21 * 41 - 15200);
    EXPECT_EQ(regions[1].get<int>("droppedInWalls"),
              static_cast<int>(report.regions[1].droppedInWalls));
    EXPECT_EQ(regions[1].get<int>("droppedNearWalls"), 0);
    EXPECT_EQ(report.regions[1].droppedNearWalls, 0u);
}
} // namespace mps::test
