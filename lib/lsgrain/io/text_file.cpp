#include "lsgrain/io/text_file.h"

#include "lsgrain/error.h"
#include "lsgrain/io/atomic_file.h"

#include <fstream>

namespace lsgrain {

void writeTextFile(const std::string& path, const std::string& text)
{
    AtomicFile out(path);
    {
        std::ofstream f(out.tempPath(), std::ios::binary);
        f << text;
        f.close();
        if (!f) throw Error(path + ": cannot write file");
    }
    out.commit();
}

}  // namespace lsgrain
