// A validator for the subset of JSON Schema (draft 2020-12) that sil/scenario/schema.json uses:
// type, properties, required, additionalProperties (false or a schema), minimum, maximum,
// exclusiveMinimum, exclusiveMaximum, enum, const, pattern, items, minItems, maxItems, $ref
// (local "#/..." pointers) and oneOf. A oneOf whose branches each fix one property with const
// (a discriminator such as "shape") picks its branch by that property, so that the error is
// reported against the branch the file meant. Annotations (description, default, title) are
// ignored. Any other keyword in a schema is a programming error (std::logic_error), so the
// schema cannot silently use something the validator does not check.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace oa::sil
{

// Validates `instance` against `schema`, resolving $ref against `root`. Returns the first
// violation as a one-line message naming the JSON path ("obstacles[1].height_m: must be > 0,
// got -0.2", "unknown key 'colour' at obstacles[0] (allowed: ...)"), or nothing when valid.
// Objects are checked key by key in the instance's order, so the message points at the first
// offending key in the file.
std::optional<std::string> schema_validate(const nlohmann::ordered_json &root,
					   const nlohmann::ordered_json &schema,
					   const nlohmann::ordered_json &instance);

// A string from a file as a one-line message shows it: control characters escaped (\n, \t,
// \u0001), everything else as is.
std::string printable(const std::string &s);

// "obstacles[1].height_m" from a parent path and a key (made printable) / an index.
std::string json_path_key(const std::string &parent, const std::string &key);
std::string json_path_index(const std::string &parent, std::size_t index);

} // namespace oa::sil
