// Shared by the scenario tests: the message parse_scenario_text() throws for a scenario text
// (named "t.json"), or "" when it loads.
#pragma once

#include "scenario/scenario.hpp"

#include <string>

inline std::string error_of(const std::string &text)
{
	try {
		oa::sil::parse_scenario_text(text, "t.json");
	} catch (const oa::sil::scenario_error &e) {
		return e.what();
	}
	return "";
}
