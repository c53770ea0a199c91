# The firmware's layers are enforced by the build (fw/CMakeLists.txt): each case configures
# the real fw/ tree in a small project of its own (probe/), adds one probe source to one layer
# library and builds that library. A core file including a driver or app header, and a driver
# including an app header, must fail to compile on the missing header; the controls (a file
# including headers of its own layer and the layers below) must build, so the failing cases
# cannot pass because the probe project itself is broken. The cortex-m4 build runs the same
# cases with its cross toolchain (the probe gets CMAKE_TOOLCHAIN_FILE).
set(oa_layer_cases
    # name|layer|probe source|expect
    "core_includes_driver_header_fails|core|core_includes_driver.c|fail"
    "core_includes_app_header_fails|core|core_includes_app.c|fail"
    "driver_includes_app_header_fails|drivers|driver_includes_app.c|fail"
    "core_includes_core_headers_builds|core|core_includes_core.c|pass"
    "driver_includes_core_and_driver_headers_builds|drivers|driver_includes_below.c|pass"
    "app_includes_every_layer_builds|app|app_includes_all.c|pass")
foreach(c IN LISTS oa_layer_cases)
	string(REPLACE "|" ";" f "${c}")
	list(GET f 0 name)
	list(GET f 1 layer)
	list(GET f 2 src)
	list(GET f 3 expect)
	add_test(NAME fw_layers_${name}
		 COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
			 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name} -DLAYER=${layer}
			 -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/probe/${src} -DEXPECT=${expect}
			 -DGENERATOR=${CMAKE_GENERATOR} -DCC=${CMAKE_C_COMPILER}
			 -DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE}
			 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_probe.cmake)
	set_tests_properties(fw_layers_${name} PROPERTIES LABELS "unit;layers" TIMEOUT 120)
endforeach()
