# Drivers: written only against the ops of fw/include/drivers/oa/hal.h (the PIA, frame store
# and serial ops) and the core below them.
target_sources(oa_fw_drivers PRIVATE
	${CMAKE_CURRENT_SOURCE_DIR}/pia8255.c
	${CMAKE_CURRENT_SOURCE_DIR}/hctl1100.c
	${CMAKE_CURRENT_SOURCE_DIR}/framestore.c
)
