#include "lsgrain/shape/measure_files.h"

#include "lsgrain/for_each_input.h"
#include "lsgrain/shape/measure.h"

namespace lsgrain {

MeasureFilesResult measureFiles(const std::vector<std::string>& in, const MeasureFilesOptions& o, const Callbacks& cb)
{
    validate(o.particle);
    validate(o.load.clean);
    std::vector<ShapeRecord> rows(in.size());
    const std::vector<std::string> errors = forEachInput(in, cb, "measuring", [&](std::size_t i, const std::string&) {
        rows[i] = measureMeshFile(in[i], o.load, o.particle, cb.warn);
    });
    cb.checkStop("during the measurement: nothing written");
    MeasureFilesResult r;
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (errors[i].empty()) {
            r.rows.push_back(rows[i]);
            continue;
        }
        if (!o.skipBad) throw Error(errors[i]);
        warn(cb.warn, "skipped " + errors[i]);
        r.skipped.push_back(errors[i]);
    }
    if (r.rows.empty()) throw Error("no input could be measured");
    return r;
}

}  // namespace lsgrain
