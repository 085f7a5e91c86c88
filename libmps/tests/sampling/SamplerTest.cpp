// SPDX-License-Identifier: GPL-3.0-or-later
//- The CSV files of the Sampler, and the promise of mpsSample: sampling the written time folders
//  gives the numbers mpsFoam's in-run sampling wrote for the same states.
#include "../io/TempFolder.hpp"
#include "core/Error.hpp"
#include "geometry/ParticleGenerator.hpp"
#include "io/ParticleFile.hpp"
#include "sampling/Sampler.hpp"
#include "sampling/sampleTimeFolders.hpp"
#include "sampling/selectTimes.hpp"
#include "simulation/Simulation.hpp"

#include <gtest/gtest.h>

#include <map>
#include <sstream>

namespace mps::test
{
namespace
{
const char* const sampleDict = R"(sets:
    surgeFront:
        type: surgeFront
        origin: [0, 0, 0]
        direction: [1, 0, 0]
    columnHeight:
        type: columnHeight
        origin: [0, 0, 0]
        up: [0, 1, 0]
        across: [1, 0, 0]
        width: 0.015
    waterHeight:
        type: waterHeight
        up: [0, 1, 0]
        gauges: {H1: [0.03, 0, 0], H2: [0.15, 0, 0]}
    pressure:
        type: pressure
        points: {P1: [0, 0.02, 0], floor: [0.02, 0, 0]}
    force:
        type: force
        groups: {backWall: {min: [-0.001, 0.005, -1], max: [0.001, 0.3, 1]}}
    energy:
        type: energy
)";

//- A 2D dam break small enough to run 40 steps in a test: 0.06 x 0.12 column, l0 = 0.01.
void writeCase(const TempFolder& folder, const std::string& controlExtra = "")
{
    writeText(folder / "system/controlDict",
              "application: mpsFoam\nendTime: 0.04\ndeltaT: 1.0e-3\nwriteInterval: 0.01\n"
              "progressInterval: 100\n" + controlExtra);
    writeText(folder / "system/mpsSchemes",
              "radius: {numberDensity: 2.1, gradient: 2.1, laplacian: 2.1}\ngradient: pMin\n"
              "sourceTerm: mixed\nmixedGamma: 0.01\n"
              "surfaceDetection: {type: numberDensity, beta: 0.97}\nxmpsEpsilon: 0\n"
              "negativePressure: clip\ncollision: {distance: 0.5, restitution: 0.2}\n");
    writeText(folder / "system/mpsSolution",
              "pressure: {solver: PCG, preconditioner: diagonal, tolerance: 1.0e-10, "
              "maxIter: 2000}\n");
    writeText(folder / "system/particleGenDict",
              "dimension: 2\nspacing: 0.01\nwalls:\n  - {name: tank, type: box, min: [0, 0], "
              "max: [0.3, 0.2], solid: outside, open: [yMax]}\n"
              "fluid:\n  - {name: column, type: box, min: [0, 0], max: [0.06, 0.12]}\n");
    writeText(folder / "system/sampleDict", sampleDict);
    writeText(folder / "constant/transportProperties", "rho: 1000\nnu: 1.0e-6\n");
    writeText(folder / "constant/g", "g: [0, -9.81, 0]\n");
    const ParticleGenerator generator(Dictionary::fromFile(folder / "system/particleGenDict"));
    const CaseFolder caseFolder(folder.path());
    writeParticles(caseFolder.particleFile(0), generator.generate().particles, 0);
}

void runSolver(const TempFolder& folder)
{
    Simulation simulation{CaseFolder(folder.path())};
    simulation.sample();
    while (simulation.running())
    {
        simulation.advance();
        simulation.sample();
        simulation.writeIfWriteTime();
    }
}

//- Rows of a CSV by their time text (the first cell), and the header.
struct Csv
{
    std::string header;
    std::map<std::string, std::string> rows;
};

Csv readCsv(const std::filesystem::path& file)
{
    std::istringstream text(readText(file));
    Csv csv;
    std::getline(text, csv.header);
    for (std::string line; std::getline(text, line);)
    {
        csv.rows[line.substr(0, line.find(','))] = line;
    }
    return csv;
}
} // namespace

