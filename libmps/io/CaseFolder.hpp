// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A case folder in the OpenFOAM manner: system/, constant/, and one folder per written time
//  ("0", "0.05", "1.25") holding particles.vtu. Time folder names are the time printed with up
//  to 8 significant digits and no trailing zeros, so names sort by value when parsed.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mps
{
class CaseFolder
{
public:
    explicit CaseFolder(std::filesystem::path root);

    const std::filesystem::path& root() const { return root_; }
    std::filesystem::path system(const std::string& name) const;   // root/system/name
    std::filesystem::path constant(const std::string& name) const; // root/constant/name
    std::filesystem::path timeFolder(double time) const;           // root/<timeName(time)>
    std::filesystem::path particleFile(double time) const;         // .../particles.vtu

    //- Times of the folders that hold a particles.vtu, in increasing order.
    std::vector<double> times() const;
    std::optional<double> latestTime() const;

    //- Rewrites particles.pvd from the time folders present on disk.
    void writePvdIndex() const;

private:
    std::filesystem::path root_;
};

//- "0", "0.05", "2.8": the time folder name of time t.
std::string timeName(double t);
} // namespace mps
