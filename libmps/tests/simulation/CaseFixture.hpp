// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- A scratch copy of a tutorial case for end-to-end tests: its dictionaries are edited key by
//  key, particles are generated as mpsParticleGen does, and mpsFoam's loop is run in process.
#include "dictionary/Dictionary.hpp"
#include "geometry/ParticleGenerator.hpp"
#include "io/CaseFolder.hpp"
#include "io/ParticleFile.hpp"
#include "simulation/Simulation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <unistd.h>

namespace mps::test
{
class CaseFixture
{
public:
    explicit CaseFixture(const std::string& tutorial)
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        root_ = std::filesystem::temp_directory_path() /
                ("mps-case-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
        std::filesystem::remove_all(root_);
        std::filesystem::create_directories(root_);
        const std::filesystem::path source = std::filesystem::path(MPS_SOURCE_DIR) /
                                             "tutorials" / tutorial;
        for (const char* folder : {"system", "constant"})
        {
            std::filesystem::copy(source / folder, root_ / folder,
                                  std::filesystem::copy_options::recursive);
        }
    }
    ~CaseFixture()
    {
        std::error_code ignored;
        std::filesystem::remove_all(root_, ignored);
    }

    const std::filesystem::path& root() const { return root_; }

    //- Sets a top-level `key: value` line of a dictionary (the key must be there).
    void set(const std::string& dictionary, const std::string& key, const std::string& value)
    {
        std::string text = read(dictionary);
        const std::regex line("(^|\n)" + key + ":[^\n]*");
        ASSERT_TRUE(std::regex_search(text, line)) << key << " not in " << dictionary;
        text = std::regex_replace(text, line, "$1" + key + ": " + value,
                                  std::regex_constants::format_first_only);
        write(dictionary, text);
    }

    void write(const std::string& dictionary, const std::string& text)
    {
        std::ofstream(root_ / dictionary) << text;
    }

    std::string read(const std::string& dictionary) const
    {
        std::ifstream in(root_ / dictionary);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    //- mpsParticleGen: 0/particles.vtu from system/particleGenDict.
    Particles generate() const
    {
        const auto dict = Dictionary::fromFile(root_ / "system/particleGenDict");
        GeneratedParticles generated = ParticleGenerator(dict).generate();
        writeParticles(root_ / "0/particles.vtu", generated.particles, 0.0);
        return generated.particles;
    }

    //- mpsFoam's time loop, calling afterStep(simulation) after every step; returns the final
    //  particles.
    template<class AfterStep>
    Particles runWith(AfterStep&& afterStep, std::optional<long> maxSteps = {}) const
    {
        Simulation simulation(CaseFolder(root_), maxSteps);
        simulation.sample();
        while (simulation.running())
        {
            simulation.advance();
            simulation.sample();
            simulation.writeIfWriteTime();
            afterStep(simulation);
        }
        simulation.write();
        return simulation.particles();
    }

    Particles run(std::optional<long> maxSteps = {}) const
    {
        return runWith([](const Simulation&) {}, maxSteps);
    }

private:
    std::filesystem::path root_;
};
} // namespace mps::test
