// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Private to libmps/io. VTK reports faults by printing to its global output window and carrying
//  on; a solver run or a test log full of "ERROR: In vtkXMLReader.cxx" says nothing useful. This
//  observer, attached to a reader or writer (and to its executive and XML parser), takes those
//  messages instead, so that the caller can turn the first one into an InputError naming the file.
#include <vtkAlgorithm.h>
#include <vtkCommand.h>

#include <string>
#include <vector>

namespace mps
{
class VtkErrorCapture : public vtkCommand
{
public:
    static VtkErrorCapture* New() { return new VtkErrorCapture; }

    void Execute(vtkObject* caller, unsigned long event, void* callData) override;

    //- Observes errors and warnings of algorithm and of its executive.
    void watch(vtkAlgorithm* algorithm);

    bool hasErrors() const { return !errors_.empty(); }
    //- The first error without VTK's "ERROR: In file, line" and "vtkClass (0x...):" prefixes.
    std::string firstError() const { return errors_.empty() ? std::string() : errors_.front(); }

private:
    VtkErrorCapture() = default;

    std::vector<std::string> errors_;
};
} // namespace mps
