// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/ParticleFile.hpp"

#include "core/Error.hpp"
#include "io/GuardedVtuReader.hpp"
#include "io/VtkErrorCapture.hpp"
#include "io/VtuArrayReader.hpp"
#include "io/atomicWrite.hpp"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <numeric>
#include <string>

namespace mps
{
namespace
{
//- n tuples of 3 doubles copied from Eigen vectors (contiguous x, y, z each).
vtkSmartPointer<vtkDoubleArray> vectorArray(const char* name, const std::vector<Vector>& values)
{
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name);
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    double* out = array->GetPointer(0);
    for (const auto& v : values)
    {
        *out++ = v.x();
        *out++ = v.y();
        *out++ = v.z();
    }
    return array;
}

template<class VtkArray, class Values>
vtkSmartPointer<VtkArray> scalarArray(const char* name, const Values& values)
{
    auto array = vtkSmartPointer<VtkArray>::New();
    array->SetName(name);
    array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
    {
        array->SetValue(static_cast<vtkIdType>(i),
                        static_cast<typename VtkArray::ValueType>(values[i]));
    }
    return array;
}

//- One VTK_VERTEX per particle: without cells ParaView draws nothing in the Surface view.
vtkSmartPointer<vtkCellArray> vertexCells(std::size_t n)
{
    auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
    connectivity->SetNumberOfValues(static_cast<vtkIdType>(n));
    std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, vtkIdType(0));
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(vtkIdType(1), connectivity);
    return cells;
}

void checkConsistent(const std::filesystem::path& file, const Particles& particles)
{
    const std::size_t n = particles.size();
    if (particles.velocity.size() != n || particles.pressure.size() != n ||
        particles.numberDensity.size() != n || particles.type.size() != n ||
        particles.id.size() != n ||
        std::any_of(optionalArrays.begin(), optionalArrays.end(), [&](const OptionalArray& array)
                    {
                        const std::vector<Scalar>& values = particles.*array.values;
                        return !values.empty() && values.size() != n;
                    }))
    {
        throw Error(file.string() + ": cannot write particles whose arrays differ in length");
    }
    if (particles.dimension != 2 && particles.dimension != 3)
    {
        throw Error(file.string() + ": cannot write particles of dimension " +
                    std::to_string(particles.dimension));
    }
}

vtkSmartPointer<vtkUnstructuredGrid> toGrid(const Particles& particles, double time)
{
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble(); // vtkPoints defaults to Float32, which would lose digits
    points->SetData(vectorArray("Points", particles.position));
    grid->SetPoints(points);
    grid->SetCells(VTK_VERTEX, vertexCells(particles.size()));

    vtkPointData* pointData = grid->GetPointData();
    pointData->AddArray(vectorArray("velocity", particles.velocity));
    pointData->AddArray(scalarArray<vtkDoubleArray>("pressure", particles.pressure));
    pointData->AddArray(scalarArray<vtkDoubleArray>("numberDensity", particles.numberDensity));
    pointData->AddArray(scalarArray<vtkIntArray>("type", particles.type));
    pointData->AddArray(scalarArray<vtkTypeInt64Array>("id", particles.id));
    for (const OptionalArray& array : optionalArrays)
    {
        if (!(particles.*array.values).empty())
        {
            pointData->AddArray(scalarArray<vtkDoubleArray>(array.name, particles.*array.values));
        }
    }

    // TimeValue is the field-data name ParaView reads as the time of a lone .vtu file.
    grid->GetFieldData()->AddArray(scalarArray<vtkDoubleArray>("TimeValue", std::vector{time}));
    grid->GetFieldData()->AddArray(
        scalarArray<vtkIntArray>("dimension", std::vector{particles.dimension}));
    return grid;
}

void writeGrid(vtkUnstructuredGrid* grid, const std::filesystem::path& file)
{
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    vtkNew<VtkErrorCapture> errors;
    errors->watch(writer);
    writer->SetFileName(file.c_str());
    writer->SetInputData(grid);
    // Raw appended binary, uncompressed: the fastest mode. Measured for 70,000 particles (2
    // cores, fsync included): 11 ms, 6.5 MB; LZ4 15 ms, 4.7 MB; zlib 120 ms, 3.6 MB; inline
    // base64 (SetDataModeToBinary) 43 ms, 8.7 MB and 9x slower to read back.
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    if (writer->Write() != 1 || errors->hasErrors())
    {
        throw Error(file.string() + ": cannot write particles: " + errors->firstError());
    }
}

//- Loads file into a grid; missing files and VTK read faults become InputErrors.
vtkSmartPointer<vtkUnstructuredGrid> readGrid(const std::filesystem::path& file)
{
    const std::string where = file.string();
    if (!std::filesystem::exists(file))
    {
        throw InputError(where, "no such file");
    }
    if (!std::filesystem::is_regular_file(file))
    {
        throw InputError(where, "not a regular file");
    }
    vtkNew<GuardedVtuReader> reader; // refuses declared sizes the file cannot hold
    vtkNew<VtkErrorCapture> errors;
    errors->watch(reader);
    reader->SetParserErrorObserver(errors);
    reader->SetReaderErrorObserver(errors);
    if (reader->CanReadFile(where.c_str()) == 0)
    {
        throw InputError(where, "not a VTK XML unstructured grid (.vtu) file");
    }
    reader->SetFileName(where.c_str());
    reader->setFileBytes(std::filesystem::file_size(file));
    reader->Update();
    if (reader->GetErrorCode() != 0 || errors->hasErrors())
    {
        throw InputError(where, "cannot read the .vtu file: " + errors->firstError());
    }
    return reader->GetOutput();
}
} // namespace

void writeParticles(const std::filesystem::path& file, const Particles& particles, double time)
{
    checkConsistent(file, particles);
    const auto grid = toGrid(particles, time);
    atomicWrite(file, [&grid](const std::filesystem::path& temporary)
                { writeGrid(grid, temporary); });
}

ParticleState readParticles(const std::filesystem::path& file)
{
    const auto grid = readGrid(file);
    const VtuArrayReader in(file, grid);
    ParticleState state;
    Particles& particles = state.particles;
    particles.position = in.points();
    particles.velocity = in.vectors("velocity");
    particles.pressure = in.scalars("pressure");
    particles.numberDensity = in.scalars("numberDensity");
    particles.type = in.types("type");
    particles.id = in.labels("id");
    // Written only where a scheme fills them: unclippedPressure so that a restart starts its
    // first solve from the same guess as the uninterrupted run; eddyViscosity, recomputed
    // before each use, for the round trip.
    for (const OptionalArray& array : optionalArrays)
    {
        if (in.hasPointArray(array.name))
        {
            particles.*array.values = in.scalars(array.name);
        }
    }

    const auto time = in.fieldValue("TimeValue");
    if (!time)
    {
        in.fail("missing field data 'TimeValue' (the time of the particles)");
    }
    state.time = *time;
    // Files from before `dimension` was written, and hand-made ones, are taken as 3D.
    const double dimension = in.fieldValue("dimension").value_or(3);
    if (dimension != 2 && dimension != 3)
    {
        in.fail("field data 'dimension' is " + std::to_string(dimension) + "; expected 2 or 3");
    }
    particles.dimension = static_cast<int>(dimension);
    return state;
}
} // namespace mps
