/**
 * @file
 * @brief The ops table of one page of non-volatile memory (an emulated flash page).
 *
 * A board implements it on whatever keeps data over a reset: a flash page (erase, then
 * program), a battery-backed RAM, a file in the harness. The firmware reads the page once at
 * start-up and writes it whole when something that must survive a reset changes (the learned
 * template, the "avoidance in progress" flag); it never waits for it. A board whose flash
 * takes milliseconds to program copies the buffer and programs it in the background.
 */
#ifndef OA_NVPAGE_H
#define OA_NVPAGE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Size of the page the firmware uses, bytes (a board's page may be larger). */
#define OA_NVPAGE_SIZE 16u

/** @brief Operations of a non-volatile page. */
struct oa_nvpage_ops {
	/**
	 * @brief Copy the page's first @p len bytes (erased flash reads FFh).
	 * @param[in,out] ctx the board's page state (struct oa_nvpage::ctx).
	 * @param[out] buf @p len bytes.
	 * @param[in] len bytes to read, at most the page's size.
	 * @retval 0 read.
	 * @retval -OA_EIO the memory did not answer.
	 */
	int (*read)(void *ctx, uint8_t *buf, uint16_t len);
	/**
	 * @brief Erase the page and program its first @p len bytes (the rest stays erased).
	 * @param[in,out] ctx the board's page state.
	 * @param[in] buf @p len bytes.
	 * @param[in] len bytes to write, at most the page's size.
	 * @retval 0 written (or queued for programming).
	 * @retval -OA_EIO the memory refused it.
	 */
	int (*write)(void *ctx, const uint8_t *buf, uint16_t len);
};

/** @brief A non-volatile page: its ops and the board's state for them. */
struct oa_nvpage {
	const struct oa_nvpage_ops *ops; /**< the operations; NULL = the board has none */
	void *ctx;			 /**< passed to every operation */
};

#ifdef __cplusplus
}
#endif

#endif /* OA_NVPAGE_H */
