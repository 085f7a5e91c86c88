// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/CaseFolder.hpp"

#include "core/Error.hpp"
#include "io/PvdIndex.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <tuple>

namespace mps
{
namespace
{
const char* const particleFileName = "particles.vtu";

struct TimeFolder
{
    double time;
    std::string name;
};

//- The folder name as a time, if the whole name is a finite number ("0.05", "1"; not "0.05a").
std::optional<double> parseTime(const std::string& name)
{
    double value = 0;
    const char* end = name.data() + name.size();
    const auto [stop, error] = std::from_chars(name.data(), end, value);
    if (name.empty() || error != std::errc() || stop != end || !std::isfinite(value))
    {
        return std::nullopt;
    }
    return value;
}

//- Time folders holding a particle file, by time. Should two names give one time ("0.1" and
//  "0.10"), the one timeName would write is kept.
std::vector<TimeFolder> timeFolders(const std::filesystem::path& root)
{
    std::vector<TimeFolder> folders;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(root, error))
    {
        const std::string name = entry.path().filename().string();
        const auto time = parseTime(name);
        if (time && std::filesystem::is_regular_file(entry.path() / particleFileName, error))
        {
            folders.push_back({*time, name});
        }
    }
    const auto order = [](const TimeFolder& f)
    { return std::make_tuple(f.time, f.name != timeName(f.time), f.name); };
    std::sort(folders.begin(), folders.end(),
              [&order](const TimeFolder& a, const TimeFolder& b) { return order(a) < order(b); });
    const auto last = std::unique(folders.begin(), folders.end(),
                                  [](const TimeFolder& a, const TimeFolder& b)
                                  { return a.time == b.time; });
    folders.erase(last, folders.end());
    return folders;
}
} // namespace

CaseFolder::CaseFolder(std::filesystem::path root) : root_(std::move(root)) {}

std::filesystem::path CaseFolder::system(const std::string& name) const
{
    return root_ / "system" / name;
}

std::filesystem::path CaseFolder::constant(const std::string& name) const
{
    return root_ / "constant" / name;
}

std::filesystem::path CaseFolder::timeFolder(double time) const
{
    return root_ / timeName(time);
}

std::filesystem::path CaseFolder::particleFile(double time) const
{
    return timeFolder(time) / particleFileName;
}

std::vector<double> CaseFolder::times() const
{
    std::vector<double> result;
    for (const auto& folder : timeFolders(root_))
    {
        result.push_back(folder.time);
    }
    return result;
}

std::optional<double> CaseFolder::latestTime() const
{
    const auto all = times();
    return all.empty() ? std::nullopt : std::optional<double>(all.back());
}

void CaseFolder::writePvdIndex() const
{
    std::vector<PvdEntry> entries;
    for (const auto& folder : timeFolders(root_))
    {
        entries.push_back({folder.time, folder.name + "/" + particleFileName});
    }
    mps::writePvdIndex(root_, std::move(entries));
}

//- Fixed notation built from the 8 significant digits of %.7e, so that no time from 1e-6 to 1e6
//  (nor beyond) is ever named in exponent form, and 0.1 + 0.2 is named "0.3".
std::string timeName(double t)
{
    if (!std::isfinite(t))
    {
        throw Error("timeName: the time is not finite");
    }
    if (t == 0)
    {
        return "0"; // also for -0
    }
    char scientific[32];
    std::snprintf(scientific, sizeof scientific, "%.7e", std::fabs(t)); // "d.ddddddde±XX"
    std::string digits = std::string(1, scientific[0]) + std::string(scientific + 2, 7);
    const int exponent = std::atoi(scientific + 10);
    digits.erase(digits.find_last_not_of('0') + 1);

    std::string name = t < 0 ? "-" : "";
    if (exponent < 0)
    {
        return name + "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
    }
    const auto integerDigits = static_cast<std::size_t>(exponent) + 1;
    if (digits.size() <= integerDigits)
    {
        return name + digits + std::string(integerDigits - digits.size(), '0');
    }
    return name + digits.substr(0, integerDigits) + "." + digits.substr(integerDigits);
}
} // namespace mps
