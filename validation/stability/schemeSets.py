# SPDX-License-Identifier: GPL-3.0-or-later
"""The scheme sets of the stability study (README.md, "Scheme sets"): each a few keys of the
damBreak tutorial's system/mpsSchemes changed, by name, and apply_schemes, which writes a set
into a case's mpsSchemes."""
from __future__ import annotations

import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "damBreak"))

import damBreakRun  # noqa: E402  (set_key: edits YAML keys, keeping comments)

KEEP = "keep the tutorial's block"
#: The tutorial's shifting block with A pinned at 2, as the sets that name it were measured,
#: whatever the damBreak tutorial takes (it had A = 4 from 2026-12-21 to 12-22:
#: tutorials/damBreak/README.md, "Particle shifting").
SHIFTING_AS_MEASURED = {"shifting": KEEP, "shifting.coefficient": 2}
#: What every set but "current" starts from: the tutorials' schemes before this study.
BASE = {"shifting": None, "surfaceDetection.type": "numberDensity", "surfaceDetection.alpha": 0.9,
        "xmpsReferenceDeltaT": None}
#: scheme set -> {dotted mpsSchemes key: value} applied to the damBreak tutorial's schemes;
#: None removes the key (e.g. the collision block). Every set but "current" starts from BASE
#: (no shifting, surface by number density; the "current" sets start from the tutorials' as they
#: are) unless it says otherwise (KEEP keeps the
#: tutorial's block), so that the sets stay what they were when the study began.
SCHEMES: dict[str, tuple[str, dict]] = {
    "current": ("the tutorials' mpsSchemes as they are in the repository", {}),
    "current-xmpsPerStep": ("the tutorials' mpsSchemes with XMPS's epsilon per step (no "
                            "xmpsReferenceDeltaT)", {"xmpsReferenceDeltaT": None}),
    "current-collision08": ("the tutorials' mpsSchemes with the collision reach 0.8 l0 instead "
                            "of 0.5 (the fine wet bed's close pairs, README)",
                            {"collision.distance": 0.8}),
    "current-atStart": ("the tutorials' mpsSchemes with the viscous term at r^n, the paper's "
                        "(viscousTerm atStart: the damBreak tutorial's until 7b3f86a, 2026-12-22)",
                        {"viscousTerm": "atStart"}),
    "current-sparse05": ("current-atStart with surfaceDetection.sparse 0.5 (a particle with "
                         "n <= 0.5 n0 is surface whatever F: the fine wet bed's spray pair, "
                         "README)", {"surfaceDetection.sparse": 0.5, "viscousTerm": "atStart"}),
    "current-atPredicted": ("the tutorials' mpsSchemes with viscousTerm atPredicted (the viscous "
                            "term on the pairs at r*: scheme/viscousTerm.hpp; the damBreak "
                            "tutorial's since 7b3f86a)", {"viscousTerm": "atPredicted"}),
    "current-sparse05-atPredicted": ("current-sparse05 with viscousTerm atPredicted",
                                     {"surfaceDetection.sparse": 0.5,
                                      "viscousTerm": "atPredicted"}),
    "current-reflect": ("the tutorials' mpsSchemes with collision.wallResponse reflect (off a "
                        "wall, the fluid particle takes the whole impulse: its approach along "
                        "the contacts' mean normal reversed by e; boundary/collision.hpp)",
                        {"collision.wallResponse": "reflect"}),
    "current-stillTank": ("the tutorials' mpsSchemes with the stillTank tutorial's three keys: "
                          "gradient correctedFluid, correctedRepulsion none, wallPressure "
                          "hydrostatic (tutorials/stillTank)",
                          {"gradient": "correctedFluid", "correctedRepulsion": "none",
                           "wallPressure": "hydrostatic"}),
    "current-projection": ("the tutorials' mpsSchemes with the exact projection "
                           "(pressureLaplacian divergenceOfGradient, mixedGamma 0, the keys it "
                           "needs: negativePressure keep, dummyPressure none)",
                           {"pressureLaplacian": "divergenceOfGradient", "mixedGamma": 0,
                            "negativePressure": "keep", "dummyPressure": "none"}),
    "current-projection-eps01": ("current-projection with projectionStabilization 0.01 (3D "
                                 "needs it: PCG stalls at 0, pressure/divergenceOfGradient.hpp)",
                                 {"pressureLaplacian": "divergenceOfGradient", "mixedGamma": 0,
                                  "negativePressure": "keep", "dummyPressure": "none",
                                  "projectionStabilization": 0.01}),
    "current-projection-noShift": ("current-projection without particle shifting (the "
                                   "stage that moves particles outside the projection's bound)",
                                   {"pressureLaplacian": "divergenceOfGradient", "mixedGamma": 0,
                                    "negativePressure": "keep", "dummyPressure": "none",
                                    "shifting": None}),
    "current-projection-corrected": ("current-projection with the corrected gradient's fit as "
                                     "G (gradient corrected, correctedRepulsion none)",
                                     {"pressureLaplacian": "divergenceOfGradient",
                                      "mixedGamma": 0, "negativePressure": "keep",
                                      "dummyPressure": "none", "gradient": "corrected",
                                      "correctedRepulsion": "none"}),
    "current-projection-corrected-noShift": ("current-projection-corrected without particle "
                                             "shifting",
                                             {"pressureLaplacian": "divergenceOfGradient",
                                              "mixedGamma": 0, "negativePressure": "keep",
                                              "dummyPressure": "none", "gradient": "corrected",
                                              "correctedRepulsion": "none", "shifting": None}),
    "current-sps": ("the tutorials' mpsSchemes with the sub-particle-scale eddy viscosity, "
                    "Smagorinsky's Cs 0.12 (scheme/subParticleScale.hpp)",
                    {"subParticleScale.smagorinskyConstant": 0.12}),
    "current-shiftA3": ("the tutorials' mpsSchemes with particle shifting's A = 3 (the energy it "
                        "puts in, README \"Defaults chosen\")", {"shifting.coefficient": 3}),
    "current-shiftA4": ("the tutorials' mpsSchemes with particle shifting's A = 4 (damBreak's "
                        "from 2026-12-21 to 12-22)", {"shifting.coefficient": 4}),
    "current-tangential": ("the tutorials' mpsSchemes with shifting.nearSurface tangential (no "
                           "shift through the free surface)",
                           {"shifting.nearSurface": "tangential"}),
    "current-shiftA4-tangential": ("current-shiftA4 with shifting.nearSurface tangential",
                                   {"shifting.coefficient": 4,
                                    "shifting.nearSurface": "tangential"}),
    "current-gamma02": ("the tutorials' mpsSchemes with mixedGamma 0.02",
                        {"mixedGamma": 0.02}),
    "current-dummyPressure": ("the tutorials' mpsSchemes with the dummies carrying their nearest "
                              "wall particle's pressure (dummyPressure: nearestWall)",
                              {"dummyPressure": "nearestWall"}),
    "current-sparse": ("the tutorials' mpsSchemes with surfaceDetection.sparse 0.5 (README "
                       "\"Spray without pressure\"; the tutorials' since 90a2762)",
                       {"surfaceDetection.sparse": 0.5}),
    "current-noSparse": ("the tutorials' mpsSchemes with surfaceDetection.sparse 0 (the "
                         "dam-break tutorials' before 90a2762)", {"surfaceDetection.sparse": 0}),
    "tutorial": ("the tutorials' schemes before this study: mixed source, clip, collision, "
                 "XMPS, eq. 8, surface by number density",
                 {"surfaceDetection.type": "numberDensity"}),
    "paper": ("the paper's: numberDensity source, keep P < 0, no collision (XMPS, eq. 8)",
              {"sourceTerm": "numberDensity", "negativePressure": "keep", "collision": None}),
    "HS": ("tutorial with the higher-order source (Khayyer & Gotoh 2009)",
           {"sourceTerm": "higherOrder"}),
    "ECS": ("tutorial with HS + error compensation (Khayyer & Gotoh 2011)",
            {"sourceTerm": "errorCompensating"}),
    "HL": ("tutorial with the higher-order Laplacian (Khayyer & Gotoh 2010)",
           {"pressureLaplacian": "higherOrder"}),
    "ECS-HL": ("tutorial with ECS and HL", {"sourceTerm": "errorCompensating",
                                            "pressureLaplacian": "higherOrder"}),
    "count": ("tutorial, surface by neighbour count (beta 0.85)",
              {"surfaceDetection.type": "neighbourCount", "surfaceDetection.beta": 0.85}),
    "distribution": ("tutorial, surface by neighbour distribution (alpha 0.9)",
                     {"surfaceDetection.type": "distribution"}),
    "pMin": ("tutorial with gradient eq. 7 (pMin) instead of eq. 8", {"gradient": "pMin"}),
    "dist-HS": ("distribution with HS", {"surfaceDetection.type": "distribution",
                                         "sourceTerm": "higherOrder"}),
    "dist-ECS": ("distribution with ECS", {"surfaceDetection.type": "distribution",
                                           "sourceTerm": "errorCompensating"}),
    "dist-HL": ("distribution with HL", {"surfaceDetection.type": "distribution",
                                         "pressureLaplacian": "higherOrder"}),
    "shifting": ("tutorial with the tutorial's particle shifting (Lind et al. 2012; A 2, "
                 "0.2 l0)", SHIFTING_AS_MEASURED),
    "dist-shift": ("distribution with the tutorial's particle shifting (A 2)",
                   {"surfaceDetection.type": "distribution", **SHIFTING_AS_MEASURED}),
    "dist05-shift": ("distribution with alpha 0.5 and the tutorial's particle shifting (A 2)",
                     {"surfaceDetection.type": "distribution", "surfaceDetection.alpha": 0.5,
                      **SHIFTING_AS_MEASURED}),
    "corrected": ("tutorial with the corrected gradient (moment matrix)",
                  {"gradient": "corrected"}),
    "dist-corrected": ("distribution with the corrected gradient",
                       {"surfaceDetection.type": "distribution", "gradient": "corrected"}),
}


def apply_schemes(path: Path, scheme: str) -> None:
    text = path.read_text()
    current = scheme.startswith("current")
    edits = dict(SCHEMES[scheme][1]) if current else {**BASE, **SCHEMES[scheme][1]}
    for key, value in edits.items():
        if value == KEEP:
            continue
        if value is None:  # drop a block: its line and the indented lines under it
            text = re.sub(rf"(?m)^{re.escape(key)}:.*\n(?:[ ]+.*\n)*", "", text)
            continue
        path.write_text(text)
        try:
            damBreakRun.set_key(path, key, value)
        except KeyError:  # not there: a block's key goes first under its block
            block, _, sub = key.partition(".")
            header = rf"(?m)^({re.escape(block)}:.*\n)"
            if not sub:
                text += f"{key}: {value}\n"
            elif re.search(header, text):
                text = re.sub(header, rf"\g<1>    {sub}: {value}\n", text, count=1)
            else:  # nor its block: the block, with the key under it
                text += f"{block}:\n    {sub}: {value}\n"
            path.write_text(text)
        text = path.read_text()
    path.write_text(text)
