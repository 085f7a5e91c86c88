// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulation/readParameters.hpp"

#include "kernel/ReferenceValues.hpp"

namespace mps
{
SchemeSettings readSchemes(const Dictionary& mpsSchemes)
{
    SchemeSettings schemes = SchemeSettings::read(mpsSchemes);
    mpsSchemes.checkUnknownKeys();
    return schemes;
}

std::unique_ptr<PressureSolver> readPressureSolver(const Dictionary& mpsSolution)
{
    auto solver = makePressureSolver(mpsSolution.subDict("pressure"));
    mpsSolution.checkUnknownKeys();
    return solver;
}

void readTransportProperties(const Dictionary& transportProperties, MpsParameters& parameters)
{
    parameters.rho = transportProperties.get<double>("rho", positive());
    parameters.nu = transportProperties.get<double>("nu", nonNegative());
    transportProperties.checkUnknownKeys();
}

Vector readGravity(const Dictionary& g)
{
    const Vector value = g.get<Vector>("g");
    g.checkUnknownKeys();
    return value;
}

std::unique_ptr<SemiImplicitStep> makeSemiImplicitStep(const CaseFolder& caseFolder,
                                                       int dimension)
{
    const Dictionary particleGenDict = Dictionary::fromFile(caseFolder.system("particleGenDict"));
    MpsParameters parameters;
    parameters.dimension = dimension;
    parameters.l0 = particleGenDict.get<double>("spacing", positive());
    const SchemeSettings schemes =
        readSchemes(Dictionary::fromFile(caseFolder.system("mpsSchemes")));
    parameters.reNumberDensity = schemes.radiusNumberDensity * parameters.l0;
    parameters.reGradient = schemes.radiusGradient * parameters.l0;
    parameters.reLaplacian = schemes.radiusLaplacian * parameters.l0;
    parameters.reference = referenceValues(dimension, parameters.l0, parameters.reNumberDensity,
                                           parameters.reGradient, parameters.reLaplacian);
    readTransportProperties(Dictionary::fromFile(caseFolder.constant("transportProperties")),
                            parameters);
    parameters.g = readGravity(Dictionary::fromFile(caseFolder.constant("g")));
    auto solver = readPressureSolver(Dictionary::fromFile(caseFolder.system("mpsSolution")));
    return std::make_unique<SemiImplicitStep>(parameters, schemes, std::move(solver));
}
} // namespace mps
