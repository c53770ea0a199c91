#include "sim/fw_config.hpp"

namespace oa::sil
{

namespace
{

field_type type_of(const oa_app_cfg_field &f)
{
	switch (f.type) {
	case OA_APP_FIELD_BOOL:
		return field_type::boolean;
	case OA_APP_FIELD_INT:
		return field_type::integer;
	case OA_APP_FIELD_UINT:
		break;
	}
	return field_type::unsigned_integer;
}

} // namespace

const field_table<oa_app_cfg> &fw_config_fields()
{
	static const field_table<oa_app_cfg> table = [] {
		field_table<oa_app_cfg> t;
		oa_app_cfg_default(&t.defaults);
		size_t n = 0;
		const oa_app_cfg_field *f = oa_app_cfg_fields(&n);
		for (size_t i = 0; i < n; ++i) {
			const char *name = f[i].name;
			t.fields.push_back(
			    {name, static_cast<double>(f[i].min), static_cast<double>(f[i].max),
			     false, type_of(f[i]), f[i].doc,
			     [name](oa_app_cfg &c, double v) {
				     // in range (apply_fields checked it against the same min..max)
				     if (oa_app_cfg_set(&c, name, static_cast<int32_t>(v)) != 0) {
					     throw scenario_error(std::string("overrides.fw.") +
								  name + ": rejected");
				     }
			     },
			     [name](const oa_app_cfg &c) {
				     int32_t v = 0;
				     (void)oa_app_cfg_get(&c, name, &v);
				     return static_cast<double>(v);
			     }});
		}
		return t;
	}();
	return table;
}

oa_app_cfg firmware_app_cfg(const firmware_config &cfg)
{
	oa_app_cfg c = fw_config_fields().defaults;
	apply_fields(c, cfg.fields, fw_config_fields(), cfg.source + ": overrides.fw");
	if (oa_app_cfg_check(&c) != 0) {
		throw scenario_error(cfg.source + ": overrides.fw: the firmware rejects this "
						  "combination of configuration values");
	}
	return c;
}

} // namespace oa::sil
