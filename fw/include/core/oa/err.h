/**
 * @file
 * @brief Error codes shared by every firmware module.
 *
 * Actions return 0 on success or one of these codes negated (`-OA_EINVAL`); predicates
 * return bool. The firmware is freestanding, so it has its own constants instead of errno.
 */
#ifndef OA_ERR_H
#define OA_ERR_H

#ifdef __cplusplus
extern "C" {
#endif

/** @brief An argument or configuration value is out of its documented range. */
#define OA_EINVAL 22
/** @brief The hardware did not answer as expected. */
#define OA_EIO 5
/** @brief Nothing is ready yet; call again later (never a failure). */
#define OA_EAGAIN 11
/** @brief A deadline passed: a move or a frame did not complete in time. */
#define OA_ETIMEDOUT 110
/** @brief A fixed-point result would leave its representable range; the output saturated. */
#define OA_ERANGE 34
/** @brief The module is in a state in which the request is not allowed. */
#define OA_EBUSY 16
/** @brief Stored data failed its integrity check (CRC, magic, size). */
#define OA_EBADMSG 74
/** @brief A learned or supplied result was rejected as inconsistent. */
#define OA_EDOM 33

/**
 * @brief Name an error code for reports and the terminal.
 * @param[in] err 0 or a negative `OA_E...` code.
 * @return a constant, NUL-terminated upper-case name ("OK", "EINVAL", ...); "EUNKNOWN" for a
 *         value that is not one of the codes above. Never NULL.
 */
const char *oa_strerror(int err);

#ifdef __cplusplus
}
#endif

#endif /* OA_ERR_H */
