#include "lsgrain/progress.h"

#include <cmath>
#include <cstdio>

namespace lsgrain {

void Callbacks::checkStop(const std::string& what) const
{
    if (stopping()) throw Interrupted("interrupted " + what);
}

void Callbacks::report(Progress p) const
{
    if (!progress) return;
    if (p.text.empty()) p.text = progressText(p);
    progress(p);
}

Callbacks Callbacks::within(const std::string& item) const
{
    Callbacks c;
    c.stop = stop;
    if (warn) c.warn = [w = warn, item](const std::string& m) { w(item + ": " + m); };
    if (progress)
        c.progress = [f = progress, item](const Progress& p) {
            Progress q = p;
            if (q.item.empty()) q.item = item;
            q.text = item + ": " + (p.text.empty() ? progressText(p) : p.text);
            f(q);
        };
    return c;
}

std::string progressText(const Progress& p)
{
    std::string s = p.item.empty() ? p.stage : p.item + ": " + p.stage;
    char buf[96];
    if (p.total > 0) std::snprintf(buf, sizeof buf, " %.4g of %.4g %s", p.done, p.total, p.unit.c_str());
    else std::snprintf(buf, sizeof buf, " %.4g %s", p.done, p.unit.c_str());
    if (p.done > 0 || p.total > 0) s += buf;
    if (p.remainingSeconds >= 0) {
        std::snprintf(buf, sizeof buf, ", %.0f s left", std::ceil(p.remainingSeconds));
        s += buf;
    }
    return s;
}

}  // namespace lsgrain
