// Field tables: the one mechanism by which a scenario's `overrides.fw`, `.vehicle`, `.optics`,
// `.render` and `world.noise_overrides` set the fields of a parameter struct by name. A table
// lists each settable field once (name, range, type, one line of doc with its unit, how to set
// and read it); apply_fields() checks a name against it and a value against its range, with one
// wording of the error for every group:
//   FILE: overrides.GROUP.NAME: unknown field (one of a b c)
//   FILE: overrides.GROUP.NAME: must be in [min, max] (doc), got v     ("(min, max]": min excluded)
//   FILE: overrides.GROUP.NAME: must be an integer, got v
// `oa-sil params` lists the same tables (infos()), and `oa-sil sweep --set` is checked by them.
#pragma once

#include "common/error.hpp"

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace oa::sil
{

// Name: value pairs in the order a file gives them.
using field_values = std::vector<std::pair<std::string, double>>;

// What values a field takes: any number, or a whole number (of a signed, unsigned or 0/1 field).
enum class field_type { number, integer, unsigned_integer, boolean };

// "number", "integer", "unsigned integer", "bool".
inline const char *field_type_name(field_type t)
{
	switch (t) {
	case field_type::integer:
		return "integer";
	case field_type::unsigned_integer:
		return "unsigned integer";
	case field_type::boolean:
		return "bool";
	case field_type::number:
		break;
	}
	return "number";
}

// A value of a field as text: whole numbers of whole-number fields in full (2147483647, not
// 2.14748e+09), other values as a stream prints them.
inline std::string field_value_text(field_type t, double v)
{
	std::ostringstream s;
	if (t != field_type::number && std::isfinite(v) && v == std::floor(v) &&
	    std::fabs(v) < 1e18) {
		s << static_cast<long long>(v);
	} else {
		s << v;
	}
	return s.str();
}

// One field as a listing shows it (oa-sil params): the table row and the value it starts from.
struct field_info {
	std::string name;
	double min = 0.0;
	double max = 0.0;
	bool min_exclusive = false; // the range is (min, max], else [min, max]
	field_type type = field_type::number;
	double default_value = 0.0;
	std::string doc; // one line: what it is, with its unit
};

// One settable field of a struct T.
template <class T> struct field {
	std::string name;
	double min;
	double max;
	bool min_exclusive;
	field_type type;
	std::string doc;
	std::function<void(T &, double)> set; // called with a value apply_fields() has checked
	std::function<double(const T &)> get;
};

// A field that is the data member `m` of T.
template <class T, class M>
field<T> member_field(std::string name, M T::*m, double min, double max, std::string doc,
		      field_type type = field_type::number, bool min_exclusive = false)
{
	return {std::move(name),
		min,
		max,
		min_exclusive,
		type,
		std::move(doc),
		[m](T &t, double v) { t.*m = static_cast<M>(v); },
		[m](const T &t) { return static_cast<double>(t.*m); }};
}

// Every settable field of T, in the order a listing shows them, and the values they start from.
template <class T> struct field_table {
	T defaults{};
	std::vector<field<T>> fields;

	const field<T> *find(const std::string &name) const
	{
		for (const auto &f : fields) {
			if (f.name == name) {
				return &f;
			}
		}
		return nullptr;
	}

	std::vector<field_info> infos() const
	{
		std::vector<field_info> out;
		for (const auto &f : fields) {
			out.push_back({f.name, f.min, f.max, f.min_exclusive, f.type,
				       f.get(defaults), f.doc});
		}
		return out;
	}
};

// Sets each named field of `target` in order. `where` is the key path's head, e.g.
// "s.json: overrides.vehicle"; throws scenario_error "<where>.<name>: ..." for a name the table
// does not know, a value outside the field's range, or a fraction in a whole-number field.
template <class T>
void apply_fields(T &target, const field_values &values, const field_table<T> &table,
		  const std::string &where)
{
	for (const auto &kv : values) {
		const field<T> *f = table.find(kv.first);
		std::ostringstream msg;
		msg << where << "." << kv.first << ": ";
		if (f == nullptr) {
			msg << "unknown field (one of";
			for (const auto &c : table.fields) {
				msg << " " << c.name;
			}
			msg << ")";
			throw scenario_error(msg.str());
		}
		const double v = kv.second;
		const bool low_ok = f->min_exclusive ? v > f->min : v >= f->min;
		if (!std::isfinite(v) || !low_ok || v > f->max) {
			msg << "must be in " << (f->min_exclusive ? "(" : "[")
			    << field_value_text(f->type, f->min) << ", "
			    << field_value_text(f->type, f->max) << "] (" << f->doc << "), got "
			    << v;
			throw scenario_error(msg.str());
		}
		if (f->type != field_type::number && v != std::floor(v)) {
			msg << "must be an integer, got " << v;
			throw scenario_error(msg.str());
		}
		f->set(target, v);
	}
}

} // namespace oa::sil
