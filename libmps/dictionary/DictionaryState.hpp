// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Private to the dictionary module: the state behind a Dictionary and the conversion of YAML
//  scalars, which parse numbers with strtod so that "1.0e-06", "1e-6" and ".5" read the same
//  and junk is rejected.
#include "dictionary/Dictionary.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace mps
{
struct Dictionary::State
{
    YAML::Node yaml;
    std::filesystem::path file;
    std::string path;
    mutable std::set<std::string> used;
    mutable std::vector<std::shared_ptr<State>> children;
    // For the documentation check (keyRecord.cpp): how this map hangs from its parent (its key,
    // or "[]" for a list item), whether the reader took its keys as names (keys()), and the
    // words read from a fixed list, key -> the valid words.
    std::string step;
    mutable bool namesAreData = false;
    mutable std::map<std::string, std::vector<std::string>> choices;
};

namespace dictionaryDetail
{
inline std::string markText(const std::filesystem::path& file, const YAML::Mark& mark)
{
    std::ostringstream out;
    out << file.string();
    if (mark.line >= 0)
    {
        out << ':' << mark.line + 1 << ':' << mark.column + 1;
    }
    return out.str();
}

inline std::string describe(const YAML::Node& node)
{
    if (node.IsScalar())
    {
        return "'" + node.Scalar() + "'";
    }
    if (node.IsSequence())
    {
        return "a list";
    }
    if (node.IsMap())
    {
        return "a dictionary";
    }
    return "nothing";
}

template<class T>
const char* typeName();
template<>
inline const char* typeName<double>() { return "a number"; }
template<>
inline const char* typeName<int>() { return "an integer"; }
template<>
inline const char* typeName<bool>() { return "true or false"; }
template<>
inline const char* typeName<std::string>() { return "a word"; }

// yaml-cpp accepts "1e-3" as double but also silently truncates nothing; we parse numbers with
// strtod ourselves so that "1.0e-06", "1e-6" and ".5" all read the same and junk is rejected.
inline bool parseDouble(const std::string& text, double& value)
{
    if (text.empty())
    {
        return false;
    }
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && std::isfinite(value);
}

inline bool parseInt(const std::string& text, int& value)
{
    double d = 0;
    if (!parseDouble(text, d) || d != std::floor(d) || std::abs(d) > 2.0e9)
    {
        return false;
    }
    value = static_cast<int>(d);
    return true;
}

inline bool parseBool(const std::string& text, bool& value)
{
    static const std::set<std::string> yes{"true", "yes", "on"}, no{"false", "no", "off"};
    if (yes.count(text))
    {
        value = true;
        return true;
    }
    if (no.count(text))
    {
        value = false;
        return true;
    }
    return false;
}

template<class T>
bool parseScalar(const YAML::Node& node, T& value);
template<>
inline bool parseScalar<double>(const YAML::Node& node, double& value)
{
    return node.IsScalar() && parseDouble(node.Scalar(), value);
}
template<>
inline bool parseScalar<int>(const YAML::Node& node, int& value)
{
    return node.IsScalar() && parseInt(node.Scalar(), value);
}
template<>
inline bool parseScalar<bool>(const YAML::Node& node, bool& value)
{
    return node.IsScalar() && parseBool(node.Scalar(), value);
}
template<>
inline bool parseScalar<std::string>(const YAML::Node& node, std::string& value)
{
    if (!node.IsScalar() || node.Scalar().empty())
    {
        return false;
    }
    value = node.Scalar();
    return true;
}

} // namespace dictionaryDetail
} // namespace mps
