// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/VtuArrayReader.hpp"

#include "core/Error.hpp"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkType.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVariant.h>

#include <cmath>

namespace mps
{
namespace
{
std::string quoted(const char* name)
{
    return std::string("'") + name + "'";
}
} // namespace

VtuArrayReader::VtuArrayReader(const std::filesystem::path& file, vtkUnstructuredGrid* grid)
    : where_(file.string()), grid_(grid), n_(static_cast<std::size_t>(grid->GetNumberOfPoints()))
{
}

void VtuArrayReader::fail(const std::string& message) const
{
    throw InputError(where_, message);
}

std::vector<Vector> VtuArrayReader::points() const
{
    vtkPoints* points = grid_->GetPoints();
    if (!points || !points->GetData())
    {
        if (n_ > 0)
        {
            fail("has no point coordinates");
        }
        return {};
    }
    return toVectors(checked(points->GetData(), "the points", 3), "Points");
}

std::vector<Vector> VtuArrayReader::vectors(const char* name) const
{
    return toVectors(pointArray(name, 3), name);
}

std::vector<Scalar> VtuArrayReader::scalars(const char* name) const
{
    vtkDataArray* data = pointArray(name, 1);
    std::vector<Scalar> values(n_);
    for (std::size_t i = 0; i < n_; ++i)
    {
        values[i] = finite(data->GetComponent(static_cast<vtkIdType>(i), 0), name, i);
    }
    return values;
}

std::vector<ParticleType> VtuArrayReader::types(const char* name) const
{
    vtkDataArray* data = pointArray(name, 1);
    std::vector<ParticleType> values(n_);
    for (std::size_t i = 0; i < n_; ++i)
    {
        const double value = data->GetComponent(static_cast<vtkIdType>(i), 0);
        if (value != 0 && value != 1 && value != 2)
        {
            fail("point array " + quoted(name) + " holds " + vtkVariant(value).ToString() +
                 " at index " + std::to_string(i) + "; expected 0 (fluid), 1 (wall) or 2 (dummy)");
        }
        values[i] = static_cast<ParticleType>(static_cast<int>(value));
    }
    return values;
}

std::vector<Label> VtuArrayReader::labels(const char* name) const
{
    vtkDataArray* data = pointArray(name, 1);
    if (data->GetDataType() == VTK_FLOAT || data->GetDataType() == VTK_DOUBLE)
    {
        fail("point array " + quoted(name) + " must hold integers; found " +
             data->GetDataTypeAsString());
    }
    std::vector<Label> values(n_);
    for (std::size_t i = 0; i < n_; ++i)
    {
        values[i] = data->GetVariantValue(static_cast<vtkIdType>(i)).ToTypeInt64();
    }
    return values;
}

std::optional<double> VtuArrayReader::fieldValue(const char* name) const
{
    vtkDataArray* data = grid_->GetFieldData()->GetArray(name);
    if (!data)
    {
        return std::nullopt;
    }
    if (data->GetNumberOfValues() != 1)
    {
        fail("field data " + quoted(name) + " must hold exactly one value; it holds " +
             std::to_string(data->GetNumberOfValues()));
    }
    return finite(data->GetComponent(0, 0), name, 0);
}

bool VtuArrayReader::hasPointArray(const char* name) const
{
    return grid_->GetPointData()->GetAbstractArray(name) != nullptr;
}

vtkDataArray* VtuArrayReader::pointArray(const char* name, int components) const
{
    vtkAbstractArray* array = grid_->GetPointData()->GetAbstractArray(name);
    if (!array)
    {
        fail("missing point array " + quoted(name));
    }
    auto* data = vtkDataArray::SafeDownCast(array);
    if (!data)
    {
        fail("point array " + quoted(name) + " is not numeric");
    }
    return checked(data, "point array " + quoted(name), components);
}

vtkDataArray* VtuArrayReader::checked(vtkDataArray* data, const std::string& what,
                                      int components) const
{
    if (data->GetNumberOfComponents() != components)
    {
        fail(what + " has " + std::to_string(data->GetNumberOfComponents()) +
             " components; expected " + std::to_string(components));
    }
    if (static_cast<std::size_t>(data->GetNumberOfTuples()) != n_)
    {
        fail(what + " has " + std::to_string(data->GetNumberOfTuples()) +
             " tuples; expected one per point (" + std::to_string(n_) + ")");
    }
    return data;
}

std::vector<Vector> VtuArrayReader::toVectors(vtkDataArray* data, const char* name) const
{
    std::vector<Vector> values(n_);
    for (std::size_t i = 0; i < n_; ++i)
    {
        for (int c = 0; c < 3; ++c)
        {
            values[i][c] = finite(data->GetComponent(static_cast<vtkIdType>(i), c), name, i);
        }
    }
    return values;
}

double VtuArrayReader::finite(double value, const char* name, std::size_t index) const
{
    if (!std::isfinite(value))
    {
        fail("array " + quoted(name) + " holds a non-finite value at index " +
             std::to_string(index));
    }
    return value;
}
} // namespace mps
