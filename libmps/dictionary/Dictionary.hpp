// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A strict, thin layer over yaml-cpp for the case dictionaries (system/controlDict, ...).
//  Every read is recorded; checkUnknownKeys() then reports any key nobody asked for, with the
//  nearest valid key suggested. Every message names the file, line and column.
//
//  Example
//      const auto dict = Dictionary::fromFile(caseDir / "system/controlDict");
//      const double endTime = dict.get<double>("endTime", positive());
//      const double maxCo = dict.getOrDefault<double>("maxCo", 0.2, positive());
//      dict.checkUnknownKeys();
#include "core/Types.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace YAML
{
class Node;
}

namespace mps
{
//- A range or value check on a number, with the words used in the error message.
template<class T>
struct Check
{
    std::function<bool(const T&)> accepts;
    std::string expected; // e.g. "a number > 0"
};

Check<double> positive();
Check<double> nonNegative();
Check<double> openInterval(double low, double high);
Check<double> halfOpenInterval(double low, double high); // [low, high)
Check<double> leftOpenInterval(double low, double high); // (low, high]
Check<double> closedInterval(double low, double high);   // [low, high]
Check<double> atLeast(double low);
Check<int> positiveInteger();
Check<int> nonNegativeInteger();

class Dictionary
{
public:
    static Dictionary fromFile(const std::filesystem::path& file);
    static Dictionary fromString(const std::string& text, const std::string& name);

    //- Value of key; an error when missing, of the wrong type or rejected by check.
    //  T: double, int, bool, std::string, Vector, std::vector<double>, std::vector<std::string>.
    template<class T>
    T get(const std::string& key, const std::optional<Check<T>>& check = std::nullopt) const;

    template<class T>
    T getOrDefault(const std::string& key, const T& value,
                   const std::optional<Check<T>>& check = std::nullopt) const
    {
        return found(key) ? get<T>(key, check) : value;
    }

    //- A word from a fixed list; an unknown word lists the valid ones.
    std::string getWord(const std::string& key, const std::vector<std::string>& valid) const;
    std::string getWordOrDefault(const std::string& key, const std::string& value,
                                 const std::vector<std::string>& valid) const;

    //- True when the key is present (and marks it as known).
    bool found(const std::string& key) const;
    bool isDict(const std::string& key) const;
    bool isList(const std::string& key) const;

    Dictionary subDict(const std::string& key) const;
    std::optional<Dictionary> optionalSubDict(const std::string& key) const;
    //- A sequence of maps ("walls: [- {...}, - {...}]").
    std::vector<Dictionary> subDictList(const std::string& key) const;

    //- All keys of this map, in file order.
    std::vector<std::string> keys() const;

    //- "file:line:col" of the map itself, or of key's value.
    std::string where() const;
    std::string where(const std::string& key) const;
    const std::filesystem::path& file() const;
    //- Dotted path of this map in its file ("solver.preconditioner"), empty at the top.
    const std::string& path() const;

    //- Throws an InputError at key (or at the map when key is empty).
    [[noreturn]] void error(const std::string& key, const std::string& message) const;

    //- Error for the first key (here or in any sub-dictionary read) that was never asked for.
    void checkUnknownKeys() const;

    //- For checking documentation against the readers (keyRecord.cpp). Keys as dotted paths
    //  ("surfaceDetection.beta"), with list items written "[]" ("walls[].min") and the entries
    //  of a map whose names the reader takes as data (it called keys(): probe sets, points)
    //  written "<name>" ("sets.<name>.type").
    //  Every key asked for so far, here and in the sub-dictionaries read, present or not.
    std::set<std::string> keysAsked() const;
    //- Every key in the file, in the maps the reader opened.
    std::set<std::string> keysPresent() const;
    //- The words read from a fixed list (getWord): the real path of each ("walls[1].type",
    //  "sets.surgeFront.type") and the valid words.
    std::vector<std::pair<std::string, std::vector<std::string>>> wordChoices() const;

    ~Dictionary();
    Dictionary(const Dictionary&);
    Dictionary& operator=(const Dictionary&);

    //- Defined in DictionaryState.hpp, which only the dictionary module includes.
    struct State;

private:
    explicit Dictionary(std::shared_ptr<State> state);
    YAML::Node node(const std::string& key) const;
    std::shared_ptr<State> state_;
};

//- The word in words nearest to word (edit distance), for "did you mean" messages.
std::string nearestWord(const std::string& word, const std::vector<std::string>& words);
//- "a b c" from a list of words.
std::string joinWords(const std::vector<std::string>& words);
} // namespace mps
