// oa-sil params fw|vehicle|optics|render: every field a scenario's overrides.<group> can set,
// with its range, default and one line of doc with the unit, from the tables the run applies
// them through (fw/app/app_cfg.c, sil/world/vehicle.cpp, sil/render/scenario_scene.cpp).
// --json prints the same as a JSON array. Exit 0 done, 2 an unknown group.
#include "command.hpp"
#include "render/scenario_scene.hpp"
#include "world/vehicle.hpp"

#include "oa/app.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>
#include <iostream>
#include <sstream>

namespace
{

struct param_row {
	std::string name;
	std::string range;
	std::string def;
	std::string doc;
	nlohmann::ordered_json j;
};

std::string num(double v)
{
	std::ostringstream s;
	s << v;
	return s.str();
}

// What each vehicle parameter is (sil/world/vehicle.hpp); its table carries the unit.
std::string vehicle_meaning(const std::string &name)
{
	static const std::map<std::string, std::string> m = {
	    {"mass_kg", "mass of the vehicle"},
	    {"length_m", "body length along the heading"},
	    {"width_m", "body width across"},
	    {"inertia_kg_m2", "yaw moment of inertia (default: uniform slab)"},
	    {"track_m", "between the drive wheels' contact points"},
	    {"wheel_diameter_m", "drive wheel diameter (default: 2048 counts = 50 mm)"},
	    {"wheel_diameter_ratio", "right wheel diameter / left wheel diameter"},
	    {"gear_ratio", "motor (worm) shaft turns per wheel turn"},
	    {"encoder_counts_per_rev", "quadrature counts per motor shaft turn"},
	    {"slip_sigma", "standard deviation of the wheel slip fraction (encoder vs ground)"},
	    {"slip_tau_s", "correlation time of the slip process"},
	    {"caster_drag_n_s_m", "linear drag of the idling casters"},
	    {"caster_drag_n_m_s", "rotational drag of the casters"},
	    {"lateral_mu", "friction limit of the side-slip impulse"},
	    {"gearbox_efficiency", "motor torque to wheel torque"},
	};
	const auto it = m.find(name);
	return it == m.end() ? std::string() : it->second;
}

std::vector<param_row> rows_of(const std::string &group)
{
	std::vector<param_row> rows;
	if (group == "fw") {
		oa_app_cfg cfg{};
		oa_app_cfg_default(&cfg);
		size_t n = 0;
		const oa_app_cfg_field *f = oa_app_cfg_fields(&n);
		for (size_t i = 0; i < n; ++i) {
			int32_t v = 0;
			(void)oa_app_cfg_get(&cfg, f[i].name, &v);
			const char *type = f[i].type == OA_APP_FIELD_BOOL  ? "bool"
					   : f[i].type == OA_APP_FIELD_INT ? "integer"
									   : "unsigned integer";
			param_row r{f[i].name,
				    "[" + std::to_string(f[i].min) + ", " +
					std::to_string(f[i].max) + "]",
				    std::to_string(v),
				    std::string(f[i].doc) + "; " + type,
				    {}};
			r.j = {{"name", r.name}, {"min", f[i].min}, {"max", f[i].max},
			       {"default", v},	 {"type", type},    {"doc", f[i].doc}};
			rows.push_back(std::move(r));
		}
	} else if (group == "vehicle") {
		const oa::sil::vehicle_params d{};
		for (const auto &f : oa::sil::vehicle_param_fields()) {
			const std::string meaning = vehicle_meaning(f.name);
			const std::string doc =
			    meaning.empty() ? std::string(f.unit_doc) : meaning + ", " + f.unit_doc;
			param_row r{f.name,
				    "[" + num(f.min) + ", " + num(f.max) + "]",
				    num(d.*f.member),
				    doc,
				    {}};
			r.j = {{"name", r.name},	 {"min", f.min},     {"max", f.max},
			       {"default", d.*f.member}, {"type", "number"}, {"doc", doc}};
			rows.push_back(std::move(r));
		}
	} else if (group == "optics" || group == "render") {
		const auto fields = group == "optics" ? oa::sil::optics_override_fields()
						      : oa::sil::render_override_fields();
		for (const auto &f : fields) {
			param_row r{f.name,
				    (f.lo_open ? "(" : "[") + num(f.lo) + ", " + num(f.hi) + "]",
				    num(f.default_value),
				    f.doc + (f.integer ? "; integer" : ""),
				    {}};
			r.j = {{"name", f.name},
			       {"min", f.lo},
			       {"min_exclusive", f.lo_open},
			       {"max", f.hi},
			       {"default", f.default_value},
			       {"type", f.integer ? "integer" : "number"},
			       {"doc", f.doc}};
			rows.push_back(std::move(r));
		}
	} else {
		throw oa::sil::usage_error("params: unknown group '" + group +
					   "' (one of fw, vehicle, optics, render)");
	}
	return rows;
}

int params_command(const std::string &group, bool json)
{
	const auto rows = rows_of(group);
	if (json) {
		nlohmann::ordered_json a = nlohmann::ordered_json::array();
		for (const auto &r : rows) {
			a.push_back(r.j);
		}
		std::cout << a.dump(2) << "\n";
		return 0;
	}
	std::size_t wn = 4, wr = 5, wd = 7;
	for (const auto &r : rows) {
		wn = std::max(wn, r.name.size());
		wr = std::max(wr, r.range.size());
		wd = std::max(wd, r.def.size());
	}
	auto line = [&](const std::string &a, const std::string &b, const std::string &c,
			const std::string &d) {
		std::cout << a << std::string(wn + 2 - a.size(), ' ') << b
			  << std::string(wr + 2 - b.size(), ' ') << c
			  << std::string(wd + 2 - c.size(), ' ') << d << "\n";
	};
	std::cout << "overrides." << group << ": set in a scenario as \"overrides\": {\"" << group
		  << "\": {\"NAME\": VALUE}}\n";
	line("name", "range", "default", "unit and meaning");
	for (const auto &r : rows) {
		line(r.name, r.range, r.def, r.doc);
	}
	if (group == "fw") {
		std::cout
		    << "(a sil run starts from these defaults with boot_dialogue 0, "
		       "turn_right_extra_counts 0 and aisle_limit_u from the scenario's aisle; "
		       "see sil/README.md)\n";
	}
	return 0;
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto group = std::make_shared<std::string>();
	auto json = std::make_shared<bool>(false);
	auto *sub =
	    app.add_subcommand("params", "List every field overrides.fw|vehicle|optics|render "
					 "can set: range, default, unit and meaning");
	sub->add_option("group", *group, "fw, vehicle, optics or render")->required();
	sub->add_flag("--json", *json, "Print a JSON array (name, min, max, default, type, doc)");
	sub->footer("Exit codes: 0 done, 2 an unknown group.\nExample: oa-sil params vehicle");
	return oa::sil::command{sub, [group, json] { return params_command(*group, *json); }};
});
