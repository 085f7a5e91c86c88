// SPDX-License-Identifier: GPL-3.0-or-later
//- Keeps etc/caseDicts/annotated/* and the readers in step. Each annotated file is read by the
//  function the application runs on it (the same code path, not a copy of its key list):
//    1. the file is accepted: every key known and every value valid;
//    2. every key the reader asked for is in the file, so a key added to a reader fails here
//       until it is documented (the reader records each key it asks for, optional ones too);
//    3. for every word read from a fixed list (a type, a solver, a scheme), the file is read
//       again with each other valid word in its place, and the keys asked for then must be in
//       the file too (in another list item or probe set of that type): an alternative whose
//       keys are not documented fails.
#include "core/Error.hpp"
#include "geometry/ParticleGenerator.hpp"
#include "sampling/Sampler.hpp"
#include "simulation/RunControl.hpp"
#include "simulation/readParameters.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

namespace mps::test
{
namespace
{
const std::filesystem::path annotated =
    std::filesystem::path(MPS_SOURCE_DIR) / "etc/caseDicts/annotated";

using Reader = std::function<void(const Dictionary&)>;

//- The application's reader of each annotated file.
const std::map<std::string, Reader>& readers()
{
    static const std::map<std::string, Reader> table{
        {"controlDict", [](const Dictionary& d) { readRunControl(d); }},
        {"mpsSchemes", [](const Dictionary& d) { readSchemes(d); }},
        {"mpsSolution", [](const Dictionary& d) { readPressureSolver(d); }},
        {"transportProperties",
         [](const Dictionary& d)
         {
             MpsParameters parameters;
             readTransportProperties(d, parameters);
         }},
        {"g", [](const Dictionary& d) { readGravity(d); }},
        {"particleGenDict", [](const Dictionary& d) { ParticleGenerator generator(d); }},
        {"sampleDict", [](const Dictionary& d) { readProbeSets(d, ProbeContext{}); }},
    };
    return table;
}

std::string readText(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

//- The keys asked for that the file does not hold, one a line.
std::string undocumented(const std::set<std::string>& asked, const std::set<std::string>& present)
{
    std::string missing;
    for (const auto& key : asked)
    {
        if (!present.count(key))
        {
            missing += "    " + key + "\n";
        }
    }
    return missing;
}

//- The node at path ("walls[1].type", "sets.surgeFront.type") in root, sharing root's data.
YAML::Node nodeAt(const YAML::Node& root, const std::string& path)
{
    // Segments are keys and "[i]" indices. Assigning one Node to another would rebind it (a
    // yaml-cpp subtlety), so the walk keeps every node it passes.
    std::vector<YAML::Node> chain{root};
    const std::regex segment(R"(([^.\[\]]+)|\[(\d+)\])");
    for (auto it = std::sregex_iterator(path.begin(), path.end(), segment);
         it != std::sregex_iterator(); ++it)
    {
        const std::string step = (*it)[0];
        chain.push_back(step.front() == '[' ? chain.back()[std::stoul(step.substr(1))]
                                            : chain.back()[step]);
    }
    return chain.back();
}

//- The text of yaml with the scalar at path replaced by word.
std::string withWord(const YAML::Node& yaml, const std::string& path, const std::string& word)
{
    const YAML::Node root = YAML::Clone(yaml);
    nodeAt(root, path) = word;
    std::stringstream text;
    text << root;
    return text.str();
}

class AnnotatedDictionary : public ::testing::TestWithParam<std::string>
{
protected:
    std::filesystem::path file() const { return annotated / GetParam(); }
    const Reader& reader() const { return readers().at(GetParam()); }
};
} // namespace

TEST(AnnotatedDictionaries, EveryAnnotatedFileHasAReader)
{
    for (const auto& entry : std::filesystem::directory_iterator(annotated))
    {
        if (entry.is_regular_file())
        {
            EXPECT_TRUE(readers().count(entry.path().filename().string()))
                << entry.path() << " is checked by no reader in this test";
        }
    }
}

TEST_P(AnnotatedDictionary, IsAcceptedAndDocumentsEveryKeyItsReaderAsksFor)
{
    const Dictionary dict = Dictionary::fromFile(file());
    ASSERT_NO_THROW(reader()(dict)) << "the reader rejects " << file();
    const std::string missing = undocumented(dict.keysAsked(), dict.keysPresent());
    EXPECT_TRUE(missing.empty()) << file() << " does not document keys its reader reads:\n"
                                 << missing;
}

TEST_P(AnnotatedDictionary, DocumentsTheKeysOfEveryAlternative)
{
    const Dictionary dict = Dictionary::fromFile(file());
    reader()(dict);
    const std::set<std::string> present = dict.keysPresent();
    const YAML::Node yaml = YAML::Load(readText(file()));
    for (const auto& [path, words] : dict.wordChoices())
    {
        const std::string current = nodeAt(yaml, path).Scalar();
        for (const std::string& word : words)
        {
            if (word == current)
            {
                continue;
            }
            const Dictionary variant =
                Dictionary::fromString(withWord(yaml, path, word), file().string());
            try
            {
                reader()(variant);
            }
            catch (const Error&)
            {
                // Expected: the other keys of this item belong to the word it had. The keys
                // asked for up to the error are still recorded.
            }
            const std::string missing = undocumented(variant.keysAsked(), present);
            EXPECT_TRUE(missing.empty())
                << file() << " with " << path << ": " << word << " is read with keys it does "
                << "not document (add an entry of that kind):\n"
                << missing;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(CaseDicts, AnnotatedDictionary,
                         ::testing::Values("controlDict", "mpsSchemes", "mpsSolution",
                                           "transportProperties", "g", "particleGenDict",
                                           "sampleDict"),
                         [](const auto& info) { return info.param; });
} // namespace mps::test
