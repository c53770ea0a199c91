// overrides.fw on the one field-table mechanism (sil/common/fields.hpp): the firmware's by-name
// configuration registry (fw/app/app_cfg.c) as a field table, and the configuration a run
// builds from it. Depends on the firmware only (the replay fuzz target links it alone).
#pragma once

#include "common/fields.hpp"
#include "sim/firmware.hpp"

#include "oa/app.h"

namespace oa::sil
{

// overrides.fw: the firmware's configuration registry (oa_app_cfg_fields()) as a field table,
// its defaults oa_app_cfg_default()'s. A value in a field's range is set with oa_app_cfg_set().
const field_table<oa_app_cfg> &fw_config_fields();

// The firmware's configuration of `cfg`: oa_app_cfg_default() with cfg.fields applied in order
// through fw_config_fields(), then oa_app_cfg_check(). Throws scenario_error naming
// "<source>: overrides.fw.<name>", or the combination the firmware rejects.
oa_app_cfg firmware_app_cfg(const firmware_config &cfg);

} // namespace oa::sil
