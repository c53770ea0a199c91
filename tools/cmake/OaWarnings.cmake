# Warning sets, applied per target.
#   oa_fw_warnings(target): the firmware's set, C99 with conversions checked.
#   oa_host_warnings(target): the harness and host tests.
set(OA_FW_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wsign-conversion
    -Wstrict-prototypes -Wmissing-prototypes -Wdouble-promotion -Wundef)
set(OA_HOST_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow)
if(OA_SANITIZE)
	# GCC 12 with ASan and optimisation reports false maybe-uninitialized warnings inside
	# libstdc++ (std::function in std::regex, std::optional); they say nothing about our code.
	list(APPEND OA_HOST_WARNING_FLAGS $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()

function(oa_fw_warnings target)
	target_compile_options(${target} PRIVATE ${OA_FW_WARNING_FLAGS})
	if(OA_WERROR)
		target_compile_options(${target} PRIVATE -Werror)
	endif()
endfunction()

function(oa_host_warnings target)
	target_compile_options(${target} PRIVATE ${OA_HOST_WARNING_FLAGS})
	if(OA_WERROR)
		target_compile_options(${target} PRIVATE -Werror)
	endif()
endfunction()
