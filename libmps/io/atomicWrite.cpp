// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/atomicWrite.hpp"

#include "core/Error.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace mps
{
namespace
{
//- ".particles.vtu.tmp.<pid>" beside the target: the same folder keeps the rename atomic (one
//  file system), the leading dot hides it from folder scans, the pid keeps two runs apart.
std::filesystem::path temporaryFor(const std::filesystem::path& file)
{
    std::string name = ".";
    name += file.filename().string();
    name += ".tmp.";
    name += std::to_string(static_cast<long>(::getpid()));
    return file.parent_path() / name;
}

std::string systemMessage(int error)
{
    return std::strerror(error);
}

//- Flushes path's data (or a folder's entries) to the disk, so that after a crash the rename
//  cannot point at a file whose blocks never arrived.
void syncToDisk(const std::filesystem::path& path, bool folder)
{
    const int fd = ::open(path.c_str(), folder ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
    if (fd < 0)
    {
        if (folder)
        {
            return; // Folder sync is best effort: some file systems refuse to open folders.
        }
        throw Error(path.string() + ": cannot open for syncing: " + systemMessage(errno));
    }
    const int status = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    if (status != 0 && !folder)
    {
        throw Error(path.string() + ": cannot flush to disk: " + systemMessage(error));
    }
}

void removeQuietly(const std::filesystem::path& path)
{
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
}
} // namespace

void atomicWrite(const std::filesystem::path& file,
                 const std::function<void(const std::filesystem::path& temporary)>& write)
{
    const std::filesystem::path folder = file.parent_path();
    if (!folder.empty())
    {
        std::filesystem::create_directories(folder);
    }
    const std::filesystem::path temporary = temporaryFor(file);
    try
    {
        write(temporary);
        if (!std::filesystem::is_regular_file(temporary))
        {
            throw Error(file.string() + ": the writer produced no file");
        }
        syncToDisk(temporary, false);
        std::filesystem::rename(temporary, file);
    }
    catch (...)
    {
        removeQuietly(temporary);
        throw;
    }
    syncToDisk(folder.empty() ? std::filesystem::path(".") : folder, true);
}

void atomicWriteText(const std::filesystem::path& file, const std::string& text)
{
    atomicWrite(file,
                [&text](const std::filesystem::path& temporary)
                {
                    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
                    stream.write(text.data(), static_cast<std::streamsize>(text.size()));
                    stream.close();
                    if (!stream)
                    {
                        throw Error(temporary.string() + ": cannot write: " +
                                    systemMessage(errno));
                    }
                });
}
} // namespace mps
