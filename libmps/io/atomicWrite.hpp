// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Every file mps writes goes through atomicWrite: the content is written to a temporary file in
//  the same folder, flushed, and renamed over the target, so a run killed at any moment leaves
//  either the old file or the new one, never a torn one.
#include <filesystem>
#include <functional>
#include <string>

namespace mps
{
//- Calls write(temporaryPath), then renames temporaryPath to file. On any exception the
//  temporary file is removed and file is left untouched.
void atomicWrite(const std::filesystem::path& file,
                 const std::function<void(const std::filesystem::path& temporary)>& write);

void atomicWriteText(const std::filesystem::path& file, const std::string& text);
} // namespace mps
