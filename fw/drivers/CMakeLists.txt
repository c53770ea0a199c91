# Drivers: written only against fw/include/oa/hal.h (the PIA, frame store and serial ops).
target_sources(oa_fw PRIVATE
	${CMAKE_CURRENT_SOURCE_DIR}/pia8255.c
	${CMAKE_CURRENT_SOURCE_DIR}/hctl1100.c
)
