// oa-sil params fw|vehicle|optics|render|noise: every field a scenario's overrides.<group> (or
// world.noise_overrides) can set, with its range, default and one line of doc with the unit,
// from the field tables the run applies them through (sil/sim/overrides.hpp). --json prints the
// same as a JSON array. Exit 0 done, 2 an unknown group.
#include "command.hpp"
#include "sim/overrides.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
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

// A number as JSON: an integer for a whole-number field (the firmware's limits read as written).
nlohmann::ordered_json json_value(oa::sil::field_type t, double v)
{
	if (t != oa::sil::field_type::number) {
		return static_cast<long long>(v);
	}
	return v;
}

oa::sil::override_group group_of(const std::string &group)
{
	std::string names;
	for (auto &g : oa::sil::override_groups()) {
		if (g.name == group) {
			return g;
		}
		names += (names.empty() ? "" : ", ") + g.name;
	}
	throw oa::sil::usage_error("params: unknown group '" + group + "' (one of " + names + ")");
}

std::vector<param_row> rows_of(const oa::sil::override_group &g)
{
	using oa::sil::field_type;
	using oa::sil::field_value_text;
	std::vector<param_row> rows;
	for (const auto &f : g.fields) {
		const std::string type = oa::sil::field_type_name(f.type);
		param_row r{f.name,
			    (f.min_exclusive ? "(" : "[") + field_value_text(f.type, f.min) + ", " +
				field_value_text(f.type, f.max) + "]",
			    field_value_text(f.type, f.default_value),
			    f.doc + (f.type != field_type::number ? "; " + type : ""),
			    {}};
		r.j = {{"name", f.name},
		       {"min", json_value(f.type, f.min)},
		       {"min_exclusive", f.min_exclusive},
		       {"max", json_value(f.type, f.max)},
		       {"default", json_value(f.type, f.default_value)},
		       {"type", type},
		       {"doc", f.doc}};
		rows.push_back(std::move(r));
	}
	return rows;
}

int params_command(const std::string &group, bool json)
{
	const auto g = group_of(group);
	const auto rows = rows_of(g);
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
	const auto dot = g.key.find('.');
	std::cout << g.key << ": set in a scenario as \"" << g.key.substr(0, dot) << "\": {\""
		  << g.key.substr(dot + 1) << "\": {\"NAME\": VALUE}}\n";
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
					 "(and world.noise_overrides: noise) can set: range, "
					 "default, unit and meaning");
	sub->add_option("group", *group, "fw, vehicle, optics, render or noise")->required();
	sub->add_flag("--json", *json,
		      "Print a JSON array (name, min, min_exclusive, max, default, type, doc)");
	sub->footer("Exit codes: 0 done, 2 an unknown group.\nExample: oa-sil params vehicle");
	return oa::sil::command{sub, [group, json] { return params_command(*group, *json); }};
});
