/**
 * @file
 * @brief Memory-space qualifiers: where the vision data lives on a processor with separate
 *        address spaces (the 8031), nothing on the others.
 *
 * The 8031's C compiler (SDCC) reaches its 64 KiB of external data memory through 2-byte
 * `__xdata` pointers (MOVX through DPTR) and takes any unqualified pointer as a 3-byte
 * generic pointer, each access a call to a run-time helper that tests the space at run time
 * (about 300 machine cycles per letterbox pixel before this header). The vision result
 * (about 0.9 KiB) and the frame store fit only the external data memory, so the pointers to
 * them are qualified `OA_XDATA`. On every other compiler the macros are empty and the code is
 * plain C99. A board may define them before including any firmware header (compiler option).
 */
#ifndef OA_MEMSPACE_H
#define OA_MEMSPACE_H

#if defined(__SDCC_mcs51)
#ifndef OA_XDATA
/** @brief External data memory (SDCC `__xdata`, MOVX through DPTR); empty elsewhere. */
#define OA_XDATA __xdata
#endif
#else
#ifndef OA_XDATA
/** @brief External data memory (SDCC `__xdata`, MOVX through DPTR); empty elsewhere. */
#define OA_XDATA
#endif
#endif

#endif /* OA_MEMSPACE_H */
