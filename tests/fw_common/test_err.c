#include "oa/err.h"
#include "oa_test.h"

static void err_names_each_code(void)
{
	OA_CHECK(strcmp(oa_strerror(0), "OK") == 0);
	OA_CHECK(strcmp(oa_strerror(-OA_EINVAL), "EINVAL") == 0);
	OA_CHECK(strcmp(oa_strerror(-OA_ETIMEDOUT), "ETIMEDOUT") == 0);
	OA_CHECK(strcmp(oa_strerror(-OA_EDOM), "EDOM") == 0);
}

static void err_unknown_code_is_named_unknown(void)
{
	OA_CHECK(strcmp(oa_strerror(-9999), "EUNKNOWN") == 0);
	OA_CHECK(strcmp(oa_strerror(7), "EUNKNOWN") == 0);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"err_names_each_code", err_names_each_code},
	    {"err_unknown_code_is_named_unknown", err_unknown_code_is_named_unknown},
	};
	return oa_test_run("err", cases, OA_TEST_COUNT(cases));
}
