// SPDX-License-Identifier: GPL-3.0-or-later
//- libFuzzer harness of the dictionary reader: any bytes, parsed as a case dictionary and read
//  by every reader of mpsFoam (controlDict, mpsSchemes, mpsSolution, transportProperties, g,
//  sampleDict). An mps::Error (an input error with its place) is the expected answer to bad
//  input; anything else that escapes (another exception, a crash, a sanitizer report, a hang)
//  is a finding. The particle generator is left out: a valid dictionary may ask it for 10^12
//  lattice points, which is work, not a bug.
#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"
#include "sampling/Sampler.hpp"
#include "simulation/RunControl.hpp"
#include "simulation/readParameters.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace
{
template<class Read>
void readWith(const std::string& text, const Read& read)
{
    try
    {
        const mps::Dictionary dict = mps::Dictionary::fromString(text, "fuzz");
        read(dict);
        dict.checkUnknownKeys();
    }
    catch (const mps::Error&)
    {
    }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    readWith(text, [](const mps::Dictionary& d) { mps::readRunControl(d); });
    readWith(text, [](const mps::Dictionary& d) { mps::readSchemes(d); });
    readWith(text, [](const mps::Dictionary& d) { mps::readPressureSolver(d); });
    readWith(text,
             [](const mps::Dictionary& d)
             {
                 mps::MpsParameters parameters;
                 mps::readTransportProperties(d, parameters);
                 mps::readGravity(d);
             });
    readWith(text, [](const mps::Dictionary& d) { mps::readProbeSets(d, mps::ProbeContext{}); });
    // The generic accessors on every key, whatever it holds.
    readWith(text,
             [](const mps::Dictionary& d)
             {
                 for (const std::string& key : d.keys())
                 {
                     try { d.get<double>(key); } catch (const mps::Error&) {}
                     try { d.get<int>(key); } catch (const mps::Error&) {}
                     try { d.get<bool>(key); } catch (const mps::Error&) {}
                     try { d.get<mps::Vector>(key); } catch (const mps::Error&) {}
                     try { d.get<std::vector<std::string>>(key); } catch (const mps::Error&) {}
                     try { d.subDictList(key); } catch (const mps::Error&) {}
                     try { d.where(key); d.subDict(key).keys(); } catch (const mps::Error&) {}
                 }
             });
    return 0;
}