TEST(Sampler, CsvHeadersAreTimeThenTheColumns)
{
    TempFolder folder;
    writeCase(folder);
    Sampler sampler(CaseFolder(folder.path()), 0);
    const std::map<std::string, std::string> expected{
        {"surgeFront", "time,surgeFront"},
        {"columnHeight", "time,columnHeight"},
        {"waterHeight", "time,H1,H2"},
        {"pressure", "time,P1,floor"},
        {"force", "time,backWall_Fx,backWall_Fy,backWall_Fz"},
        {"energy", "time,kinetic,potential,total"},
    };
    for (const auto& [set, header] : expected)
    {
        const auto file = folder.path() / "postProcessing" / set / "0" / (set + ".csv");
        EXPECT_EQ(readText(file), header + "\n") << file;
    }
}

TEST(Sampler, InRunAndPostProcessAgreeAtEveryWrittenTime)
{
    TempFolder folder;
    writeCase(folder);
    runSolver(folder);
    const CaseFolder caseFolder(folder.path());
    const auto times = selectTimes(caseFolder.times(), false, std::string("0.01:"));
    ASSERT_EQ(times.size(), 4u) << ::testing::PrintToString(times);
    const auto files = sampleTimeFolders(caseFolder, times, false);
    ASSERT_EQ(files.size(), 6u);
    for (const auto& postFile : files)
    {
        const std::string set = postFile.stem().string();
        const Csv inRun = readCsv(folder.path() / "postProcessing" / set / "0" / (set + ".csv"));
        const Csv post = readCsv(postFile);
        EXPECT_EQ(post.header, inRun.header);
        EXPECT_EQ(inRun.rows.size(), 41u) << set; // t = 0 and 40 steps
        ASSERT_EQ(post.rows.size(), 4u) << set;
        for (const auto& [time, row] : post.rows)
        {
            ASSERT_TRUE(inRun.rows.count(time)) << set << " has no in-run row at " << time;
            EXPECT_EQ(row, inRun.rows.at(time)) << set;
        }
    }
}

TEST(Sampler, EveryNStepsFromControlDict)
{
    TempFolder folder;
    writeCase(folder, "sampleEvery: 10\n");
    runSolver(folder);
    const Csv csv = readCsv(folder.path() / "postProcessing/energy/0/energy.csv");
    EXPECT_EQ(csv.rows.size(), 5u); // steps 0, 10, 20, 30, 40
}

TEST(Sampler, PostProcessKeepsInRunFilesUnlessOverwrite)
{
    TempFolder folder;
    writeCase(folder);
    const CaseFolder caseFolder(folder.path());
    { Sampler inRun(caseFolder, 0); }
    EXPECT_THROW(sampleTimeFolders(caseFolder, {0.0}, false), Error);
    EXPECT_EQ(sampleTimeFolders(caseFolder, {0.0}, true).size(), 6u);
}

TEST(SelectTimes, RangesLatestAndErrors)
{
    const std::vector<double> times{0, 0.05, 0.1, 0.15, 1};
    EXPECT_EQ(selectTimes(times, true, {}), std::vector<double>{1});
    EXPECT_EQ(selectTimes(times, false, {}), times);
    EXPECT_EQ(selectTimes(times, false, std::string("0.05:0.1")),
              (std::vector<double>{0.05, 0.1}));
    EXPECT_EQ(selectTimes(times, false, std::string(":0.05,1")),
              (std::vector<double>{0, 0.05, 1}));
    EXPECT_EQ(selectTimes(times, false, std::string("0.15:")), (std::vector<double>{0.15, 1}));
    EXPECT_THROW(selectTimes(times, false, std::string("2:3")), InputError);
    EXPECT_THROW(selectTimes(times, false, std::string("a:b")), InputError);
}
} // namespace mps::test
