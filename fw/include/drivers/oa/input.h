/**
 * @file
 * @brief The ops table of one digital input of the board (the bumper).
 *
 * The bumper is the thesis' subsumption level above the obstacle avoidance: contact stops
 * the vehicle whatever the levels below it do. A board reads its contact (debounced or not,
 * its choice) through this table; the supervisor reads it at the start of every step.
 */
#ifndef OA_INPUT_H
#define OA_INPUT_H

#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Operations of a digital input. */
struct oa_input_ops {
	/**
	 * @brief Read the input.
	 * @param[in,out] ctx the board's input state (struct oa_input::ctx).
	 * @param[out] active true while the contact is made (the bumper pressed).
	 * @retval 0 read.
	 * @retval -OA_EIO the input could not be read (taken as active: fail safe).
	 */
	int (*read)(void *ctx, bool *active);
};

/** @brief A digital input: its ops and the board's state for them. */
struct oa_input {
	const struct oa_input_ops *ops; /**< the operations; NULL = the board has none */
	void *ctx;			/**< passed to every operation */
};

#ifdef __cplusplus
}
#endif

#endif /* OA_INPUT_H */
