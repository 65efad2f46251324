#include "lsgrain/io/input_file.h"

#include "lsgrain/error.h"

#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

namespace lsgrain {

void checkInputFile(const std::string& path)
{
    if (path.find('\0') != std::string::npos) {
        std::string shown = path;
        for (std::size_t p; (p = shown.find('\0')) != std::string::npos;) shown.replace(p, 1, "\\0");
        throw Error(shown + ": path holds a NUL byte");
    }
    if (path.empty()) throw Error("an input path is empty");
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR) throw Error(path + ": no such file");
        throw Error(path + ": " + std::strerror(errno));
    }
    if (S_ISDIR(st.st_mode)) throw Error(path + ": is a folder, not a file");
    if (S_ISFIFO(st.st_mode)) throw Error(path + ": is a FIFO (named pipe), not a regular file");
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) throw Error(path + ": is a device, not a regular file");
    if (S_ISSOCK(st.st_mode)) throw Error(path + ": is a socket, not a regular file");
    if (!S_ISREG(st.st_mode)) throw Error(path + ": is not a regular file");
    if (::access(path.c_str(), R_OK) != 0) throw Error(path + ": cannot be read (permission denied)");
}

}  // namespace lsgrain
