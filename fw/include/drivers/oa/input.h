/**
 * @file
 * @brief The ops tables of one digital input (the bumper) and one digital output (the
 *        drive-power relay) of the board.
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

/** @brief Operations of a digital output. */
struct oa_output_ops {
	/**
	 * @brief Set the output.
	 * @param[in,out] ctx the board's output state (struct oa_output::ctx).
	 * @param[in] active true: energised (for the drive-power relay: the drives powered).
	 * @retval 0 set.
	 * @retval -OA_EIO the output could not be set.
	 */
	int (*write)(void *ctx, bool active);
};

/** @brief A digital output: its ops and the board's state for them. */
struct oa_output {
	const struct oa_output_ops *ops; /**< the operations; NULL = the board has none */
	void *ctx;			 /**< passed to every operation */
};

#ifdef __cplusplus
}
#endif

#endif /* OA_INPUT_H */
