#include "lsgrain/io/atomic_file.h"

#include "lsgrain/error.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace lsgrain {

AtomicFile::AtomicFile(std::string target) : target_(std::move(target))
{
    static std::atomic<int> counter{0};
    const std::filesystem::path p(target_);
    const std::string tag = ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
    temp_ = (p.parent_path() / ("." + p.stem().string() + tag + p.extension().string())).string();
}

AtomicFile::~AtomicFile()
{
    if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::fail(const std::string& what, int err) const
{
    throw Error(target_ + ": cannot write" + (what.empty() ? "" : " (" + what + ")") + (err ? std::string(": ") + std::strerror(err) : ""));
}

void AtomicFile::write(std::string_view bytes)
{
    const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) fail("", errno);
    for (std::size_t done = 0; done < bytes.size();) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = n < 0 ? errno : EIO;
            ::close(fd);
            fail(std::to_string(done) + " of " + std::to_string(bytes.size()) + " bytes written", err);
        }
        done += std::size_t(n);
    }
    if (::close(fd) != 0) fail("", errno);
    expectedBytes_ = static_cast<long long>(bytes.size());
}

void AtomicFile::close(std::ofstream& f) const
{
    const bool wrote = bool(f);
    int err = wrote ? 0 : errno;  // a failed write left its errno (ENOSPC, EDQUOT, EIO)
    if (wrote) errno = 0;
    f.close();  // flushes the buffer's tail
    if (!err && !f) err = errno;
    if (!wrote || !f) fail("", err);
}

void AtomicFile::close(std::FILE* f) const
{
    const bool wrote = !std::ferror(f);
    int err = wrote ? 0 : errno;
    if (wrote) errno = 0;
    const bool closed = std::fclose(f) == 0;
    if (!err && !closed) err = errno;
    if (!wrote || !closed) fail("", err);
}

void AtomicFile::commit()
{
    const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail("", errno);
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        const int err = errno;
        ::close(fd);
        fail("not a regular file", err);
    }
    if (expectedBytes_ >= 0 && static_cast<long long>(st.st_size) != expectedBytes_) {
        ::close(fd);
        fail(std::to_string(st.st_size) + " of " + std::to_string(expectedBytes_) + " bytes on disk", 0);
    }
    if (::fsync(fd) != 0) {
        const int err = errno;
        ::close(fd);
        fail("", err);
    }
    if (::close(fd) != 0) fail("", errno);
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) fail("", errno);
    committed_ = true;
    std::string dir = std::filesystem::path(target_).parent_path().string();
    syncFolder(dir.empty() ? "." : dir);
}

void syncFolder(const std::string& dir)
{
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) throw Error(dir + ": cannot open the folder to sync it: " + std::strerror(errno));
    const bool ok = ::fsync(fd) == 0 || errno == EINVAL || errno == EROFS;  // EINVAL: syncing folders not supported
    const int err = errno;
    ::close(fd);
    if (!ok) throw Error(dir + ": cannot sync the folder: " + std::strerror(err));
}

}  // namespace lsgrain
