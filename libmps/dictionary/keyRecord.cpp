// SPDX-License-Identifier: GPL-3.0-or-later
//- What a reader asked of a dictionary, for the test that keeps etc/caseDicts/annotated/* and
//  the readers in step: the annotated file must hold every key the reader asks for.
#include "dictionary/DictionaryState.hpp"

namespace mps
{
namespace
{
using State = Dictionary::State;

//- The documentation name of a child of parent: "[]" for a list item, "<name>" for an entry of
//  a map of names, else its key.
std::string childStep(const State& parent, const State& child)
{
    return child.step == "[]" ? "[]" : parent.namesAreData ? "<name>" : child.step;
}

std::string join(const std::string& prefix, const std::string& step)
{
    if (prefix.empty())
    {
        return step;
    }
    return step == "[]" ? prefix + step : prefix + "." + step;
}

//- Visits state and the sub-dictionaries read from it with their documentation paths.
template<class Visit>
void walk(const State& state, const std::string& prefix, const Visit& visit)
{
    visit(state, prefix);
    for (const auto& child : state.children)
    {
        walk(*child, join(prefix, childStep(state, *child)), visit);
    }
}

std::string keyStep(const State& state, const std::string& key)
{
    return state.namesAreData ? "<name>" : key;
}
} // namespace

std::set<std::string> Dictionary::keysAsked() const
{
    std::set<std::string> keys;
    walk(*state_, state_->path.empty() ? "" : state_->path,
         [&](const State& state, const std::string& prefix)
         {
             for (const auto& key : state.used)
             {
                 keys.insert(join(prefix, keyStep(state, key)));
             }
         });
    return keys;
}

std::set<std::string> Dictionary::keysPresent() const
{
    std::set<std::string> keys;
    walk(*state_, state_->path.empty() ? "" : state_->path,
         [&](const State& state, const std::string& prefix)
         {
             for (const auto& entry : state.yaml)
             {
                 keys.insert(join(prefix, keyStep(state, entry.first.Scalar())));
             }
         });
    return keys;
}

std::vector<std::pair<std::string, std::vector<std::string>>> Dictionary::wordChoices() const
{
    std::vector<std::pair<std::string, std::vector<std::string>>> choices;
    walk(*state_, "",
         [&](const State& state, const std::string&)
         {
             for (const auto& [key, valid] : state.choices)
             {
                 choices.emplace_back(state.path.empty() ? key : state.path + "." + key, valid);
             }
         });
    return choices;
}
} // namespace mps
