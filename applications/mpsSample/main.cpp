// SPDX-License-Identifier: GPL-3.0-or-later
//- mpsSample
//
//  Description
//      Samples the probe sets of system/sampleDict over the written time folders of a case:
//      the post-processing twin of mpsFoam's in-run sampling (the same Sampler and probes, so
//      the same numbers for the same particle state). Writes
//      postProcessing/<set>/<first sampled time>/<set>.csv, one row per time folder; an
//      existing file (from mpsFoam in-run sampling) is kept unless -overwrite is given.
//
//  Usage
//      mpsSample [-case DIR] [-latestTime | -time RANGES] [-overwrite]
//
//  Example
//      mpsSample -case tutorials/damBreak -latestTime
//      mpsSample -time 0.5:1 -overwrite
#include "core/Arguments.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/CaseFolder.hpp"
#include "sampling/sampleTimeFolders.hpp"
#include "sampling/selectTimes.hpp"

namespace
{
const char* const usage = R"(mpsSample

Description
    Samples the probe sets of system/sampleDict over the written time folders of a case, as
    mpsFoam does in-run, and writes postProcessing/<set>/<first sampled time>/<set>.csv with
    one row per time folder. The spacing l0 is system/particleGenDict's `spacing`.

Usage
    mpsSample [-case DIR] [-latestTime | -time RANGES] [-overwrite]
    RANGES: 0.5 (one time), 0.1:0.5 (ends included), 0.5: or :0.5, or a comma list of these.
)";
} // namespace

int main(int argc, char* argv[])
{
    try
    {
        const mps::Arguments args(
            argc, argv, usage,
            {{"latestTime", "", "only the latest time folder"},
             {"time", "RANGES", "the time folders to sample, e.g. 0.5:1 or 0,0.25,1:"},
             {"overwrite", "", "replace existing CSV files (e.g. those of in-run sampling)"}});
        if (args.helpRequested())
        {
            mps::Info << args.help();
            return 0;
        }
        if (args.found("latestTime") && args.found("time"))
        {
            throw mps::InputError("", "-latestTime and -time exclude each other");
        }
        const mps::CaseFolder caseFolder(args.casePath());
        const auto times =
            mps::selectTimes(caseFolder.times(), args.found("latestTime"), args.value("time"));
        const auto files = mps::sampleTimeFolders(
            caseFolder, times, args.found("overwrite"),
            [](double time) { mps::Info << "Time = " << mps::timeName(time) << '\n'; });
        for (const auto& file : files)
        {
            mps::Info << "Wrote " << file.string() << '\n';
        }
        mps::Info << "End\n";
        return 0;
    }
    catch (const mps::Error& e)
    {
        mps::Warning << "Error: " << e.what() << std::endl;
        return 1;
    }
}
