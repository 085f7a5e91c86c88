// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Private to libmps/io. Checked access to the arrays of a .vtu file that VTK has read: each
//  accessor returns the values or throws an InputError that names the file and the array and
//  says what is wrong (missing, wrong component count, wrong length, non-finite, bad value).
#include "core/Types.hpp"
#include "particles/ParticleType.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

class vtkDataArray;
class vtkUnstructuredGrid;

namespace mps
{
class VtuArrayReader
{
public:
    VtuArrayReader(const std::filesystem::path& file, vtkUnstructuredGrid* grid);

    std::size_t size() const { return n_; }

    std::vector<Vector> points() const;
    std::vector<Vector> vectors(const char* name) const;
    std::vector<Scalar> scalars(const char* name) const;
    //- Values must be 0, 1 or 2 exactly.
    std::vector<ParticleType> types(const char* name) const;
    //- Integer arrays only, read without passing through double (ids above 2^53 survive).
    std::vector<Label> labels(const char* name) const;

    //- True when the file has a point array of this name (for arrays a file may leave out).
    bool hasPointArray(const char* name) const;

    //- The single value of a field-data array; nullopt if it is absent.
    std::optional<double> fieldValue(const char* name) const;

    [[noreturn]] void fail(const std::string& message) const;

private:
    vtkDataArray* pointArray(const char* name, int components) const;
    vtkDataArray* checked(vtkDataArray* data, const std::string& what, int components) const;
    std::vector<Vector> toVectors(vtkDataArray* data, const char* name) const;
    double finite(double value, const char* name, std::size_t index) const;

    std::string where_;
    vtkUnstructuredGrid* grid_;
    std::size_t n_;
};
} // namespace mps
