// The effective config of a triaxial run: every key of triaxialConfigKeys() with the value the
// run uses, defaults included, or the reason it uses none (a key of another contact mode, copies
// when count is set ...). Written to RUN/effective_config.toml (a config that reads back to the
// same run) and, as JSON, under "config" in summary.json.
#pragma once
#include "lsgrain/triaxial/triaxial_config.h"

#include <string>
#include <vector>

namespace lsgrain {

/// One key of the effective config.
struct EffectiveConfigValue {
    std::string section, key;
    std::string value;     ///< what the run uses, as JSON text (also TOML); "" when `unused` says why none
    std::string unused;    ///< "" when the run uses `value`
    std::string note;      ///< a derived value, e.g. the damping ratio a restitution gives
};

/// Every key of triaxialConfigKeys(), in its order.
std::vector<EffectiveConfigValue> effectiveTriaxialConfig(const TriaxialConfig& c);

/// The effective config as TOML: `key = value` for each used key, `# key: why not` for the others.
std::string effectiveConfigToml(const TriaxialConfig& c);

/// {"shapes": {"files": [...], ...}, ..., "sections_from_defaults": [...]}: the used values only.
std::string effectiveConfigJson(const TriaxialConfig& c);

/// "CONFIG: [servo], [integration] not in the file: taken from defaults (every value: EFFECTIVE)",
/// or "" when the file has every table.
std::string defaultedSectionsLine(const TriaxialConfig& c, const std::string& effectivePath);

/// The TOML of `values` (as effectiveConfigToml), tables in their order of first appearance.
std::string effectiveConfigTomlOf(const std::vector<EffectiveConfigValue>& values);

}  // namespace lsgrain
