// SPDX-License-Identifier: GPL-3.0-or-later
#include "scheme/SchemeSettings.hpp"

#include "boundary/surfaceDetection.hpp"
#include "core/Log.hpp"
#include "pressure/pressurePoissonSource.hpp"

#include <algorithm>

namespace mps
{
SchemeSettings SchemeSettings::read(const Dictionary& dict)
{
    SchemeSettings s;
    // A radius below 1 l0 would see no lattice neighbour; above 10 l0 nobody means it.
    const Check<double> radius = openInterval(1.0, 10.0);
    const Dictionary radii = dict.subDict("radius");
    s.radiusNumberDensity = radii.get<double>("numberDensity", radius);
    s.radiusGradient = radii.getOrDefault<double>("gradient", s.radiusNumberDensity, radius);
    s.radiusLaplacian = radii.get<double>("laplacian", radius);
    s.gradient = gradientVariant(dict.getWord("gradient", gradientVariantNames()));
    s.correctedRepulsion = mps::correctedRepulsion(
        dict.getWordOrDefault("correctedRepulsion", "pMin", correctedRepulsionNames()));
    // `none` with eq. (7) or (8) would do nothing: their pair sums are their repulsion.
    if (s.correctedRepulsion == CorrectedRepulsion::none && !isCorrected(s.gradient))
    {
        dict.error("correctedRepulsion", std::string("applies to gradient corrected or "
                                                     "correctedFluid only, not ") +
                                             name(s.gradient));
    }
    s.sourceTerm = dict.getWordOrDefault("sourceTerm", "numberDensity", sourceTermNames());
    // Read whatever the source term, so switching sourceTerm needs no other edit.
    // 0: the velocity divergence alone (the projection's energy bound needs it).
    s.mixedGamma = dict.getOrDefault<double>("mixedGamma", 0.01, halfOpenInterval(0, 1));
    s.sourceRelaxation =
        dict.getOrDefault<double>("sourceRelaxation", 1.0, leftOpenInterval(0, 1));
    s.pressureLaplacian =
        dict.getWordOrDefault("pressureLaplacian", "standard", pressureLaplacianNames());
    s.wallPressure = mps::wallPressure(
        dict.getWordOrDefault("wallPressure", "zeroFlux", wallPressureNames()));
    s.dummyPressure = mps::dummyPressure(
        dict.getWordOrDefault("dummyPressure", "none", dummyPressureNames()));
    const Dictionary surface = dict.subDict("surfaceDetection");
    s.surfaceDetection = surface.getWord("type", surfaceDetectionNames());
    s.beta = surface.get<double>("beta", openInterval(0, 1));
    s.alpha = surface.getOrDefault<double>("alpha", 0.9, openInterval(0, 1));
    s.sparse = surface.getOrDefault<double>("sparse", 0.0, halfOpenInterval(0, 1));
    s.xmpsEpsilon = dict.getOrDefault<double>("xmpsEpsilon", 0.0, halfOpenInterval(0, 1));
    s.xmpsReferenceDeltaT = dict.getOrDefault<double>(
        "xmpsReferenceDeltaT", 0.0,
        Check<double>{[](const double& t) { return t >= 0 && t <= 1; }, "a time in [0, 1] s"});
    s.clipNegativePressure =
        dict.getWordOrDefault("negativePressure", "keep", {"keep", "clip"}) == "clip";
    // Read whatever the Laplacian, as mixedGamma is, so switching needs no other edit.
    s.projectionStabilization =
        dict.getOrDefault<double>("projectionStabilization", 0.0, closedInterval(0, 10));
    s.checkProjection(dict);
    s.viscousTerm =
        mps::viscousTerm(dict.getWordOrDefault("viscousTerm", "atStart", viscousTermNames()));
    if (const auto collision = dict.optionalSubDict("collision"))
    {
        s.collision.enabled = true;
        s.collision.distance = collision->get<double>("distance", openInterval(0, 1));
        s.collision.wallDistance = collision->getOrDefault<double>(
            "wallDistance", s.collision.distance, openInterval(0, 1));
        s.collision.restitution = collision->get<double>("restitution", closedInterval(0, 1));
        s.collision.wallResponse = mps::wallResponse(
            collision->getWordOrDefault("wallResponse", "equalMass", wallResponseNames()));
    }
    if (const auto shifting = dict.optionalSubDict("shifting"))
    {
        s.shifting.enabled = true;
        // Lind et al. (2012) find A = 1 to 6 stable; 0 < A <= 10 allows for coarser lattices.
        s.shifting.coefficient = shifting->getOrDefault<double>(
            "coefficient", s.shifting.coefficient, leftOpenInterval(0, 10));
        s.shifting.maxShift =
            shifting->getOrDefault<double>("maxShift", s.shifting.maxShift, openInterval(0, 1));
        s.shifting.nearSurface = mps::shiftNearSurface(
            shifting->getWordOrDefault("nearSurface", "full", shiftNearSurfaceNames()));
    }
    if (const auto sps = dict.optionalSubDict("subParticleScale"))
    {
        s.subParticleScale.enabled = true;
        // The literature's Cs lies in 0.1 to 0.2; (0, 0.5] leaves room, not ten times that.
        s.subParticleScale.smagorinskyConstant = sps->getOrDefault<double>(
            "smagorinskyConstant", s.subParticleScale.smagorinskyConstant,
            leftOpenInterval(0, 0.5));
    }
    return s;
}

//- divergenceOfGradient is an exact projection only with the operators it is built from
//  (pressure/divergenceOfGradient.hpp); with any other choice below it would be a Laplacian
//  twice as wide for nothing.
void SchemeSettings::checkProjection(const Dictionary& dict) const
{
    if (!isProjection())
    {
        return;
    }
    const auto require = [&](bool met, const std::string& what)
    {
        if (!met)
        {
            dict.error("pressureLaplacian", "divergenceOfGradient needs " + what);
        }
    };
    require(gradient == GradientVariant::symmetric || gradient == GradientVariant::corrected,
            std::string("gradient symmetric or corrected (a linear G over the walls too), "
                        "not ") + name(gradient));
    require(gradient != GradientVariant::corrected ||
                correctedRepulsion == CorrectedRepulsion::none,
            "correctedRepulsion none with gradient corrected (G is the fit alone)");
    require(sourceTerm == "mixed",
            "sourceTerm mixed (the velocity divergence), not " + sourceTerm);
    require(!clipNegativePressure, "negativePressure keep (clipping breaks the projection)");
    require(wallPressure == WallPressure::zeroFlux,
            "wallPressure zeroFlux (the walls' zero velocity in the divergence)");
    require(dummyPressure == DummyPressure::none,
            "dummyPressure none (the dummies carry P = 0 in both operators)");
}

bool SchemeSettings::isProjection() const
{
    return mps::pressureLaplacian(pressureLaplacian) == PressureLaplacian::divergenceOfGradient;
}

SourceTermSettings SchemeSettings::sourceTermSettings() const
{
    return {mps::sourceTerm(sourceTerm), mixedGamma, sourceRelaxation};
}

SurfaceDetectionSettings SchemeSettings::surfaceDetectionSettings() const
{
    return {mps::surfaceDetection(surfaceDetection), beta, alpha, sparse};
}

std::string SchemeSettings::summary() const
{
    std::string text;
    text += format("    radius            re_n %.3g, re_grad %.3g, re_lap %.3g (x l0)\n",
                   radiusNumberDensity, radiusGradient, radiusLaplacian);
    text += format("    gradient          %s", name(gradient));
    text += isCorrected(gradient)
                ? format(", repulsion %s\n",
                         correctedRepulsionNames()[static_cast<std::size_t>(correctedRepulsion)]
                             .c_str())
                : std::string("\n");
    text += format("    sourceTerm        %s", sourceTerm.c_str());
    text += sourceTerm == "mixed" ? format(", gamma %.3g", mixedGamma) : std::string();
    text += format(", relaxation %.3g\n", sourceRelaxation);
    text += format("    pressureLaplacian %s", pressureLaplacian.c_str());
    text += isProjection() ? format(", stabilization %.3g\n", projectionStabilization)
                           : std::string("\n");
    text += format("    wallPressure      %s\n",
                   wallPressureNames()[static_cast<std::size_t>(wallPressure)].c_str());
    text += format("    dummyPressure     %s\n",
                   dummyPressureNames()[static_cast<std::size_t>(dummyPressure)].c_str());
    text += format("    surfaceDetection  %s, beta %.3g", surfaceDetection.c_str(), beta);
    text += surfaceDetection != "distribution" ? std::string("\n")
            : sparse > 0 ? format(", alpha %.3g, sparse %.3g\n", alpha, sparse)
                         : format(", alpha %.3g\n", alpha);
    text += xmpsEpsilon == 0 ? std::string("    velocity          MPS (no XMPS smoothing)\n")
            : xmpsReferenceDeltaT > 0
                ? format("    velocity          XMPS, epsilon %.3g per %.3g s (eps dt / %.3g s, "
                         "at most %.3g)\n",
                         xmpsEpsilon, xmpsReferenceDeltaT, xmpsReferenceDeltaT,
                         maxXmpsStepEpsilon)
                : format("    velocity          XMPS, epsilon %.3g per step\n", xmpsEpsilon);
    text += format("    negativePressure  %s\n", clipNegativePressure ? "clip" : "keep");
    text += format("    viscousTerm       %s\n",
                   viscousTermNames()[static_cast<std::size_t>(viscousTerm)].c_str());
    text += collision.enabled ? format("    collision         distance %.3g l0, wallDistance %.3g l0, "
                                       "restitution %.3g, wallResponse %s\n",
                                       collision.distance, collision.wallDistance,
                                       collision.restitution,
                                       wallResponseNames()[static_cast<std::size_t>(
                                           collision.wallResponse)].c_str())
                              : std::string("    collision         off\n");
    text += shifting.enabled ? format("    shifting          coefficient %.3g, maxShift %.3g l0, "
                                      "nearSurface %s\n",
                                      shifting.coefficient, shifting.maxShift,
                                      shiftNearSurfaceNames()[static_cast<std::size_t>(
                                          shifting.nearSurface)].c_str())
                             : std::string("    shifting          off\n");
    text += subParticleScale.enabled
                ? format("    subParticleScale  Smagorinsky, Cs %.3g\n",
                         subParticleScale.smagorinskyConstant)
                : std::string("    subParticleScale  off\n");
    return text;
}
Scalar SchemeSettings::xmpsEpsilonFor(Scalar dt) const
{
    if (xmpsReferenceDeltaT <= 0)
    {
        return xmpsEpsilon;
    }
    return std::min(xmpsEpsilon * dt / xmpsReferenceDeltaT, maxXmpsStepEpsilon);
}
} // namespace mps
