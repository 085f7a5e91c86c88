// SPDX-License-Identifier: GPL-3.0-or-later
//- libFuzzer harness of the particle-file reader (readParticles, a .vtu read by VTK then checked
//  array by array): any bytes, written to a file and read. An mps::Error naming the file is the
//  expected answer to a bad file; anything else (another exception, a crash, a sanitizer
//  report, a hang) is a finding.
#include "core/Error.hpp"
#include "io/ParticleFile.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::filesystem::path file =
        std::filesystem::temp_directory_path() /
        ("mps-fuzz-" + std::to_string(::getpid()) + ".vtu");
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try
    {
        mps::readParticles(file);
    }
    catch (const mps::Error&)
    {
    }
    return 0;
}
