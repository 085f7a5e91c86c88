// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/PressureSolver.hpp"

namespace mps
{
const std::vector<std::string>& pressureSolverNames()
{
    static const std::vector<std::string> names{"PCG", "cholmod"};
    return names;
}

std::unique_ptr<PressureSolver> makePressureSolver(const Dictionary& dict)
{
    const std::string type = dict.getWordOrDefault("solver", "PCG", pressureSolverNames());
    if (type == "cholmod")
    {
        return makeCholmodSolver(dict);
    }
    return makeConjugateGradientSolver(dict);
}
} // namespace mps
