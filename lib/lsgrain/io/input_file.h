// checkInputFile: refuse a path that is not a regular, readable file before anything opens it.
// A FIFO or a terminal blocks open() or read() (deaf to Ctrl-C, which only sets a flag), a device
// never ends (/dev/urandom) or reads as empty, a folder reads as nothing; a path with a NUL byte
// would be cut there and name another file. Symbolic links are followed.
// Throws lsgrain::Error with one line "PATH: problem" ("no such file", "is a folder, not a
// file", "is a FIFO (named pipe), not a regular file", "is a device, not a regular file", "is
// a socket, not a regular file", "cannot be read (permission denied)", "holds a NUL byte").
#pragma once
#include <string>

namespace lsgrain {

void checkInputFile(const std::string& path);

}  // namespace lsgrain
