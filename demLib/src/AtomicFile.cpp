#include "demLib/AtomicFile.hpp"

#include "demLib/Error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace dem
{

namespace
{

std::string folderOf(const std::string& path)
{
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos)
    {
        return ".";
    }
    return slash == 0 ? std::string("/") : path.substr(0, slash);
}

std::string why(int err)
{
    return std::strerror(err);
}

} // namespace

std::string temporaryName(const std::string& path)
{
    return path + ".tmp";
}

void writeFileAtomically(const std::string& path, const std::string& content)
{
    const std::string tmp = temporaryName(path);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0)
    {
        throw IoError(path + ": cannot open " + tmp + " for writing (" + why(errno) + ")");
    }
    auto failed = [&](const std::string& what, int err)
    {
        ::close(fd);
        ::unlink(tmp.c_str());
        throw IoError(path + ": " + what + " (" + why(err) + "); " + path + " was left as it was");
    };
    const char* p = content.data();
    std::size_t left = content.size();
    while (left > 0)
    {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0)
        {
            if (errno == EINTR)
            {
                continue;
            }
            failed("write failed (disk full?)", errno);
        }
        p += n;
        left -= std::size_t(n);
    }
    if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS)
    {
        failed("flush to disk failed", errno);
    }
    if (::close(fd) != 0)
    {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw IoError(path + ": closing " + tmp + " failed (" + why(err) + "); " + path + " was left as it was");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
    {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw IoError(path + ": cannot rename " + tmp + " over it (" + why(err) + ")");
    }
    // the rename itself reaches the disk with the folder
    const int dir = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0)
    {
        ::fsync(dir);
        ::close(dir);
    }
}

} // namespace dem
