// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Helpers shared by the geometry tests: generate from a dictionary text, count by type, and
//  check that an InputError names the key and the dictionary line.
#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/ParticleGenerator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace mps::test
{
inline const char* const dictName = "system/particleGenDict";

inline GeneratedParticles generate(const std::string& text)
{
    return ParticleGenerator(Dictionary::fromString(text, dictName)).generate();
}

inline std::size_t count(const Particles& particles, ParticleType type)
{
    return particles.countByType()[static_cast<int>(type)];
}

//- The paper's model 1 (SPEC section 4): tank 4L x L x 4L open at the top, column L x L x 2L
//  against the back wall, L = 0.146 m, l0 = L/20, one wall and two dummy layers.
inline const char* const damBreak = R"(dimension: 3
spacing: 0.0073
origin: [0, 0, 0]
walls:
  - name: tank
    type: box
    min: [0, 0, 0]
    max: [0.584, 0.146, 0.584]
    solid: outside
    layers: 3
    open: [zMax]
fluid:
  - name: column
    type: box
    min: [0, 0, 0]
    max: [0.146, 0.146, 0.292]
)";

//- text with the first occurrence of from replaced by to (from must be present).
inline std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

//- The 1-based line of text on which needle first appears.
inline int lineOf(const std::string& text, const std::string& needle)
{
    const auto at = text.find(needle);
    EXPECT_NE(at, std::string::npos) << needle;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

//- Generating from text must throw an InputError whose message holds key and
//  "particleGenDict:<line>:" and, when given, words.
inline void expectInputError(const std::string& text, const std::string& key, int line,
                             const std::string& words = "")
{
    try
    {
        generate(text);
        ADD_FAILURE() << "no InputError for key " << key;
    }
    catch (const InputError& e)
    {
        const std::string message = e.what();
        EXPECT_NE(message.find(key), std::string::npos) << message;
        EXPECT_NE(message.find("particleGenDict:" + std::to_string(line) + ":"),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find(words), std::string::npos) << message;
    }
}
} // namespace mps::test
