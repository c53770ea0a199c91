#include "scenario/schema_validator.hpp"

#include <cmath>
#include <regex>
#include <set>
#include <stdexcept>

namespace oa::sil
{
namespace
{

using json = nlohmann::ordered_json;

const std::set<std::string> known_keywords = {"$schema",
					      "$id",
					      "$defs",
					      "title",
					      "description",
					      "default",
					      "$ref",
					      "type",
					      "properties",
					      "required",
					      "additionalProperties",
					      "minimum",
					      "maximum",
					      "exclusiveMinimum",
					      "exclusiveMaximum",
					      "enum",
					      "const",
					      "pattern",
					      "items",
					      "minItems",
					      "maxItems",
					      "oneOf"};

std::string where(const std::string &path)
{
	return path.empty() ? "top level" : path;
}

std::string prefix(const std::string &path)
{
	return path.empty() ? std::string() : path + ": ";
}

// A value as a message shows it: strings quoted with ', long values shortened.
std::string show(const json &v)
{
	std::string s = v.is_string() ? "'" + printable(v.get<std::string>()) + "'" : v.dump();
	if (s.size() > 60) {
		s = s.substr(0, 57) + "...";
	}
	return s;
}

std::string type_name(const json &v)
{
	switch (v.type()) {
	case json::value_t::null:
		return "null";
	case json::value_t::object:
		return "an object";
	case json::value_t::array:
		return "an array";
	case json::value_t::string:
		return "a string";
	case json::value_t::boolean:
		return "a boolean";
	case json::value_t::number_integer:
	case json::value_t::number_unsigned:
		return "an integer";
	case json::value_t::number_float:
		return "a number";
	default:
		return "an unknown value";
	}
}

std::string wanted_name(const std::string &t)
{
	if (t == "object" || t == "array" || t == "integer") {
		return "an " + t;
	}
	return "a " + t;
}

bool has_type(const json &v, const std::string &t)
{
	if (t == "object") {
		return v.is_object();
	}
	if (t == "array") {
		return v.is_array();
	}
	if (t == "string") {
		return v.is_string();
	}
	if (t == "boolean") {
		return v.is_boolean();
	}
	if (t == "null") {
		return v.is_null();
	}
	if (t == "number") {
		return v.is_number();
	}
	if (t == "integer") {
		if (v.is_number_integer()) {
			return true;
		}
		if (v.is_number_float()) {
			const double d = v.get<double>();
			return std::floor(d) == d;
		}
		return false;
	}
	throw std::logic_error("schema: unknown type '" + t + "'");
}

std::string join_values(const json &arr)
{
	std::string s;
	for (const auto &e : arr) {
		if (!s.empty()) {
			s += ", ";
		}
		s += e.is_string() ? e.get<std::string>() : e.dump();
	}
	return s;
}

class validator
{
      public:
	explicit validator(const json &root) : root_(root)
	{
	}

	std::optional<std::string> check(const json &schema, const json &v, const std::string &path)
	{
		for (const auto &kw : schema.items()) {
			if (known_keywords.count(kw.key()) == 0) {
				throw std::logic_error("schema keyword '" + kw.key() +
						       "' is not supported by the validator");
			}
		}
		if (auto it = schema.find("$ref"); it != schema.end()) {
			if (auto e = check(resolve(it->get<std::string>()), v, path)) {
				return e;
			}
		}
		if (auto it = schema.find("type"); it != schema.end()) {
			const auto t = it->get<std::string>();
			if (!has_type(v, t)) {
				return prefix(path) + "must be " + wanted_name(t) + ", got " +
				       type_name(v) + (v.is_structured() ? "" : " " + show(v));
			}
		}
		if (auto it = schema.find("const"); it != schema.end() && v != *it) {
			return prefix(path) + "must be " + show(*it) + ", got " + show(v);
		}
		if (auto it = schema.find("enum"); it != schema.end()) {
			bool found = false;
			for (const auto &e : *it) {
				found = found || e == v;
			}
			if (!found) {
				return prefix(path) + "must be one of " + join_values(*it) +
				       ", got " + show(v);
			}
		}
		if (v.is_number()) {
			if (auto e = check_number(schema, v, path)) {
				return e;
			}
		}
		if (v.is_string()) {
			if (auto it = schema.find("pattern"); it != schema.end()) {
				const std::regex re(it->get<std::string>(), std::regex::ECMAScript);
				if (!std::regex_search(v.get<std::string>(), re)) {
					return prefix(path) + "must match " +
					       it->get<std::string>() + ", got " + show(v);
				}
			}
		}
		if (v.is_object()) {
			if (auto e = check_object(schema, v, path)) {
				return e;
			}
		}
		if (v.is_array()) {
			if (auto e = check_array(schema, v, path)) {
				return e;
			}
		}
		if (auto it = schema.find("oneOf"); it != schema.end()) {
			return check_one_of(*it, v, path);
		}
		return std::nullopt;
	}

      private:
	const json &resolve(const std::string &ref) const
	{
		if (ref.empty() || ref[0] != '#') {
			throw std::logic_error("schema: only local $ref is supported: " + ref);
		}
		return root_.at(json::json_pointer(ref.substr(1)));
	}

