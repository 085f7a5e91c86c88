// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulation/readParameters.hpp"

#include "kernel/ReferenceValues.hpp"

namespace mps
{
std::unique_ptr<SemiImplicitStep> makeSemiImplicitStep(const CaseFolder& caseFolder,
                                                       int dimension)
{
    const Dictionary particleGenDict = Dictionary::fromFile(caseFolder.system("particleGenDict"));
    const Dictionary schemesDict = Dictionary::fromFile(caseFolder.system("mpsSchemes"));
    const Dictionary solutionDict = Dictionary::fromFile(caseFolder.system("mpsSolution"));
    const Dictionary transport =
        Dictionary::fromFile(caseFolder.constant("transportProperties"));
    const Dictionary gravity = Dictionary::fromFile(caseFolder.constant("g"));

    MpsParameters parameters;
    parameters.dimension = dimension;
    parameters.l0 = particleGenDict.get<double>("spacing", positive());
    const SchemeSettings schemes = SchemeSettings::read(schemesDict);
    parameters.reNumberDensity = schemes.radiusNumberDensity * parameters.l0;
    parameters.reGradient = schemes.radiusGradient * parameters.l0;
    parameters.reLaplacian = schemes.radiusLaplacian * parameters.l0;
    parameters.reference = referenceValues(dimension, parameters.l0, parameters.reNumberDensity,
                                           parameters.reGradient, parameters.reLaplacian);
    parameters.rho = transport.get<double>("rho", positive());
    parameters.nu = transport.get<double>("nu", nonNegative());
    parameters.g = gravity.get<Vector>("g");

    auto solver = makePressureSolver(solutionDict.subDict("pressure"));
    for (const auto* dict : {&schemesDict, &solutionDict, &transport, &gravity})
    {
        dict->checkUnknownKeys();
    }
    return std::make_unique<SemiImplicitStep>(parameters, schemes, std::move(solver));
}
} // namespace mps
