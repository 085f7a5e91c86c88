// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Command-line options of the applications, OpenFOAM style: single dash, `-case DIR` and
//  `-help` always present. An unknown option lists the valid ones.
//
//  Example
//      Arguments args(argc, argv, usage, {{"steps", "N", "stop after N time steps"}});
//      if (args.helpRequested()) { std::cout << args.help(); return 0; }
//      const auto caseDir = args.casePath();
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mps
{
struct Option
{
    std::string name;     // without the dash
    std::string argument; // e.g. "N"; empty for a flag
    std::string help;
};

class Arguments
{
public:
    //- Throws InputError for an unknown option or a missing option argument.
    Arguments(int argc, char* argv[], std::string usage, std::vector<Option> options);

    bool helpRequested() const { return found("help"); }
    //- Usage text followed by the option table.
    std::string help() const;

    bool found(const std::string& name) const;
    std::optional<std::string> value(const std::string& name) const;
    //- Integer option value, with an error naming the option when it is not a positive integer.
    std::optional<long> positiveInteger(const std::string& name) const;

    //- The case folder: -case DIR, or the current directory. Must exist.
    std::filesystem::path casePath() const;

    const std::string& executable() const { return executable_; }

private:
    std::string executable_;
    std::string usage_;
    std::vector<Option> options_;
    std::map<std::string, std::string> values_;
};
} // namespace mps
