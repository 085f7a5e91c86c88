// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/Arguments.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <sstream>

namespace mps
{
namespace
{
std::string validNames(const std::vector<Option>& options)
{
    std::string names;
    for (const auto& o : options)
    {
        names += (names.empty() ? "-" : " -") + o.name;
    }
    return names;
}
} // namespace

Arguments::Arguments(int argc, char* argv[], std::string usage, std::vector<Option> options)
    : executable_(argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "mps"),
      usage_(std::move(usage)), options_(std::move(options))
{
    options_.insert(options_.begin(), {{"case", "DIR", "case folder (default: current folder)"},
                                       {"help", "", "print this help and exit"}});
    for (int k = 1; k < argc; ++k)
    {
        std::string word = argv[k];
        if (word.rfind("--", 0) == 0)
        {
            word.erase(0, 1);
        }
        const auto option = std::find_if(options_.begin(), options_.end(), [&](const Option& o)
                                         { return !word.empty() && word == "-" + o.name; });
        if (option == options_.end())
        {
            throw InputError("command line", "unknown option '" + std::string(argv[k]) +
                                                 "'; valid options are: " +
                                                 validNames(options_));
        }
        if (option->argument.empty())
        {
            values_[option->name] = "";
        }
        else
        {
            if (k + 1 >= argc)
            {
                throw InputError("command line", "option -" + option->name + " needs " +
                                                     option->argument);
            }
            values_[option->name] = argv[++k];
        }
    }
}

std::string Arguments::help() const
{
    std::ostringstream out;
    out << usage_ << "\nOptions:\n";
    for (const auto& o : options_)
    {
        std::string left = "  -" + o.name + (o.argument.empty() ? "" : " " + o.argument);
        left.resize(std::max<std::size_t>(left.size() + 2, 22), ' ');
        out << left << o.help << '\n';
    }
    return out.str();
}

bool Arguments::found(const std::string& name) const { return values_.count(name) > 0; }

std::optional<std::string> Arguments::value(const std::string& name) const
{
    const auto it = values_.find(name);
    if (it == values_.end())
    {
        return std::nullopt;
    }
    return it->second;
}

std::optional<long> Arguments::positiveInteger(const std::string& name) const
{
    const auto text = value(name);
    if (!text)
    {
        return std::nullopt;
    }
    char* end = nullptr;
    const long n = std::strtol(text->c_str(), &end, 10);
    if (text->empty() || *end != '\0' || n <= 0)
    {
        throw InputError("command line", "option -" + name + ": expected a positive integer, "
                                             "found '" + *text + "'");
    }
    return n;
}

std::filesystem::path Arguments::casePath() const
{
    const std::filesystem::path dir = value("case").value_or(".");
    if (!std::filesystem::is_directory(dir))
    {
        throw InputError("command line", "case folder '" + dir.string() + "' does not exist");
    }
    return std::filesystem::absolute(dir).lexically_normal();
}
} // namespace mps
