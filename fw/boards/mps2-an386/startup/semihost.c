#include "semihost.h"

int32_t oa_semihost_call(uint32_t op, uintptr_t arg)
{
	int32_t ret;

	/* r0 = operation, r1 = argument; the host answers in r0. */
	__asm__ volatile("mov r0, %1\n\t"
			 "mov r1, %2\n\t"
			 "bkpt 0xab\n\t"
			 "mov %0, r0"
			 : "=r"(ret)
			 : "r"(op), "r"(arg)
			 : "r0", "r1", "memory");
	return ret;
}

void oa_semihost_putc(uint8_t c)
{
	(void)oa_semihost_call(OA_SEMIHOST_SYS_WRITEC, (uintptr_t)&c);
}

int32_t oa_semihost_open_stdout(void)
{
	/* SYS_OPEN takes {name, mode, name length}; ":tt" with mode 4 ("w") is standard output. */
	static const char name[] = ":tt";
	uintptr_t block[3];

	block[0] = (uintptr_t)name;
	block[1] = 4u;
	block[2] = sizeof(name) - 1u;
	return oa_semihost_call(OA_SEMIHOST_SYS_OPEN, (uintptr_t)block);
}

int32_t oa_semihost_write(int32_t handle, const uint8_t *buf, uint32_t len)
{
	/* SYS_WRITE takes {handle, buffer, length}. */
	uintptr_t block[3];

	block[0] = (uintptr_t)(uint32_t)handle;
	block[1] = (uintptr_t)buf;
	block[2] = len;
	return oa_semihost_call(OA_SEMIHOST_SYS_WRITE, (uintptr_t)block);
}

void oa_semihost_exit(int code)
{
	/* SYS_EXIT_EXTENDED carries the status; plain SYS_EXIT on AArch32 can only say 0 or 1. */
	uintptr_t block[2];

	block[0] = OA_SEMIHOST_ADP_APPLICATION_EXIT;
	block[1] = (uintptr_t)(uint32_t)code;
	for (;;) {
		(void)oa_semihost_call(OA_SEMIHOST_SYS_EXIT_EXTENDED, (uintptr_t)block);
		/* Only reached without a host: stop here rather than run on. */
		(void)oa_semihost_call(OA_SEMIHOST_SYS_EXIT, OA_SEMIHOST_ADP_APPLICATION_EXIT);
	}
}
