// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/readGmshSurface.hpp"

#include "core/Error.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cctype>
#include <mutex>
#include <unordered_map>

namespace mps
{
namespace
{
std::string lowerExtension(const std::filesystem::path& file)
{
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

bool needsMeshing(const std::string& ext)
{
    return ext == ".geo" || ext == ".step" || ext == ".stp" || ext == ".brep";
}

//- Initialises gmsh quietly and finalises it on every exit path.
class GmshSession
{
public:
    GmshSession()
    {
        gmsh::initialize(0, nullptr, false);
        gmsh::option::setNumber("General.Terminal", 0);
    }
    ~GmshSession() { gmsh::finalize(); }
    GmshSession(const GmshSession&) = delete;
    GmshSession& operator=(const GmshSession&) = delete;
};

void appendElements(int type, const std::vector<int>& corners,
                    const std::unordered_map<std::size_t, Vector>& node, TriangleSurface& surface)
{
    std::vector<std::size_t> tags, nodeTags;
    gmsh::model::mesh::getElementsByType(type, tags, nodeTags);
    const std::size_t perElement = type == 2 ? 3 : 4;
    for (std::size_t e = 0; e + perElement <= nodeTags.size(); e += perElement)
    {
        const auto at = [&](int k) { return node.at(nodeTags[e + k]); };
        surface.addTriangle(at(corners[0]), at(corners[1]), at(corners[2]));
        if (perElement == 4)
        {
            surface.addTriangle(at(0), at(2), at(3));
        }
    }
}
} // namespace

const char* gmshSurfaceExtensions() { return ".stl .msh .geo .step .stp .brep"; }

bool isGmshSurfaceFile(const std::filesystem::path& file)
{
    const std::string ext = lowerExtension(file);
    return ext == ".stl" || ext == ".msh" || needsMeshing(ext);
}

TriangleSurface readGmshSurface(const std::filesystem::path& file, Scalar meshSize)
{
    // gmsh keeps one global model: reads must not interleave.
    static std::mutex gmshMutex;
    const std::lock_guard lock(gmshMutex);
    const GmshSession session;
    TriangleSurface surface;
    try
    {
        gmsh::option::setNumber("Mesh.MeshSizeMax", meshSize);
        gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 48);
        gmsh::open(file.string());
        std::vector<std::size_t> tags, nodeTags;
        gmsh::model::mesh::getElementsByType(2, tags, nodeTags);
        std::vector<std::size_t> quads, quadNodes;
        gmsh::model::mesh::getElementsByType(3, quads, quadNodes);
        if (tags.empty() && quads.empty() && needsMeshing(lowerExtension(file)))
        {
            gmsh::model::mesh::generate(2);
        }
        std::vector<std::size_t> nodeTagList;
        std::vector<double> coord, parametric;
        gmsh::model::mesh::getNodes(nodeTagList, coord, parametric, -1, -1, false, false);
        std::unordered_map<std::size_t, Vector> node;
        for (std::size_t n = 0; n < nodeTagList.size(); ++n)
        {
            node[nodeTagList[n]] = Vector(coord[3 * n], coord[3 * n + 1], coord[3 * n + 2]);
        }
        appendElements(2, {0, 1, 2}, node, surface);
        appendElements(3, {0, 1, 2}, node, surface);
    }
    catch (...)
    {
        std::string last;
        gmsh::logger::getLastError(last);
        throw Error("gmsh could not read '" + file.string() + "'" +
                    (last.empty() ? std::string() : ": " + last));
    }
    return surface;
}
} // namespace mps
