#include "lsgrain/io/text_file.h"

#include "lsgrain/io/atomic_file.h"

namespace lsgrain {

void writeTextFile(const std::string& path, const std::string& text)
{
    AtomicFile out(path);
    out.write(text);
    out.commit();
}

}  // namespace lsgrain
