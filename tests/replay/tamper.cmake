# cmake -DPYTHON=<python3> -DVECTOR=<vector.tar.xz> -DOUT_DIR=<dir> -DREPLAY=<exe>
#       -DRUN=<run_replay.cmake> -P tamper.cmake
# Copies the vector with one input changed and checks that the replay reports the divergence
# (exit 1, "DIVERGED"). The input changed is the operator's 'C' (a serial receive record,
# kind 5, result 43h) which becomes 'X': the firmware then re-initialises instead of starting,
# its bus cycles leave the recording, and the replay must say where.
file(MAKE_DIRECTORY ${OUT_DIR}/original)
execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf ${VECTOR} WORKING_DIRECTORY ${OUT_DIR}/original)
set(IN ${OUT_DIR}/original/replay.oav)
execute_process(COMMAND ${PYTHON} -c "
import struct, sys
d = bytearray(open(sys.argv[1], 'rb').read())
n = struct.unpack_from('<I', d, 8)[0]
off = 12 + 36 * n
found = False
while off < len(d):
    kind, res, ln = d[off], struct.unpack_from('<i', d, off + 8)[0], struct.unpack_from('<H', d, off + 6)[0]
    if kind == 5 and res == 0x43:
        struct.pack_into('<i', d, off + 8, 0x58)
        found = True
        break
    off += 16 + (ln if kind == 3 and res == 0 else 0)
if not found:
    sys.exit('no C key in the vector')
open(sys.argv[2], 'wb').write(d)
print('changed the C key at byte', off)
" ${IN} ${OUT_DIR}/replay.oav RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
	message(FATAL_ERROR "could not write the tampered vector")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -DCMD=${REPLAY} -DWORKDIR=${OUT_DIR}
		-DEXPECT_RC=1 -DEXPECT_MATCH=DIVERGED -P ${RUN}
		RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
	message(FATAL_ERROR "the replay did not report the changed read-back")
endif()
