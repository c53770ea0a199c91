# cmake -DIN=schema.json -DOUT=schema_text.cpp -P embed_schema.cmake
# Writes the schema as a C++ raw string so that oa-sil needs no data file at run time.
file(READ ${IN} text)
if(text MATCHES "\\)oa_schema\"")
	message(FATAL_ERROR "${IN} contains the raw-string delimiter )oa_schema\"")
endif()
file(WRITE ${OUT} "// Generated from sil/scenario/schema.json by embed_schema.cmake: do not edit.\n"
		  "namespace oa::sil {\n"
		  "extern const char *const scenario_schema_text;\n"
		  "const char *const scenario_schema_text = R\"oa_schema(${text})oa_schema\";\n"
		  "} // namespace oa::sil\n")
