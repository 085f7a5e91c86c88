// SPDX-License-Identifier: GPL-3.0-or-later
//- mpsFoam: the MPS / XMPS solver for incompressible free-surface flow (Zhang & Wan 2011).
//
//  Reads system/controlDict, system/mpsSchemes, system/mpsSolution, constant/transportProperties,
//  constant/g and the particles of the start time (0/particles.vtu, or the latest time folder
//  with `startFrom: latestTime`), then advances in time, writing <time>/particles.vtu and
//  particles.pvd at every write time and probe CSV files under postProcessing/.
//
//  Usage
//      mpsFoam [-case DIR] [-steps N]
//  Examples
//      mpsFoam                      # run the case in the current folder
//      mpsFoam -case damBreak -steps 10
//  SIGINT or SIGTERM (Ctrl-C, kill) writes the present state, then stops; `startFrom:
//  latestTime` continues from it.
#include "core/Arguments.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "simulation/Simulation.hpp"

#include <csignal>

namespace
{
volatile std::sig_atomic_t stopRequested = 0;

void requestStop(int) { stopRequested = 1; }

const char* usage = R"(mpsFoam: MPS / XMPS solver for incompressible free-surface flow.

Usage: mpsFoam [-case DIR] [-steps N]
  Reads the case's system/ and constant/ dictionaries and its start-time particles, then
  advances in time, writing <time>/particles.vtu, particles.pvd and postProcessing/ probes.
  Ctrl-C or SIGTERM writes the present state and stops; startFrom latestTime continues.
)";
} // namespace

int main(int argc, char* argv[])
{
    try
    {
        const mps::Arguments args(argc, argv, usage,
                                  {{"steps", "N", "stop after N time steps (and write)"}});
        if (args.helpRequested())
        {
            mps::Info << args.help();
            return 0;
        }
        mps::Simulation simulation(mps::CaseFolder(args.casePath()), args.positiveInteger("steps"));
        mps::Info << simulation.header() << "\nStarting time loop\n" << std::flush;
        std::signal(SIGINT, requestStop);
        std::signal(SIGTERM, requestStop);

        simulation.sample();
        while (simulation.running() && !stopRequested)
        {
            simulation.advance();
            simulation.sample();
            simulation.writeIfWriteTime();
            mps::Info << simulation.progressLine() << std::flush;
        }
        simulation.write();
        mps::Info << simulation.progressLine(true);
        if (stopRequested)
        {
            mps::Info << "Stopped on request at time " << simulation.time().time()
                      << " s; the state is written.\n";
        }
        mps::Info << '\n' << simulation.summary() << "End\n";
        return 0;
    }
    catch (const mps::Error& e)
    {
        mps::Warning << "Error: " << e.what() << std::endl;
        return 1;
    }
    catch (const std::exception& e) // file-system and allocation failures
    {
        mps::Warning << "Error: " << e.what() << std::endl;
        return 1;
    }
}
