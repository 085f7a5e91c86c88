// SPDX-License-Identifier: GPL-3.0-or-later
//- Dictionary::get for lists and vectors: every item is converted and checked, and a bad
//  item is reported at its own line and column.
#include "core/Error.hpp"
#include "dictionary/DictionaryState.hpp"

namespace mps
{
using namespace dictionaryDetail;

template<>
std::vector<double> Dictionary::get(const std::string& key,
                                    const std::optional<Check<std::vector<double>>>& check) const
{
    const YAML::Node value = node(key);
    if (!value || !value.IsSequence())
    {
        error(key, std::string(value ? "expected a list of numbers, found " + describe(value)
                                     : "missing; expected a list of numbers"));
    }
    std::vector<double> result;
    for (const auto& item : value)
    {
        double x = 0;
        if (!parseScalar<double>(item, x))
        {
            throw InputError(markText(state_->file, item.Mark()),
                             "'" + key + "': expected a number, found " + describe(item));
        }
        result.push_back(x);
    }
    if (check && !check->accepts(result))
    {
        error(key, "expected " + check->expected);
    }
    return result;
}

template<>
std::vector<std::string> Dictionary::get(
    const std::string& key, const std::optional<Check<std::vector<std::string>>>& check) const
{
    const YAML::Node value = node(key);
    if (!value || !value.IsSequence())
    {
        error(key, std::string(value ? "expected a list of words, found " + describe(value)
                                     : "missing; expected a list of words"));
    }
    std::vector<std::string> result;
    for (const auto& item : value)
    {
        std::string word;
        if (!parseScalar<std::string>(item, word))
        {
            throw InputError(markText(state_->file, item.Mark()),
                             "'" + key + "': expected a word, found " + describe(item));
        }
        result.push_back(word);
    }
    if (check && !check->accepts(result))
    {
        error(key, "expected " + check->expected);
    }
    return result;
}

template<>
Vector Dictionary::get(const std::string& key, const std::optional<Check<Vector>>& check) const
{
    const YAML::Node value = node(key);
    if (!value || !value.IsSequence() || value.size() != 3)
    {
        error(key, std::string("expected a vector [x, y, z], found ") +
                       (value ? describe(value) : "nothing"));
    }
    Vector result;
    for (int k = 0; k < 3; ++k)
    {
        if (!parseScalar<double>(value[k], result[k]))
        {
            throw InputError(markText(state_->file, value[k].Mark()),
                             "'" + key + "': expected a number, found " + describe(value[k]));
        }
    }
    if (check && !check->accepts(result))
    {
        error(key, "expected " + check->expected);
    }
    return result;
}
} // namespace mps
