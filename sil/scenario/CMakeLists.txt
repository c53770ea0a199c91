# The scenario file: schema (schema.json, compiled in), validator, parser, geometry helpers.
set(schema_cpp ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp)
add_custom_command(
	OUTPUT ${schema_cpp}
	COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/schema.json -DOUT=${schema_cpp}
		-P ${CMAKE_CURRENT_SOURCE_DIR}/embed_schema.cmake
	DEPENDS schema.json embed_schema.cmake
	COMMENT "Embedding the scenario schema")
add_library(oa_sil_scenario STATIC scenario.cpp schema_validator.cpp ${schema_cpp})
target_link_libraries(oa_sil_scenario PUBLIC nlohmann_json::nlohmann_json CLI11::CLI11)
oa_sil_library(oa_sil_scenario)
# Generated scenario families (oa-sil generate); draws from the noise model's streams.
add_library(oa_sil_generate STATIC generate.cpp)
target_link_libraries(oa_sil_generate PUBLIC oa_sil_scenario sil_world)
target_include_directories(oa_sil_generate PUBLIC ${PROJECT_SOURCE_DIR}/sil)
oa_sil_library(oa_sil_generate)
