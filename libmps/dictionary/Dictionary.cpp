// SPDX-License-Identifier: GPL-3.0-or-later
#include "dictionary/Dictionary.hpp"

#include "core/Error.hpp"
#include "dictionary/DictionaryState.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace mps
{
using namespace dictionaryDetail;


Dictionary::Dictionary(std::shared_ptr<State> state) : state_(std::move(state)) {}
Dictionary::~Dictionary() = default;
Dictionary::Dictionary(const Dictionary&) = default;
Dictionary& Dictionary::operator=(const Dictionary&) = default;

Dictionary Dictionary::fromFile(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in)
    {
        throw InputError(file.string(), "cannot open the dictionary (missing or unreadable)");
    }
    std::stringstream text;
    text << in.rdbuf();
    return fromString(text.str(), file.string());
}

namespace
{
//- yaml-cpp keeps a repeated key and answers with the first: an edit lower in the file would be
//  silently ignored, so a repeated key is an error in every map of the file.
void checkRepeatedKeys(const YAML::Node& node, const std::string& file)
{
    if (node.IsSequence())
    {
        for (const auto& item : node)
        {
            checkRepeatedKeys(item, file);
        }
    }
    if (!node.IsMap())
    {
        return;
    }
    std::map<std::string, YAML::Mark> seen;
    for (const auto& entry : node)
    {
        const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
        const auto [first, inserted] = seen.emplace(key, entry.first.Mark());
        if (!inserted)
        {
            throw InputError(markText(file, entry.first.Mark()),
                             "key '" + key + "' appears twice (first at " +
                                 markText(file, first->second) + ")");
        }
        checkRepeatedKeys(entry.second, file);
    }
}
} // namespace

Dictionary Dictionary::fromString(const std::string& text, const std::string& name)
{
    auto state = std::make_shared<State>();
    state->file = name;
    try
    {
        state->yaml = YAML::Load(text);
    }
    catch (const YAML::Exception& e)
    {
        throw InputError(markText(name, e.mark), "malformed YAML: " + e.msg);
    }
    if (state->yaml.IsNull())
    {
        state->yaml = YAML::Node(YAML::NodeType::Map);
    }
    if (!state->yaml.IsMap())
    {
        throw InputError(markText(name, state->yaml.Mark()),
                         "expected a dictionary of 'key: value' entries, found " +
                             describe(state->yaml));
    }
    checkRepeatedKeys(state->yaml, name);
    return Dictionary(state);
}

YAML::Node Dictionary::node(const std::string& key) const
{
    state_->used.insert(key);
    const YAML::Node& map = state_->yaml;
    return map[key];
}

bool Dictionary::found(const std::string& key) const
{
    const YAML::Node& map = state_->yaml;
    // Recorded even when absent: an optional key that was asked for is a valid suggestion.
    state_->used.insert(key);
    return static_cast<bool>(map[key]);
}

bool Dictionary::isDict(const std::string& key) const
{
    return found(key) && node(key).IsMap();
}

bool Dictionary::isList(const std::string& key) const
{
    return found(key) && node(key).IsSequence();
}

const std::filesystem::path& Dictionary::file() const { return state_->file; }
const std::string& Dictionary::path() const { return state_->path; }

std::string Dictionary::where() const { return markText(state_->file, state_->yaml.Mark()); }

std::string Dictionary::where(const std::string& key) const
{
    const YAML::Node& map = state_->yaml;
    const YAML::Node value = map[key];
    return value ? markText(state_->file, value.Mark()) : where();
}

void Dictionary::error(const std::string& key, const std::string& message) const
{
    const std::string qualified = state_->path.empty() ? key : state_->path + "." + key;
    if (key.empty())
    {
        throw InputError(where(), message);
    }
    throw InputError(where(key), "'" + qualified + "': " + message);
}

