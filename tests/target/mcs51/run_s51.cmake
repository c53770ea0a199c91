# cmake -DS51=<s51> -DIHX=<scan51.ihx> -DMEM=<scan51.mem> -DWORK=<dir> -P run_s51.cmake
# Runs scan51.ihx on uCsim as an 8031, stops at the two scan marks (SFR 0xA9 writes) and at
# the program's own stop, and prints the scan's cycle count next to the thesis' figure.
# Fails unless the 8031's result matches the Python reference and its stack stayed inside
# the 8031's 128 bytes of internal RAM. (s51's exit status is always 0, so it is not used.)
file(WRITE ${WORK}/s51_commands.txt "break sfr w 0xa9\nrun\nstate\nrun\nstate\nrun\nstate\nquit\n")
execute_process(COMMAND ${S51} -t 8031 -I if=xram[0xffff] ${IHX}
		INPUT_FILE ${WORK}/s51_commands.txt OUTPUT_VARIABLE out ERROR_VARIABLE err
		TIMEOUT 120)
file(WRITE ${WORK}/s51_output.txt "${out}${err}")
string(REGEX MATCHALL "Total time since last reset= [0-9.]+ sec \\(([0-9]+) clks\\)" totals "${out}")
list(LENGTH totals n)
if(n LESS 3)
	message(FATAL_ERROR "s51 did not reach both scan marks and the end (${n} stops); see ${WORK}/s51_output.txt")
endif()
list(GET totals 0 t0)
list(GET totals 1 t1)
string(REGEX REPLACE ".*\\(([0-9]+) clks\\)" "\\1" c0 "${t0}")
string(REGEX REPLACE ".*\\(([0-9]+) clks\\)" "\\1" c1 "${t1}")
math(EXPR clks "${c1} - ${c0}")
# The 8031 takes 12 oscillator periods per machine cycle: at 12 MHz one machine cycle is 1 us.
math(EXPR machine_cycles "${clks} / 12")
math(EXPR ms_12mhz "${clks} / 12000")
math(EXPR ms_12mhz_frac "(${clks} % 12000) / 1200")
string(REGEX MATCHALL "Max value of stack pointer= 0x([0-9a-fA-F]+)" sps "${out}")
list(GET sps -1 sp_line)
string(REGEX REPLACE ".*0x0*([0-9a-fA-F]+)" "\\1" sp "${sp_line}")
math(EXPR sp_dec "0x${sp}")
file(READ ${MEM} mem)
string(REGEX MATCH "EXTERNAL RAM +0x[0-9a-f]+ +0x[0-9a-f]+ +([0-9]+)" xr "${mem}")
set(xram ${CMAKE_MATCH_1})
string(REGEX MATCH "PAGED EXT. RAM +0x[0-9a-f]+ +0x[0-9a-f]+ +([0-9]+)" pr "${mem}")
set(pram ${CMAKE_MATCH_1})
string(REGEX MATCH "ROM/EPROM/FLASH +0x[0-9a-f]+ +0x[0-9a-f]+ +([0-9]+)" rr "${mem}")
set(rom ${CMAKE_MATCH_1})
string(REGEX MATCH "codes [^\n]*" result "${out}")
message(STATUS "8031 result: ${result}")
message(STATUS "8031 one scan: ${clks} oscillator clocks = ${machine_cycles} machine cycles"
	       " = ${ms_12mhz}.${ms_12mhz_frac} ms at 12 MHz (thesis: 0.8 s detection response,"
	       " including frame capture and serial output)")
message(STATUS "8031 memory: ROM ${rom} bytes (incl. the 2048-byte test frame), external RAM"
	       " ${xram} + paged ${pram} (xstack) bytes, internal stack up to SP 0x${sp} of 0x7F")
if(NOT out MATCHES "matches the reference")
	message(FATAL_ERROR "the 8031's scan result differs from the reference")
endif()
if(sp_dec GREATER 127)
	message(FATAL_ERROR "internal stack overflowed the 8031's 128 bytes (SP 0x${sp})")
endif()