	std::optional<std::string> check_number(const json &schema, const json &v,
						const std::string &path) const
	{
		const double x = v.get<double>();
		struct bound {
			const char *keyword;
			const char *op;
			bool (*ok)(double, double);
		};
		static const bound bounds[] = {
		    {"minimum", ">=", [](double a, double b) { return a >= b; }},
		    {"maximum", "<=", [](double a, double b) { return a <= b; }},
		    {"exclusiveMinimum", ">", [](double a, double b) { return a > b; }},
		    {"exclusiveMaximum", "<", [](double a, double b) { return a < b; }},
		};
		for (const auto &b : bounds) {
			if (auto it = schema.find(b.keyword); it != schema.end()) {
				if (!b.ok(x, it->get<double>())) {
					return prefix(path) + "must be " + b.op + " " + it->dump() +
					       ", got " + v.dump();
				}
			}
		}
		return std::nullopt;
	}

	std::optional<std::string> check_object(const json &schema, const json &v,
						const std::string &path)
	{
		static const json empty = json::object();
		const auto pit = schema.find("properties");
		const json &props = pit != schema.end() ? *pit : empty;
		const auto ait = schema.find("additionalProperties");
		for (const auto &kv : v.items()) {
			if (props.contains(kv.key())) {
				continue;
			}
			if (ait == schema.end() || (ait->is_boolean() && ait->get<bool>())) {
				continue;
			}
			if (ait->is_boolean()) {
				std::string allowed;
				for (const auto &p : props.items()) {
					allowed += (allowed.empty() ? "" : ", ") + p.key();
				}
				return "unknown key '" + printable(kv.key()) + "' at " +
				       where(path) +
				       (allowed.empty() ? "" : " (allowed: " + allowed + ")");
			}
		}
		if (auto rit = schema.find("required"); rit != schema.end()) {
			for (const auto &r : *rit) {
				const auto key = r.get<std::string>();
				if (!v.contains(key)) {
					return where(path) + ": missing required key '" + key + "'";
				}
			}
		}
		for (const auto &kv : v.items()) {
			const auto sub = json_path_key(path, kv.key());
			if (auto s = props.find(kv.key()); s != props.end()) {
				if (auto e = check(*s, kv.value(), sub)) {
					return e;
				}
			} else if (ait != schema.end() && ait->is_object()) {
				if (auto e = check(*ait, kv.value(), sub)) {
					return e;
				}
			}
		}
		return std::nullopt;
	}

	std::optional<std::string> check_array(const json &schema, const json &v,
					       const std::string &path)
	{
		if (auto it = schema.find("minItems");
		    it != schema.end() && v.size() < it->get<std::size_t>()) {
			return prefix(path) + "must have at least " + it->dump() + " items, got " +
			       std::to_string(v.size());
		}
		if (auto it = schema.find("maxItems");
		    it != schema.end() && v.size() > it->get<std::size_t>()) {
			return prefix(path) + "must have at most " + it->dump() + " items, got " +
			       std::to_string(v.size());
		}
		if (auto it = schema.find("items"); it != schema.end()) {
			for (std::size_t i = 0; i < v.size(); ++i) {
				if (auto e = check(*it, v[i], json_path_index(path, i))) {
					return e;
				}
			}
		}
		return std::nullopt;
	}

	// The property a branch fixes with const, and its value; empty when none.
	std::pair<std::string, const json *> discriminator(const json &branch) const
	{
		const json &b =
		    branch.contains("$ref") ? resolve(branch["$ref"].get<std::string>()) : branch;
		if (auto pit = b.find("properties"); pit != b.end()) {
			for (const auto &p : pit->items()) {
				if (p.value().contains("const")) {
					return {p.key(), &p.value()["const"]};
				}
			}
		}
		return {"", nullptr};
	}

	std::optional<std::string> check_one_of(const json &branches, const json &v,
						const std::string &path)
	{
		std::string key;
		json values = json::array();
		for (const auto &b : branches) {
			auto d = discriminator(b);
			if (d.second == nullptr || (!key.empty() && d.first != key)) {
				key.clear();
				break;
			}
			key = d.first;
			values.push_back(*d.second);
		}
		if (!key.empty()) {
			if (!v.is_object()) {
				return prefix(path) + "must be an object, got " + type_name(v);
			}
			if (!v.contains(key)) {
				return where(path) + ": missing required key '" + key + "'";
			}
			for (const auto &b : branches) {
				if (*discriminator(b).second == v[key]) {
					return check(b, v, path);
				}
			}
			return json_path_key(path, key) + ": must be one of " +
			       join_values(values) + ", got " + show(v[key]);
		}
		int matches = 0;
		for (const auto &b : branches) {
			matches += check(b, v, path) ? 0 : 1;
		}
		if (matches != 1) {
			return prefix(path) + "must match exactly one of the " +
			       std::to_string(branches.size()) + " allowed forms";
		}
		return std::nullopt;
	}

	const json &root_;
};

} // namespace

std::string printable(const std::string &s)
{
	std::string out;
	for (const char ch : s) {
		const auto c = static_cast<unsigned char>(ch);
		if (c == '\n') {
			out += "\\n";
		} else if (c == '\t') {
			out += "\\t";
		} else if (c == '\r') {
			out += "\\r";
		} else if (c < 0x20 || c == 0x7F) {
			static const char hex[] = "0123456789abcdef";
			out += "\\u00";
			out += hex[c >> 4];
			out += hex[c & 0x0F];
		} else {
			out += ch;
		}
	}
	return out;
}

std::string json_path_key(const std::string &parent, const std::string &key)
{
	return parent.empty() ? printable(key) : parent + "." + printable(key);
}

std::string json_path_index(const std::string &parent, std::size_t index)
{
	return parent + "[" + std::to_string(index) + "]";
}

std::optional<std::string> schema_validate(const nlohmann::ordered_json &root,
					   const nlohmann::ordered_json &schema,
					   const nlohmann::ordered_json &instance)
{
	validator val(root);
	return val.check(schema, instance, "");
}

} // namespace oa::sil