template<class T>
T Dictionary::get(const std::string& key, const std::optional<Check<T>>& check) const
{
    const YAML::Node value = node(key);
    if (!value)
    {
        error(key, std::string("missing; expected ") +
                       (check ? check->expected : std::string(typeName<T>())));
    }
    T result{};
    if (!parseScalar<T>(value, result))
    {
        error(key, std::string("expected ") + (check ? check->expected : typeName<T>()) +
                       ", found " + describe(value));
    }
    if (check && !check->accepts(result))
    {
        error(key, "expected " + check->expected + ", found " + describe(value));
    }
    return result;
}

template double Dictionary::get(const std::string&, const std::optional<Check<double>>&) const;
template int Dictionary::get(const std::string&, const std::optional<Check<int>>&) const;
template bool Dictionary::get(const std::string&, const std::optional<Check<bool>>&) const;
template std::string Dictionary::get(const std::string&,
                                     const std::optional<Check<std::string>>&) const;

std::string Dictionary::getWord(const std::string& key,
                                const std::vector<std::string>& valid) const
{
    const auto word = get<std::string>(key);
    state_->choices[key] = valid;
    if (std::find(valid.begin(), valid.end(), word) == valid.end())
    {
        error(key, "unknown " + key + " '" + word + "'; valid " + key + " names are: " +
                       joinWords(valid));
    }
    return word;
}

std::string Dictionary::getWordOrDefault(const std::string& key, const std::string& value,
                                         const std::vector<std::string>& valid) const
{
    return found(key) ? getWord(key, valid) : value;
}

Dictionary Dictionary::subDict(const std::string& key) const
{
    const YAML::Node value = node(key);
    if (!value)
    {
        error(key, "missing; expected a dictionary");
    }
    if (!value.IsMap())
    {
        error(key, "expected a dictionary, found " + describe(value));
    }
    auto child = std::make_shared<State>();
    child->yaml = value;
    child->file = state_->file;
    child->path = state_->path.empty() ? key : state_->path + "." + key;
    child->step = key;
    state_->children.push_back(child);
    return Dictionary(child);
}

std::optional<Dictionary> Dictionary::optionalSubDict(const std::string& key) const
{
    if (!found(key))
    {
        return std::nullopt;
    }
    return subDict(key);
}

std::vector<Dictionary> Dictionary::subDictList(const std::string& key) const
{
    const YAML::Node value = node(key);
    if (!value || !value.IsSequence())
    {
        error(key, std::string("expected a list of dictionaries, found ") +
                       (value ? describe(value) : "nothing"));
    }
    std::vector<Dictionary> list;
    std::size_t index = 0;
    for (const auto& item : value)
    {
        if (!item.IsMap())
        {
            throw InputError(markText(state_->file, item.Mark()),
                             "'" + key + "': expected a dictionary, found " + describe(item));
        }
        auto child = std::make_shared<State>();
        child->yaml = YAML::Node(item);
        child->file = state_->file;
        child->path = (state_->path.empty() ? key : state_->path + "." + key) + "[" +
                      std::to_string(index++) + "]";
        child->step = "[]";
        state_->children.push_back(child);
        list.push_back(Dictionary(child));
    }
    return list;
}

std::vector<std::string> Dictionary::keys() const
{
    state_->namesAreData = true;
    std::vector<std::string> names;
    for (const auto& entry : state_->yaml)
    {
        names.push_back(entry.first.Scalar());
    }
    return names;
}

void Dictionary::checkUnknownKeys() const
{
    std::vector<std::string> known(state_->used.begin(), state_->used.end());
    for (const auto& entry : state_->yaml)
    {
        const std::string key = entry.first.Scalar();
        if (!state_->used.count(key))
        {
            const std::string qualified = state_->path.empty() ? key : state_->path + "." + key;
            std::string message = "unknown key '" + qualified + "'";
            if (!known.empty())
            {
                message += "; did you mean '" + nearestWord(key, known) + "'?";
            }
            throw InputError(markText(state_->file, entry.first.Mark()), message);
        }
    }
    for (const auto& child : state_->children)
    {
        Dictionary(child).checkUnknownKeys();
    }
}
} // namespace mps
